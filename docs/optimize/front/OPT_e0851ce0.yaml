# OPT_e0851ce0: a Pareto-front design from `racemj optimize` (candidate 8d3ac9a16871975d).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_e0851ce0.yaml TRACK --gains docs/optimize/gains/OPT_e0851ce0.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 13.04, lap_time_worst_s 16.38, energy_per_lap_wh 0.8903, mass_kg 0.4017, peak_current_a 37.88, effort_v 5.652
name: OPT_e0851ce0
shape: SY
wheelbase_front_mm: 248.7
wheelbase_rear_mm: 233.0
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 8.5, arm_thickness_mm: 3.9}
components:
  propeller: {mass_g: 4.508}
  battery:
    mass_g: 66.375
    size_mm: [54.29, 24.43, 24.43]
    position_mm: [0.0, 0.0, 41.165]
propulsion:
  motor: {kv_rpm_per_v: 2730.0, resistance_ohm: 0.097718, inductance_uh: 13.0872, no_load_current_a: 2.0341}
  propeller: {diameter_in: 5.18, pitch_in: 4.014}
  battery: {cells: 3, capacity_mah: 750.0, internal_resistance_ohm: 0.054}
