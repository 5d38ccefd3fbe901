# OPT_982e68f3: a Pareto-front design from `racemj optimize` (candidate 2936e7851db44621).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_982e68f3.yaml TRACK --gains docs/optimize/gains/OPT_982e68f3.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 13.81, lap_time_worst_s 17.34, energy_per_lap_wh 0.9348, mass_kg 0.3965, peak_current_a 29.92, effort_v 6.695
name: OPT_982e68f3
shape: HS
wheelbase_front_mm: 222.5
wheelbase_rear_mm: 210.9
alpha_deg: 83.1
beta_deg: 90.0
frame: {arm_width_mm: 8.1, arm_thickness_mm: 4.6}
components:
  propeller: {mass_g: 4.133}
  battery:
    mass_g: 61.95
    size_mm: [53.05, 23.87, 23.87]
    position_mm: [0.0, 0.0, 41.235]
propulsion:
  motor: {kv_rpm_per_v: 1870.0, resistance_ohm: 0.208264, inductance_uh: 27.8926, no_load_current_a: 1.3933}
  propeller: {diameter_in: 4.96, pitch_in: 4.935}
  battery: {cells: 3, capacity_mah: 700.0, internal_resistance_ohm: 0.057857}
