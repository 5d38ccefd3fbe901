# OPT_c426eb7a: a Pareto-front design from `racemj optimize` (candidate 8c481447c15dda93).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_c426eb7a.yaml TRACK --gains docs/optimize/gains/OPT_c426eb7a.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 13.77, lap_time_worst_s 17.35, energy_per_lap_wh 0.987, mass_kg 0.4005, peak_current_a 37.25, effort_v 6.695
name: OPT_c426eb7a
shape: HS
wheelbase_front_mm: 222.6
wheelbase_rear_mm: 245.3
alpha_deg: 73.1
beta_deg: 90.0
frame: {arm_width_mm: 8.3, arm_thickness_mm: 5.0}
components:
  propeller: {mass_g: 4.2}
  battery:
    mass_g: 60.18
    size_mm: [52.54, 23.64, 23.64]
    position_mm: [0.0, 0.0, 41.32]
propulsion:
  motor: {kv_rpm_per_v: 2170.0, resistance_ohm: 0.15466, inductance_uh: 20.7134, no_load_current_a: 1.6169}
  propeller: {diameter_in: 5.0, pitch_in: 4.975}
  battery: {cells: 3, capacity_mah: 680.0, internal_resistance_ohm: 0.059559}
