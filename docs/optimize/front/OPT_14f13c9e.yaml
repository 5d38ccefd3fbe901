# OPT_14f13c9e: a Pareto-front design from `racemj optimize` (candidate 58d343b9f1dff59c).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_14f13c9e.yaml TRACK --gains docs/optimize/gains/OPT_14f13c9e.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 10.19, lap_time_worst_s 12.97, energy_per_lap_wh 2.015, mass_kg 0.5703, peak_current_a 45, effort_v 12.46
name: OPT_14f13c9e
shape: SY
wheelbase_front_mm: 223.7
wheelbase_rear_mm: 289.0
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 8.5, arm_thickness_mm: 3.9}
components:
  propeller: {mass_g: 4.001}
  battery:
    mass_g: 235.41
    size_mm: [82.79, 37.26, 37.26]
    position_mm: [0.0, 0.0, 47.58]
propulsion:
  motor: {kv_rpm_per_v: 2530.0, resistance_ohm: 0.113778, inductance_uh: 15.2381, no_load_current_a: 1.8851}
  propeller: {diameter_in: 4.88, pitch_in: 3.684}
  battery: {cells: 6, capacity_mah: 1330.0, internal_resistance_ohm: 0.060902}
