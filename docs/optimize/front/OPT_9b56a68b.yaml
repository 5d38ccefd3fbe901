# OPT_9b56a68b: a Pareto-front design from `racemj optimize` (candidate 338e1ec0fefe01e2).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_9b56a68b.yaml TRACK --gains docs/optimize/gains/OPT_9b56a68b.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 16.92, lap_time_worst_s 21.36, energy_per_lap_wh 0.7015, mass_kg 0.388, peak_current_a 32.37, effort_v 6.165
name: OPT_9b56a68b
shape: HS
wheelbase_front_mm: 204.9
wheelbase_rear_mm: 223.5
alpha_deg: 79.0
beta_deg: 90.0
frame: {arm_width_mm: 8.6, arm_thickness_mm: 3.3}
components:
  propeller: {mass_g: 4.001}
  battery:
    mass_g: 61.065
    size_mm: [52.8, 23.76, 23.76]
    position_mm: [0.0, 0.0, 40.53]
propulsion:
  motor: {kv_rpm_per_v: 1770.0, resistance_ohm: 0.232462, inductance_uh: 31.1333, no_load_current_a: 1.3188}
  propeller: {diameter_in: 4.88, pitch_in: 3.904}
  battery: {cells: 3, capacity_mah: 690.0, internal_resistance_ohm: 0.058696}
