# OPT_ad275c6d: a Pareto-front design from `racemj optimize` (candidate 63e675131c59d7ad).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_ad275c6d.yaml TRACK --gains docs/optimize/gains/OPT_ad275c6d.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 15.04, lap_time_worst_s 18.9, energy_per_lap_wh 0.8225, mass_kg 0.4012, peak_current_a 24.48, effort_v 6.574
name: OPT_ad275c6d
shape: SY
wheelbase_front_mm: 222.7
wheelbase_rear_mm: 205.4
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 8.1, arm_thickness_mm: 4.8}
components:
  propeller: {mass_g: 5.082}
  battery:
    mass_g: 61.95
    size_mm: [53.05, 23.87, 23.87]
    position_mm: [0.0, 0.0, 41.335]
propulsion:
  motor: {kv_rpm_per_v: 1720.0, resistance_ohm: 0.246174, inductance_uh: 32.9697, no_load_current_a: 1.2816}
  propeller: {diameter_in: 5.5, pitch_in: 5.225}
  battery: {cells: 3, capacity_mah: 700.0, internal_resistance_ohm: 0.057857}
