# OPT_eebe8f82: a Pareto-front design from `racemj optimize` (candidate 61b0493cbaff054d).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_eebe8f82.yaml TRACK --gains docs/optimize/gains/OPT_eebe8f82.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 16.15, lap_time_worst_s 20.42, energy_per_lap_wh 0.7386, mass_kg 0.3979, peak_current_a 27.37, effort_v 6.336
name: OPT_eebe8f82
shape: SY
wheelbase_front_mm: 261.0
wheelbase_rear_mm: 219.3
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 8.6, arm_thickness_mm: 4.7}
components:
  propeller: {mass_g: 4.267}
  battery:
    mass_g: 57.525
    size_mm: [51.76, 23.29, 23.29]
    position_mm: [0.0, 0.0, 40.995]
propulsion:
  motor: {kv_rpm_per_v: 1770.0, resistance_ohm: 0.232462, inductance_uh: 31.1333, no_load_current_a: 1.3188}
  propeller: {diameter_in: 5.04, pitch_in: 4.712}
  battery: {cells: 3, capacity_mah: 650.0, internal_resistance_ohm: 0.062308}
