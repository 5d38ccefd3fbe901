# OPT_32ef5687: a Pareto-front design from `racemj optimize` (candidate 656cf69a62e9ea16).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_32ef5687.yaml TRACK --gains docs/optimize/gains/OPT_32ef5687.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 10.88, lap_time_worst_s 13.7, energy_per_lap_wh 1.363, mass_kg 0.4634, peak_current_a 45, effort_v 11.66
name: OPT_32ef5687
shape: NSY
wheelbase_front_mm: 248.0
wheelbase_rear_mm: 213.2
alpha_deg: 74.2
beta_deg: 74.2
frame: {arm_width_mm: 8.1, arm_thickness_mm: 3.2}
components:
  propeller: {mass_g: 4.183}
  battery:
    mass_g: 136.29
    size_mm: [69.0, 31.05, 31.05]
    position_mm: [0.0, 0.0, 44.125]
propulsion:
  motor: {kv_rpm_per_v: 1990.0, resistance_ohm: 0.183904, inductance_uh: 24.6301, no_load_current_a: 1.4827}
  propeller: {diameter_in: 4.99, pitch_in: 3.792}
  battery: {cells: 6, capacity_mah: 770.0, internal_resistance_ohm: 0.105195}
