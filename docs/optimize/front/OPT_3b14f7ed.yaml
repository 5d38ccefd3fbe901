# OPT_3b14f7ed: a Pareto-front design from `racemj optimize` (candidate 10224c75d3b8b64d).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_3b14f7ed.yaml TRACK --gains docs/optimize/gains/OPT_3b14f7ed.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 11.35, lap_time_worst_s 14.27, energy_per_lap_wh 1.222, mass_kg 0.4507, peak_current_a 31.21, effort_v 11.82
name: OPT_3b14f7ed
shape: SY
wheelbase_front_mm: 231.0
wheelbase_rear_mm: 235.0
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 8.5, arm_thickness_mm: 3.9}
components:
  propeller: {mass_g: 4.353}
  battery:
    mass_g: 116.82
    size_mm: [65.55, 29.5, 29.5]
    position_mm: [0.0, 0.0, 43.7]
propulsion:
  motor: {kv_rpm_per_v: 1640.0, resistance_ohm: 0.270776, inductance_uh: 36.2647, no_load_current_a: 1.222}
  propeller: {diameter_in: 5.09, pitch_in: 4.785}
  battery: {cells: 6, capacity_mah: 660.0, internal_resistance_ohm: 0.122727}
