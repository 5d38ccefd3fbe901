# OPT_8a345b47: a Pareto-front design from `racemj optimize` (candidate 6eb1550f0e91cc7e).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_8a345b47.yaml TRACK --gains docs/optimize/gains/OPT_8a345b47.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 11.72, lap_time_worst_s 14.73, energy_per_lap_wh 1.177, mass_kg 0.4564, peak_current_a 45, effort_v 6.314
name: OPT_8a345b47
shape: HS
wheelbase_front_mm: 224.4
wheelbase_rear_mm: 214.5
alpha_deg: 77.7
beta_deg: 90.0
frame: {arm_width_mm: 8.4, arm_thickness_mm: 4.1}
components:
  propeller: {mass_g: 4.318}
  battery:
    mass_g: 123.015
    size_mm: [66.68, 30.01, 30.01]
    position_mm: [0.0, 0.0, 44.055]
propulsion:
  motor: {kv_rpm_per_v: 2900.0, resistance_ohm: 0.086597, inductance_uh: 11.5978, no_load_current_a: 2.1608}
  propeller: {diameter_in: 5.07, pitch_in: 4.487}
  battery: {cells: 3, capacity_mah: 1390.0, internal_resistance_ohm: 0.029137}
