# OPT_aaa5e31b: a Pareto-front design from `racemj optimize` (candidate 4de9486e1ce2f696).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_aaa5e31b.yaml TRACK --gains docs/optimize/gains/OPT_aaa5e31b.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 16.34, lap_time_worst_s 20.56, energy_per_lap_wh 0.8385, mass_kg 0.3895, peak_current_a 34.61, effort_v 5.956
name: OPT_aaa5e31b
shape: HS
wheelbase_front_mm: 222.4
wheelbase_rear_mm: 207.3
alpha_deg: 84.3
beta_deg: 90.0
frame: {arm_width_mm: 8.5, arm_thickness_mm: 4.3}
components:
  propeller: {mass_g: 3.695}
  battery:
    mass_g: 57.525
    size_mm: [51.76, 23.29, 23.29]
    position_mm: [0.0, 0.0, 40.795]
propulsion:
  motor: {kv_rpm_per_v: 1860.0, resistance_ohm: 0.21051, inductance_uh: 28.1933, no_load_current_a: 1.3859}
  propeller: {diameter_in: 4.69, pitch_in: 2.978}
  battery: {cells: 3, capacity_mah: 650.0, internal_resistance_ohm: 0.062308}
