# OPT_36ef4e3a: a Pareto-front design from `racemj optimize` (candidate 1114df7a02a7abb9).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_36ef4e3a.yaml TRACK --gains docs/optimize/gains/OPT_36ef4e3a.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 14.99, lap_time_worst_s 18.82, energy_per_lap_wh 0.8549, mass_kg 0.4081, peak_current_a 24.76, effort_v 6.524
name: OPT_36ef4e3a
shape: SY
wheelbase_front_mm: 223.3
wheelbase_rear_mm: 230.0
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 8.6, arm_thickness_mm: 4.7}
components:
  propeller: {mass_g: 4.578}
  battery:
    mass_g: 68.145
    size_mm: [54.77, 24.65, 24.65]
    position_mm: [0.0, 0.0, 41.675]
propulsion:
  motor: {kv_rpm_per_v: 1710.0, resistance_ohm: 0.249061, inductance_uh: 33.3564, no_load_current_a: 1.2741}
  propeller: {diameter_in: 5.22, pitch_in: 3.889}
  battery: {cells: 3, capacity_mah: 770.0, internal_resistance_ohm: 0.052597}
