# OPT_938eb29c: a Pareto-front design from `racemj optimize` (candidate 60c559d7bdf30b1c).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_938eb29c.yaml TRACK --gains docs/optimize/gains/OPT_938eb29c.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 14.69, lap_time_worst_s 18.59, energy_per_lap_wh 0.8111, mass_kg 0.3922, peak_current_a 39.41, effort_v 6.089
name: OPT_938eb29c
shape: NSY
wheelbase_front_mm: 248.9
wheelbase_rear_mm: 249.9
alpha_deg: 78.6
beta_deg: 78.6
frame: {arm_width_mm: 8.5, arm_thickness_mm: 3.7}
components:
  propeller: {mass_g: 4.284}
  battery:
    mass_g: 58.41
    size_mm: [52.02, 23.41, 23.41]
    position_mm: [0.0, 0.0, 40.555]
propulsion:
  motor: {kv_rpm_per_v: 2100.0, resistance_ohm: 0.165143, inductance_uh: 22.1173, no_load_current_a: 1.5647}
  propeller: {diameter_in: 5.05, pitch_in: 4.545}
  battery: {cells: 3, capacity_mah: 660.0, internal_resistance_ohm: 0.061364}
