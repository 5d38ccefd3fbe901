# OPT_a463c880: a Pareto-front design from `racemj optimize` (candidate 1589c047255537f6).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_a463c880.yaml TRACK --gains docs/optimize/gains/OPT_a463c880.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 15.6, lap_time_worst_s 19.5, energy_per_lap_wh 0.8445, mass_kg 0.3896, peak_current_a 32.35, effort_v 6.298
name: OPT_a463c880
shape: SY
wheelbase_front_mm: 225.7
wheelbase_rear_mm: 210.4
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 8.4, arm_thickness_mm: 4.3}
components:
  propeller: {mass_g: 3.711}
  battery:
    mass_g: 57.525
    size_mm: [51.76, 23.29, 23.29]
    position_mm: [0.0, 0.0, 40.795]
propulsion:
  motor: {kv_rpm_per_v: 1700.0, resistance_ohm: 0.252, inductance_uh: 33.75, no_load_current_a: 1.2667}
  propeller: {diameter_in: 4.7, pitch_in: 4.489}
  battery: {cells: 3, capacity_mah: 650.0, internal_resistance_ohm: 0.062308}
