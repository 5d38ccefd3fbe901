# OPT_d566ceba: a Pareto-front design from `racemj optimize` (candidate 643d8fe9b295bb1c).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_d566ceba.yaml TRACK --gains docs/optimize/gains/OPT_d566ceba.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 15.15, lap_time_worst_s 19.02, energy_per_lap_wh 0.8312, mass_kg 0.399, peak_current_a 24, effort_v 6.402
name: OPT_d566ceba
shape: SY
wheelbase_front_mm: 225.6
wheelbase_rear_mm: 205.2
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 8.1, arm_thickness_mm: 4.7}
components:
  propeller: {mass_g: 4.421}
  battery:
    mass_g: 62.835
    size_mm: [53.31, 23.99, 23.99]
    position_mm: [0.0, 0.0, 41.345]
propulsion:
  motor: {kv_rpm_per_v: 1730.0, resistance_ohm: 0.243336, inductance_uh: 32.5896, no_load_current_a: 1.289}
  propeller: {diameter_in: 5.13, pitch_in: 3.642}
  battery: {cells: 3, capacity_mah: 710.0, internal_resistance_ohm: 0.057042}
