# OPT_44ae22d4: a Pareto-front design from `racemj optimize` (candidate 1ee83bb0f2d22ddf).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_44ae22d4.yaml TRACK --gains docs/optimize/gains/OPT_44ae22d4.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 11.36, lap_time_worst_s 14.29, energy_per_lap_wh 1.209, mass_kg 0.4484, peak_current_a 27.06, effort_v 11.58
name: OPT_44ae22d4
shape: SY
wheelbase_front_mm: 230.5
wheelbase_rear_mm: 212.8
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 8.5, arm_thickness_mm: 4.0}
components:
  propeller: {mass_g: 4.353}
  battery:
    mass_g: 115.05
    size_mm: [65.21, 29.35, 29.35]
    position_mm: [0.0, 0.0, 43.675]
propulsion:
  motor: {kv_rpm_per_v: 1640.0, resistance_ohm: 0.270776, inductance_uh: 36.2647, no_load_current_a: 1.222}
  propeller: {diameter_in: 5.09, pitch_in: 4.785}
  battery: {cells: 6, capacity_mah: 650.0, internal_resistance_ohm: 0.124615}
