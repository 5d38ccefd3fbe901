# OPT_ba16883e: a Pareto-front design from `racemj optimize` (candidate 49703c93836e006f).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_ba16883e.yaml TRACK --gains docs/optimize/gains/OPT_ba16883e.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 15.69, lap_time_worst_s 19.65, energy_per_lap_wh 0.7902, mass_kg 0.4032, peak_current_a 25.74, effort_v 6.162
name: OPT_ba16883e
shape: SY
wheelbase_front_mm: 221.8
wheelbase_rear_mm: 204.1
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 8.1, arm_thickness_mm: 4.7}
components:
  propeller: {mass_g: 4.648}
  battery:
    mass_g: 66.375
    size_mm: [54.29, 24.43, 24.43]
    position_mm: [0.0, 0.0, 41.565]
propulsion:
  motor: {kv_rpm_per_v: 1720.0, resistance_ohm: 0.246174, inductance_uh: 32.9697, no_load_current_a: 1.2816}
  propeller: {diameter_in: 5.26, pitch_in: 3.524}
  battery: {cells: 3, capacity_mah: 750.0, internal_resistance_ohm: 0.054}
