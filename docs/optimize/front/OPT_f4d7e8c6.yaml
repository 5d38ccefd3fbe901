# OPT_f4d7e8c6: a Pareto-front design from `racemj optimize` (candidate 4010b444916970e5).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_f4d7e8c6.yaml TRACK --gains docs/optimize/gains/OPT_f4d7e8c6.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 13.34, lap_time_worst_s 16.87, energy_per_lap_wh 1.502, mass_kg 0.5755, peak_current_a 37.38, effort_v 9.113
name: OPT_f4d7e8c6
shape: NSY
wheelbase_front_mm: 225.0
wheelbase_rear_mm: 204.1
alpha_deg: 83.1
beta_deg: 83.1
frame: {arm_width_mm: 11.2, arm_thickness_mm: 4.7}
components:
  propeller: {mass_g: 4.116}
  battery:
    mass_g: 230.1
    size_mm: [82.16, 36.97, 36.97]
    position_mm: [0.0, 0.0, 47.835]
propulsion:
  motor: {kv_rpm_per_v: 1740.0, resistance_ohm: 0.240547, inductance_uh: 32.2161, no_load_current_a: 1.2965}
  propeller: {diameter_in: 4.95, pitch_in: 3.539}
  battery: {cells: 4, capacity_mah: 1950.0, internal_resistance_ohm: 0.027692}
