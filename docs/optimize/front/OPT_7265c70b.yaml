# OPT_7265c70b: a Pareto-front design from `racemj optimize` (candidate 254e1339101e0e32).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_7265c70b.yaml TRACK --gains docs/optimize/gains/OPT_7265c70b.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 14.15, lap_time_worst_s 17.76, energy_per_lap_wh 0.8971, mass_kg 0.4003, peak_current_a 24.9, effort_v 6.735
name: OPT_7265c70b
shape: SY
wheelbase_front_mm: 232.5
wheelbase_rear_mm: 205.1
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 8.1, arm_thickness_mm: 4.8}
components:
  propeller: {mass_g: 4.49}
  battery:
    mass_g: 62.835
    size_mm: [53.31, 23.99, 23.99]
    position_mm: [0.0, 0.0, 41.395]
propulsion:
  motor: {kv_rpm_per_v: 1760.0, resistance_ohm: 0.235111, inductance_uh: 31.4881, no_load_current_a: 1.3114}
  propeller: {diameter_in: 5.17, pitch_in: 4.886}
  battery: {cells: 3, capacity_mah: 710.0, internal_resistance_ohm: 0.057042}
