# OPT_bf66fbf5: a Pareto-front design from `racemj optimize` (candidate df9cd7662f029955).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_bf66fbf5.yaml TRACK --gains docs/optimize/gains/OPT_bf66fbf5.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 13.55, lap_time_worst_s 17.08, energy_per_lap_wh 1.201, mass_kg 0.4622, peak_current_a 35.49, effort_v 8.999
name: OPT_bf66fbf5
shape: SY
wheelbase_front_mm: 225.0
wheelbase_rear_mm: 242.9
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 16.2, arm_thickness_mm: 4.7}
components:
  propeller: {mass_g: 4.116}
  battery:
    mass_g: 95.58
    size_mm: [61.3, 27.59, 27.59]
    position_mm: [0.0, 0.0, 43.145]
propulsion:
  motor: {kv_rpm_per_v: 1830.0, resistance_ohm: 0.217468, inductance_uh: 29.1252, no_load_current_a: 1.3635}
  propeller: {diameter_in: 4.95, pitch_in: 3.589}
  battery: {cells: 4, capacity_mah: 810.0, internal_resistance_ohm: 0.066667}
