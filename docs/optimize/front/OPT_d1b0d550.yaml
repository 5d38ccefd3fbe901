# OPT_d1b0d550: a Pareto-front design from `racemj optimize` (candidate 691c44d87b9ccc5a).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_d1b0d550.yaml TRACK --gains docs/optimize/gains/OPT_d1b0d550.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 13.38, lap_time_worst_s 16.93, energy_per_lap_wh 1.475, mass_kg 0.5513, peak_current_a 39.74, effort_v 9.487
name: OPT_d1b0d550
shape: NSY
wheelbase_front_mm: 223.4
wheelbase_rear_mm: 242.8
alpha_deg: 83.1
beta_deg: 83.1
frame: {arm_width_mm: 11.2, arm_thickness_mm: 4.7}
components:
  propeller: {mass_g: 4.116}
  battery:
    mass_g: 202.96
    size_mm: [78.8, 35.46, 35.46]
    position_mm: [0.0, 0.0, 47.08]
propulsion:
  motor: {kv_rpm_per_v: 1830.0, resistance_ohm: 0.217468, inductance_uh: 29.1252, no_load_current_a: 1.3635}
  propeller: {diameter_in: 4.95, pitch_in: 3.539}
  battery: {cells: 4, capacity_mah: 1720.0, internal_resistance_ohm: 0.031395}
