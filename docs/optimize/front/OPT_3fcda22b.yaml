# OPT_3fcda22b: a Pareto-front design from `racemj optimize` (candidate 336c14306474cf9a).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_3fcda22b.yaml TRACK --gains docs/optimize/gains/OPT_3fcda22b.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 13.97, lap_time_worst_s 17.55, energy_per_lap_wh 0.9335, mass_kg 0.3969, peak_current_a 33.21, effort_v 6.661
name: OPT_3fcda22b
shape: HS
wheelbase_front_mm: 222.7
wheelbase_rear_mm: 239.5
alpha_deg: 72.8
beta_deg: 90.0
frame: {arm_width_mm: 8.3, arm_thickness_mm: 4.7}
components:
  propeller: {mass_g: 4.133}
  battery:
    mass_g: 59.295
    size_mm: [52.29, 23.53, 23.53]
    position_mm: [0.0, 0.0, 41.115]
propulsion:
  motor: {kv_rpm_per_v: 1860.0, resistance_ohm: 0.21051, inductance_uh: 28.1933, no_load_current_a: 1.3859}
  propeller: {diameter_in: 4.96, pitch_in: 4.935}
  battery: {cells: 3, capacity_mah: 670.0, internal_resistance_ohm: 0.060448}
