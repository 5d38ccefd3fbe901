# OPT_f642df01: a Pareto-front design from `racemj optimize` (candidate 8c6bf6de34f4d04d).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_f642df01.yaml TRACK --gains docs/optimize/gains/OPT_f642df01.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 12.69, lap_time_worst_s 15.96, energy_per_lap_wh 0.9337, mass_kg 0.4037, peak_current_a 45, effort_v 5.476
name: OPT_f642df01
shape: HS
wheelbase_front_mm: 280.0
wheelbase_rear_mm: 221.8
alpha_deg: 75.0
beta_deg: 90.0
frame: {arm_width_mm: 8.5, arm_thickness_mm: 3.6}
components:
  propeller: {mass_g: 4.438}
  battery:
    mass_g: 69.915
    size_mm: [55.24, 24.86, 24.86]
    position_mm: [0.0, 0.0, 41.23]
propulsion:
  motor: {kv_rpm_per_v: 2850.0, resistance_ohm: 0.089662, inductance_uh: 12.0083, no_load_current_a: 2.1235}
  propeller: {diameter_in: 5.14, pitch_in: 4.6}
  battery: {cells: 3, capacity_mah: 790.0, internal_resistance_ohm: 0.051266}
