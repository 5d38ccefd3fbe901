# OPT_7cdef047: a Pareto-front design from `racemj optimize` (candidate 96cc298c5d588435).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_7cdef047.yaml TRACK --gains docs/optimize/gains/OPT_7cdef047.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 13.3, lap_time_worst_s 16.8, energy_per_lap_wh 0.844, mass_kg 0.388, peak_current_a 36.61, effort_v 5.288
name: OPT_7cdef047
shape: HS
wheelbase_front_mm: 211.4
wheelbase_rear_mm: 233.4
alpha_deg: 80.4
beta_deg: 90.0
frame: {arm_width_mm: 8.5, arm_thickness_mm: 3.4}
components:
  propeller: {mass_g: 4.387}
  battery:
    mass_g: 58.41
    size_mm: [52.02, 23.41, 23.41]
    position_mm: [0.0, 0.0, 40.405]
propulsion:
  motor: {kv_rpm_per_v: 2620.0, resistance_ohm: 0.106095, inductance_uh: 14.2092, no_load_current_a: 1.9522}
  propeller: {diameter_in: 5.11, pitch_in: 4.778}
  battery: {cells: 3, capacity_mah: 660.0, internal_resistance_ohm: 0.061364}
