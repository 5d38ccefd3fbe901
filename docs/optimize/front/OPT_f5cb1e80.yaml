# OPT_f5cb1e80: a Pareto-front design from `racemj optimize` (candidate 938f532b2cf605e1).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_f5cb1e80.yaml TRACK --gains docs/optimize/gains/OPT_f5cb1e80.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 13.25, lap_time_worst_s 16.82, energy_per_lap_wh 1.775, mass_kg 0.625, peak_current_a 45, effort_v 9.52
name: OPT_f5cb1e80
shape: SY
wheelbase_front_mm: 213.9
wheelbase_rear_mm: 245.4
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 15.3, arm_thickness_mm: 5.0}
components:
  propeller: {mass_g: 3.968}
  battery:
    mass_g: 259.6
    size_mm: [85.53, 38.49, 38.49]
    position_mm: [0.0, 0.0, 48.745]
propulsion:
  motor: {kv_rpm_per_v: 2250.0, resistance_ohm: 0.143858, inductance_uh: 19.2667, no_load_current_a: 1.6765}
  propeller: {diameter_in: 4.86, pitch_in: 2.94}
  battery: {cells: 4, capacity_mah: 2200.0, internal_resistance_ohm: 0.024545}
