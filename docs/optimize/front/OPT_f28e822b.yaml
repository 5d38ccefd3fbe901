# OPT_f28e822b: a Pareto-front design from `racemj optimize` (candidate 4cffd81050037302).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_f28e822b.yaml TRACK --gains docs/optimize/gains/OPT_f28e822b.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 13.96, lap_time_worst_s 17.6, energy_per_lap_wh 0.839, mass_kg 0.3955, peak_current_a 42.42, effort_v 5.371
name: OPT_f28e822b
shape: SY
wheelbase_front_mm: 225.2
wheelbase_rear_mm: 225.0
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 8.6, arm_thickness_mm: 4.6}
components:
  propeller: {mass_g: 4.318}
  battery:
    mass_g: 57.525
    size_mm: [51.76, 23.29, 23.29]
    position_mm: [0.0, 0.0, 40.945]
propulsion:
  motor: {kv_rpm_per_v: 2540.0, resistance_ohm: 0.112884, inductance_uh: 15.1183, no_load_current_a: 1.8925}
  propeller: {diameter_in: 5.07, pitch_in: 3.701}
  battery: {cells: 3, capacity_mah: 650.0, internal_resistance_ohm: 0.062308}
