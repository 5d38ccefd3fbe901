# OPT_3fd65a35: a Pareto-front design from `racemj optimize` (candidate 6710988aceedd51a).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_3fd65a35.yaml TRACK --gains docs/optimize/gains/OPT_3fd65a35.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 12.42, lap_time_worst_s 15.58, energy_per_lap_wh 0.9908, mass_kg 0.4184, peak_current_a 45, effort_v 5.961
name: OPT_3fd65a35
shape: SY
wheelbase_front_mm: 215.6
wheelbase_rear_mm: 253.7
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 8.5, arm_thickness_mm: 4.3}
components:
  propeller: {mass_g: 4.387}
  battery:
    mass_g: 81.42
    size_mm: [58.11, 26.15, 26.15]
    position_mm: [0.0, 0.0, 42.225]
propulsion:
  motor: {kv_rpm_per_v: 2870.0, resistance_ohm: 0.088417, inductance_uh: 11.8415, no_load_current_a: 2.1384}
  propeller: {diameter_in: 5.11, pitch_in: 4.088}
  battery: {cells: 3, capacity_mah: 920.0, internal_resistance_ohm: 0.044022}
