# OPT_4c474fc9: a Pareto-front design from `racemj optimize` (candidate bca555682697810b).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_4c474fc9.yaml TRACK --gains docs/optimize/gains/OPT_4c474fc9.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 15.85, lap_time_worst_s 19.95, energy_per_lap_wh 0.6753, mass_kg 0.412, peak_current_a 20.77, effort_v 5.611
name: OPT_4c474fc9
shape: HS
wheelbase_front_mm: 216.3
wheelbase_rear_mm: 217.7
alpha_deg: 84.9
beta_deg: 90.0
frame: {arm_width_mm: 8.5, arm_thickness_mm: 5.3}
components:
  propeller: {mass_g: 4.953}
  battery:
    mass_g: 68.145
    size_mm: [54.77, 24.65, 24.65]
    position_mm: [0.0, 0.0, 41.975]
propulsion:
  motor: {kv_rpm_per_v: 1640.0, resistance_ohm: 0.270776, inductance_uh: 36.2647, no_load_current_a: 1.222}
  propeller: {diameter_in: 5.43, pitch_in: 5.104}
  battery: {cells: 3, capacity_mah: 770.0, internal_resistance_ohm: 0.052597}
