# OPT_691bf9fd: a Pareto-front design from `racemj optimize` (candidate ca11f9795e6ad915).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_691bf9fd.yaml TRACK --gains docs/optimize/gains/OPT_691bf9fd.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 12.78, lap_time_worst_s 16.02, energy_per_lap_wh 0.8907, mass_kg 0.3996, peak_current_a 36.52, effort_v 5.743
name: OPT_691bf9fd
shape: HS
wheelbase_front_mm: 225.2
wheelbase_rear_mm: 224.3
alpha_deg: 79.4
beta_deg: 90.0
frame: {arm_width_mm: 9.2, arm_thickness_mm: 3.2}
components:
  propeller: {mass_g: 4.49}
  battery:
    mass_g: 69.03
    size_mm: [55.0, 24.75, 24.75]
    position_mm: [0.0, 0.0, 40.975]
propulsion:
  motor: {kv_rpm_per_v: 2780.0, resistance_ohm: 0.094234, inductance_uh: 12.6207, no_load_current_a: 2.0714}
  propeller: {diameter_in: 5.17, pitch_in: 3.903}
  battery: {cells: 3, capacity_mah: 780.0, internal_resistance_ohm: 0.051923}
