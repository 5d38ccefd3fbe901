# OPT_28c36b0a: a Pareto-front design from `racemj optimize` (candidate 5e14d2c971f85d31).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_28c36b0a.yaml TRACK --gains docs/optimize/gains/OPT_28c36b0a.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 17.74, lap_time_worst_s 22.39, energy_per_lap_wh 0.6597, mass_kg 0.3938, peak_current_a 26.78, effort_v 6.008
name: OPT_28c36b0a
shape: SY
wheelbase_front_mm: 212.6
wheelbase_rear_mm: 219.9
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 8.6, arm_thickness_mm: 4.5}
components:
  propeller: {mass_g: 4.318}
  battery:
    mass_g: 57.525
    size_mm: [51.76, 23.29, 23.29]
    position_mm: [0.0, 0.0, 40.895]
propulsion:
  motor: {kv_rpm_per_v: 1680.0, resistance_ohm: 0.258036, inductance_uh: 34.5584, no_load_current_a: 1.2518}
  propeller: {diameter_in: 5.07, pitch_in: 3.701}
  battery: {cells: 3, capacity_mah: 650.0, internal_resistance_ohm: 0.062308}
