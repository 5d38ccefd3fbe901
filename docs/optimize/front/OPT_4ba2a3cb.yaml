# OPT_4ba2a3cb: a Pareto-front design from `racemj optimize` (candidate bf4b437af8504874).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_4ba2a3cb.yaml TRACK --gains docs/optimize/gains/OPT_4ba2a3cb.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 15.53, lap_time_worst_s 19.46, energy_per_lap_wh 0.8082, mass_kg 0.4042, peak_current_a 25.32, effort_v 6.217
name: OPT_4ba2a3cb
shape: HS
wheelbase_front_mm: 221.8
wheelbase_rear_mm: 228.0
alpha_deg: 82.4
beta_deg: 90.0
frame: {arm_width_mm: 8.1, arm_thickness_mm: 5.1}
components:
  propeller: {mass_g: 4.578}
  battery:
    mass_g: 63.72
    size_mm: [53.55, 24.1, 24.1]
    position_mm: [0.0, 0.0, 41.6]
propulsion:
  motor: {kv_rpm_per_v: 1720.0, resistance_ohm: 0.246174, inductance_uh: 32.9697, no_load_current_a: 1.2816}
  propeller: {diameter_in: 5.22, pitch_in: 3.732}
  battery: {cells: 3, capacity_mah: 720.0, internal_resistance_ohm: 0.05625}
