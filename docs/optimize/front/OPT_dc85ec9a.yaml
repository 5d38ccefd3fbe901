# OPT_dc85ec9a: a Pareto-front design from `racemj optimize` (candidate 9f07b12a859ab637).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_dc85ec9a.yaml TRACK --gains docs/optimize/gains/OPT_dc85ec9a.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 14.29, lap_time_worst_s 17.93, energy_per_lap_wh 0.8774, mass_kg 0.3983, peak_current_a 27.78, effort_v 6.581
name: OPT_dc85ec9a
shape: HS
wheelbase_front_mm: 223.0
wheelbase_rear_mm: 205.4
alpha_deg: 74.1
beta_deg: 90.0
frame: {arm_width_mm: 8.0, arm_thickness_mm: 4.8}
components:
  propeller: {mass_g: 4.421}
  battery:
    mass_g: 61.95
    size_mm: [53.05, 23.87, 23.87]
    position_mm: [0.0, 0.0, 41.335]
propulsion:
  motor: {kv_rpm_per_v: 1720.0, resistance_ohm: 0.246174, inductance_uh: 32.9697, no_load_current_a: 1.2816}
  propeller: {diameter_in: 5.13, pitch_in: 4.873}
  battery: {cells: 3, capacity_mah: 700.0, internal_resistance_ohm: 0.057857}
