# OPT_e4123ad7: a Pareto-front design from `racemj optimize` (candidate 636dcda8a7ac447a).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_e4123ad7.yaml TRACK --gains docs/optimize/gains/OPT_e4123ad7.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 14.4, lap_time_worst_s 18.12, energy_per_lap_wh 0.9101, mass_kg 0.3948, peak_current_a 30.98, effort_v 6.626
name: OPT_e4123ad7
shape: NSY
wheelbase_front_mm: 211.9
wheelbase_rear_mm: 210.9
alpha_deg: 84.3
beta_deg: 84.3
frame: {arm_width_mm: 8.1, arm_thickness_mm: 4.7}
components:
  propeller: {mass_g: 3.695}
  battery:
    mass_g: 61.95
    size_mm: [53.05, 23.87, 23.87]
    position_mm: [0.0, 0.0, 41.285]
propulsion:
  motor: {kv_rpm_per_v: 1850.0, resistance_ohm: 0.212792, inductance_uh: 28.4989, no_load_current_a: 1.3784}
  propeller: {diameter_in: 4.69, pitch_in: 4.69}
  battery: {cells: 3, capacity_mah: 700.0, internal_resistance_ohm: 0.057857}
