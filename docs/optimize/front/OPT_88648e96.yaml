# OPT_88648e96: a Pareto-front design from `racemj optimize` (candidate ae26d1ff27fc0341).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_88648e96.yaml TRACK --gains docs/optimize/gains/OPT_88648e96.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 10.28, lap_time_worst_s 13.12, energy_per_lap_wh 1.994, mass_kg 0.5647, peak_current_a 45, effort_v 12.01
name: OPT_88648e96
shape: NSY
wheelbase_front_mm: 225.1
wheelbase_rear_mm: 291.7
alpha_deg: 83.0
beta_deg: 83.0
frame: {arm_width_mm: 8.5, arm_thickness_mm: 3.3}
components:
  propeller: {mass_g: 3.267}
  battery:
    mass_g: 237.18
    size_mm: [83.0, 37.35, 37.35]
    position_mm: [0.0, 0.0, 47.325]
propulsion:
  motor: {kv_rpm_per_v: 2630.0, resistance_ohm: 0.10529, inductance_uh: 14.1013, no_load_current_a: 1.9596}
  propeller: {diameter_in: 4.41, pitch_in: 4.123}
  battery: {cells: 6, capacity_mah: 1340.0, internal_resistance_ohm: 0.060448}
