# OPT_627d661e: a Pareto-front design from `racemj optimize` (candidate c1c203e79d2d1ab9).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_627d661e.yaml TRACK --gains docs/optimize/gains/OPT_627d661e.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 13.5, lap_time_worst_s 17.03, energy_per_lap_wh 1.236, mass_kg 0.4799, peak_current_a 32.4, effort_v 9.163
name: OPT_627d661e
shape: SY
wheelbase_front_mm: 222.7
wheelbase_rear_mm: 210.8
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 8.1, arm_thickness_mm: 5.3}
components:
  propeller: {mass_g: 3.968}
  battery:
    mass_g: 141.6
    size_mm: [69.89, 31.45, 31.45]
    position_mm: [0.0, 0.0, 45.375]
propulsion:
  motor: {kv_rpm_per_v: 1720.0, resistance_ohm: 0.246174, inductance_uh: 32.9697, no_load_current_a: 1.2816}
  propeller: {diameter_in: 4.86, pitch_in: 3.548}
  battery: {cells: 4, capacity_mah: 1200.0, internal_resistance_ohm: 0.045}
