# OPT_418ec461: a Pareto-front design from `racemj optimize` (candidate 44f50d06b0bc98bf).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_418ec461.yaml TRACK --gains docs/optimize/gains/OPT_418ec461.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 12.65, lap_time_worst_s 15.9, energy_per_lap_wh 0.939, mass_kg 0.4029, peak_current_a 42.45, effort_v 5.524
name: OPT_418ec461
shape: SY
wheelbase_front_mm: 219.4
wheelbase_rear_mm: 224.2
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 8.0, arm_thickness_mm: 4.2}
components:
  propeller: {mass_g: 4.301}
  battery:
    mass_g: 69.915
    size_mm: [55.24, 24.86, 24.86]
    position_mm: [0.0, 0.0, 41.53]
propulsion:
  motor: {kv_rpm_per_v: 2860.0, resistance_ohm: 0.089036, inductance_uh: 11.9245, no_load_current_a: 2.131}
  propeller: {diameter_in: 5.06, pitch_in: 4.478}
  battery: {cells: 3, capacity_mah: 790.0, internal_resistance_ohm: 0.051266}
