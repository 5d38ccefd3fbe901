# OPT_e74ff094: a Pareto-front design from `racemj optimize` (candidate 044f1b3fd75a158b).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_e74ff094.yaml TRACK --gains docs/optimize/gains/OPT_e74ff094.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 13.63, lap_time_worst_s 17.16, energy_per_lap_wh 1.066, mass_kg 0.427, peak_current_a 29.28, effort_v 8.881
name: OPT_e74ff094
shape: HS
wheelbase_front_mm: 222.6
wheelbase_rear_mm: 202.4
alpha_deg: 73.6
beta_deg: 90.0
frame: {arm_width_mm: 11.5, arm_thickness_mm: 4.7}
components:
  propeller: {mass_g: 4.017}
  battery:
    mass_g: 81.42
    size_mm: [58.11, 26.15, 26.15]
    position_mm: [0.0, 0.0, 42.425]
propulsion:
  motor: {kv_rpm_per_v: 1730.0, resistance_ohm: 0.243336, inductance_uh: 32.5896, no_load_current_a: 1.289}
  propeller: {diameter_in: 4.89, pitch_in: 3.839}
  battery: {cells: 4, capacity_mah: 690.0, internal_resistance_ohm: 0.078261}
