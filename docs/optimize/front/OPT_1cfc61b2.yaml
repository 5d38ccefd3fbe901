# OPT_1cfc61b2: a Pareto-front design from `racemj optimize` (candidate 44104fca1d61896b).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_1cfc61b2.yaml TRACK --gains docs/optimize/gains/OPT_1cfc61b2.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 13.45, lap_time_worst_s 16.97, energy_per_lap_wh 1.249, mass_kg 0.4888, peak_current_a 31.91, effort_v 9.189
name: OPT_1cfc61b2
shape: HS
wheelbase_front_mm: 222.7
wheelbase_rear_mm: 210.8
alpha_deg: 82.8
beta_deg: 90.0
frame: {arm_width_mm: 11.2, arm_thickness_mm: 5.3}
components:
  propeller: {mass_g: 4.1}
  battery:
    mass_g: 138.06
    size_mm: [69.3, 31.18, 31.18]
    position_mm: [0.0, 0.0, 45.24]
propulsion:
  motor: {kv_rpm_per_v: 1720.0, resistance_ohm: 0.246174, inductance_uh: 32.9697, no_load_current_a: 1.2816}
  propeller: {diameter_in: 4.94, pitch_in: 3.458}
  battery: {cells: 4, capacity_mah: 1170.0, internal_resistance_ohm: 0.046154}
