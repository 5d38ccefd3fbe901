# OPT_2a8822f2: a Pareto-front design from `racemj optimize` (candidate 1cf8a0428f6b7a6c).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_2a8822f2.yaml TRACK --gains docs/optimize/gains/OPT_2a8822f2.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 13.48, lap_time_worst_s 16.99, energy_per_lap_wh 1.252, mass_kg 0.4857, peak_current_a 31.4, effort_v 9.202
name: OPT_2a8822f2
shape: SY
wheelbase_front_mm: 222.7
wheelbase_rear_mm: 210.8
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 11.2, arm_thickness_mm: 5.0}
components:
  propeller: {mass_g: 3.968}
  battery:
    mass_g: 138.06
    size_mm: [69.3, 31.18, 31.18]
    position_mm: [0.0, 0.0, 45.09]
propulsion:
  motor: {kv_rpm_per_v: 1730.0, resistance_ohm: 0.243336, inductance_uh: 32.5896, no_load_current_a: 1.289}
  propeller: {diameter_in: 4.86, pitch_in: 3.402}
  battery: {cells: 4, capacity_mah: 1170.0, internal_resistance_ohm: 0.046154}
