# OPT_1ad0da14: a Pareto-front design from `racemj optimize` (candidate 433fb9e0d36defc7).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_1ad0da14.yaml TRACK --gains docs/optimize/gains/OPT_1ad0da14.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 15.69, lap_time_worst_s 19.75, energy_per_lap_wh 0.676, mass_kg 0.409, peak_current_a 21.41, effort_v 5.663
name: OPT_1ad0da14
shape: SY
wheelbase_front_mm: 216.5
wheelbase_rear_mm: 219.3
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 8.5, arm_thickness_mm: 4.7}
components:
  propeller: {mass_g: 4.953}
  battery:
    mass_g: 69.03
    size_mm: [55.0, 24.75, 24.75]
    position_mm: [0.0, 0.0, 41.725]
propulsion:
  motor: {kv_rpm_per_v: 1650.0, resistance_ohm: 0.267504, inductance_uh: 35.8264, no_load_current_a: 1.2294}
  propeller: {diameter_in: 5.43, pitch_in: 5.104}
  battery: {cells: 3, capacity_mah: 780.0, internal_resistance_ohm: 0.051923}
