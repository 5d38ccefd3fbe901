# OPT_712ba51a: a Pareto-front design from `racemj optimize` (candidate 6a324f1449272257).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_712ba51a.yaml TRACK --gains docs/optimize/gains/OPT_712ba51a.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 10.22, lap_time_worst_s 13.03, energy_per_lap_wh 2.003, mass_kg 0.5705, peak_current_a 45, effort_v 12.48
name: OPT_712ba51a
shape: HS
wheelbase_front_mm: 224.2
wheelbase_rear_mm: 289.0
alpha_deg: 83.0
beta_deg: 90.0
frame: {arm_width_mm: 8.4, arm_thickness_mm: 4.2}
components:
  propeller: {mass_g: 4.001}
  battery:
    mass_g: 233.64
    size_mm: [82.58, 37.16, 37.16]
    position_mm: [0.0, 0.0, 47.68]
propulsion:
  motor: {kv_rpm_per_v: 2530.0, resistance_ohm: 0.113778, inductance_uh: 15.2381, no_load_current_a: 1.8851}
  propeller: {diameter_in: 4.88, pitch_in: 3.733}
  battery: {cells: 6, capacity_mah: 1320.0, internal_resistance_ohm: 0.061364}
