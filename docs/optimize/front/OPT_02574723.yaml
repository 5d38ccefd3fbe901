# OPT_02574723: a Pareto-front design from `racemj optimize` (candidate 197b35fc74df6050).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_02574723.yaml TRACK --gains docs/optimize/gains/OPT_02574723.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 16.09, lap_time_worst_s 20.31, energy_per_lap_wh 0.8275, mass_kg 0.3902, peak_current_a 30.93, effort_v 6.058
name: OPT_02574723
shape: SY
wheelbase_front_mm: 222.5
wheelbase_rear_mm: 210.4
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
  propeller: {diameter_in: 4.56, pitch_in: 4.309}
  battery: {cells: 3, capacity_mah: 650.0, internal_resistance_ohm: 0.062308}
