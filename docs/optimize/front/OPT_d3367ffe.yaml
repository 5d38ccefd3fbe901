# OPT_d3367ffe: a Pareto-front design from `racemj optimize` (candidate 3e3ded2382460e06).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_d3367ffe.yaml TRACK --gains docs/optimize/gains/OPT_d3367ffe.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 11.98, lap_time_worst_s 15.05, energy_per_lap_wh 1.056, mass_kg 0.4291, peak_current_a 41.07, effort_v 6.14
name: OPT_d3367ffe
shape: SY
wheelbase_front_mm: 224.1
wheelbase_rear_mm: 232.8
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 8.5, arm_thickness_mm: 3.2}
components:
  propeller: {mass_g: 4.473}
  battery:
    mass_g: 100.005
    size_mm: [62.24, 28.01, 28.01]
    position_mm: [0.0, 0.0, 42.605]
propulsion:
  motor: {kv_rpm_per_v: 2780.0, resistance_ohm: 0.094234, inductance_uh: 12.6207, no_load_current_a: 2.0714}
  propeller: {diameter_in: 5.16, pitch_in: 4.644}
  battery: {cells: 3, capacity_mah: 1130.0, internal_resistance_ohm: 0.035841}
