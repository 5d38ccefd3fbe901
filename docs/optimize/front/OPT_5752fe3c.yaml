# OPT_5752fe3c: a Pareto-front design from `racemj optimize` (candidate e6d4a1ee09e54fa8).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_5752fe3c.yaml TRACK --gains docs/optimize/gains/OPT_5752fe3c.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 13.53, lap_time_worst_s 17.07, energy_per_lap_wh 1.216, mass_kg 0.4777, peak_current_a 32.68, effort_v 9.195
name: OPT_5752fe3c
shape: SY
wheelbase_front_mm: 222.7
wheelbase_rear_mm: 210.8
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 8.3, arm_thickness_mm: 5.3}
components:
  propeller: {mass_g: 4.116}
  battery:
    mass_g: 138.06
    size_mm: [69.3, 31.18, 31.18]
    position_mm: [0.0, 0.0, 45.24]
propulsion:
  motor: {kv_rpm_per_v: 1720.0, resistance_ohm: 0.246174, inductance_uh: 32.9697, no_load_current_a: 1.2816}
  propeller: {diameter_in: 4.95, pitch_in: 3.49}
  battery: {cells: 4, capacity_mah: 1170.0, internal_resistance_ohm: 0.046154}
