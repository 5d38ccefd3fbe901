# OPT_3d437a7c: a Pareto-front design from `racemj optimize` (candidate dfc1d60b2c8cf731).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_3d437a7c.yaml TRACK --gains docs/optimize/gains/OPT_3d437a7c.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 16.4, lap_time_worst_s 20.56, energy_per_lap_wh 0.7403, mass_kg 0.3987, peak_current_a 23.01, effort_v 5.742
name: OPT_3d437a7c
shape: HS
wheelbase_front_mm: 225.1
wheelbase_rear_mm: 203.5
alpha_deg: 81.0
beta_deg: 90.0
frame: {arm_width_mm: 8.1, arm_thickness_mm: 5.0}
components:
  propeller: {mass_g: 4.578}
  battery:
    mass_g: 60.18
    size_mm: [52.54, 23.64, 23.64]
    position_mm: [0.0, 0.0, 41.32]
propulsion:
  motor: {kv_rpm_per_v: 1600.0, resistance_ohm: 0.284484, inductance_uh: 38.1006, no_load_current_a: 1.1922}
  propeller: {diameter_in: 5.22, pitch_in: 3.497}
  battery: {cells: 3, capacity_mah: 680.0, internal_resistance_ohm: 0.059559}
