# OPT_99f20a04: a Pareto-front design from `racemj optimize` (candidate 1b0c5bc6d42b08dc).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_99f20a04.yaml TRACK --gains docs/optimize/gains/OPT_99f20a04.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 16.21, lap_time_worst_s 20.41, energy_per_lap_wh 0.8297, mass_kg 0.39, peak_current_a 31.77, effort_v 6.016
name: OPT_99f20a04
shape: SY
wheelbase_front_mm: 222.5
wheelbase_rear_mm: 207.9
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 8.5, arm_thickness_mm: 4.5}
components:
  propeller: {mass_g: 3.493}
  battery:
    mass_g: 57.525
    size_mm: [51.76, 23.29, 23.29]
    position_mm: [0.0, 0.0, 40.895]
propulsion:
  motor: {kv_rpm_per_v: 1680.0, resistance_ohm: 0.258036, inductance_uh: 34.5584, no_load_current_a: 1.2518}
  propeller: {diameter_in: 4.56, pitch_in: 4.241}
  battery: {cells: 3, capacity_mah: 650.0, internal_resistance_ohm: 0.062308}
