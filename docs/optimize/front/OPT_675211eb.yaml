# OPT_675211eb: a Pareto-front design from `racemj optimize` (candidate ffca8a009ce22174).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_675211eb.yaml TRACK --gains docs/optimize/gains/OPT_675211eb.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 14.07, lap_time_worst_s 17.69, energy_per_lap_wh 0.9181, mass_kg 0.4005, peak_current_a 28.36, effort_v 6.749
name: OPT_675211eb
shape: NSY
wheelbase_front_mm: 222.7
wheelbase_rear_mm: 228.9
alpha_deg: 74.7
beta_deg: 74.7
frame: {arm_width_mm: 8.7, arm_thickness_mm: 4.7}
components:
  propeller: {mass_g: 4.613}
  battery:
    mass_g: 60.18
    size_mm: [52.54, 23.64, 23.64]
    position_mm: [0.0, 0.0, 41.17]
propulsion:
  motor: {kv_rpm_per_v: 1870.0, resistance_ohm: 0.208264, inductance_uh: 27.8926, no_load_current_a: 1.3933}
  propeller: {diameter_in: 5.24, pitch_in: 5.188}
  battery: {cells: 3, capacity_mah: 680.0, internal_resistance_ohm: 0.059559}
