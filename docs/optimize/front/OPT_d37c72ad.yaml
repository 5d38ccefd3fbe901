# OPT_d37c72ad: a Pareto-front design from `racemj optimize` (candidate 55f0182440b77786).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_d37c72ad.yaml TRACK --gains docs/optimize/gains/OPT_d37c72ad.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 11.66, lap_time_worst_s 14.65, energy_per_lap_wh 1.178, mass_kg 0.4524, peak_current_a 45, effort_v 6.394
name: OPT_d37c72ad
shape: SY
wheelbase_front_mm: 219.5
wheelbase_rear_mm: 249.6
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 8.4, arm_thickness_mm: 3.3}
components:
  propeller: {mass_g: 4.301}
  battery:
    mass_g: 123.015
    size_mm: [66.68, 30.01, 30.01]
    position_mm: [0.0, 0.0, 43.655]
propulsion:
  motor: {kv_rpm_per_v: 2900.0, resistance_ohm: 0.086597, inductance_uh: 11.5978, no_load_current_a: 2.1608}
  propeller: {diameter_in: 5.06, pitch_in: 4.478}
  battery: {cells: 3, capacity_mah: 1390.0, internal_resistance_ohm: 0.029137}
