# OPT_3a692b4d: a Pareto-front design from `racemj optimize` (candidate d20983b714447e08).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_3a692b4d.yaml TRACK --gains docs/optimize/gains/OPT_3a692b4d.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 13.23, lap_time_worst_s 16.78, energy_per_lap_wh 2.057, mass_kg 0.7025, peak_current_a 45, effort_v 14.05
name: OPT_3a692b4d
shape: SY
wheelbase_front_mm: 231.1
wheelbase_rear_mm: 217.7
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 8.1, arm_thickness_mm: 5.1}
components:
  propeller: {mass_g: 3.936}
  battery:
    mass_g: 364.62
    size_mm: [95.79, 43.11, 43.11]
    position_mm: [0.0, 0.0, 51.105]
propulsion:
  motor: {kv_rpm_per_v: 1630.0, resistance_ohm: 0.274109, inductance_uh: 36.711, no_load_current_a: 1.2145}
  propeller: {diameter_in: 4.84, pitch_in: 2.928}
  battery: {cells: 6, capacity_mah: 2060.0, internal_resistance_ohm: 0.03932}
