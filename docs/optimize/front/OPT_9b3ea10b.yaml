# OPT_9b3ea10b: a Pareto-front design from `racemj optimize` (candidate 72ace8319efa6f29).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_9b3ea10b.yaml TRACK --gains docs/optimize/gains/OPT_9b3ea10b.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 13.38, lap_time_worst_s 16.92, energy_per_lap_wh 1.412, mass_kg 0.539, peak_current_a 35.17, effort_v 9.3
name: OPT_9b3ea10b
shape: HS
wheelbase_front_mm: 223.3
wheelbase_rear_mm: 228.8
alpha_deg: 83.1
beta_deg: 90.0
frame: {arm_width_mm: 8.3, arm_thickness_mm: 5.1}
components:
  propeller: {mass_g: 4.116}
  battery:
    mass_g: 199.42
    size_mm: [78.34, 35.25, 35.25]
    position_mm: [0.0, 0.0, 47.175]
propulsion:
  motor: {kv_rpm_per_v: 1740.0, resistance_ohm: 0.240547, inductance_uh: 32.2161, no_load_current_a: 1.2965}
  propeller: {diameter_in: 4.95, pitch_in: 3.539}
  battery: {cells: 4, capacity_mah: 1690.0, internal_resistance_ohm: 0.031953}
