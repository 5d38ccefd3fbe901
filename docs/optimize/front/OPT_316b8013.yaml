# OPT_316b8013: a Pareto-front design from `racemj optimize` (candidate 26c5a8ccd2921b61).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_316b8013.yaml TRACK --gains docs/optimize/gains/OPT_316b8013.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 13.26, lap_time_worst_s 16.84, energy_per_lap_wh 1.729, mass_kg 0.61, peak_current_a 45, effort_v 9.482
name: OPT_316b8013
shape: SY
wheelbase_front_mm: 214.0
wheelbase_rear_mm: 244.1
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 14.8, arm_thickness_mm: 5.0}
components:
  propeller: {mass_g: 3.952}
  battery:
    mass_g: 246.62
    size_mm: [84.08, 37.84, 37.84]
    position_mm: [0.0, 0.0, 48.42]
propulsion:
  motor: {kv_rpm_per_v: 2250.0, resistance_ohm: 0.143858, inductance_uh: 19.2667, no_load_current_a: 1.6765}
  propeller: {diameter_in: 4.85, pitch_in: 2.934}
  battery: {cells: 4, capacity_mah: 2090.0, internal_resistance_ohm: 0.025837}
