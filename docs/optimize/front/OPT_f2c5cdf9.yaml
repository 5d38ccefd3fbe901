# OPT_f2c5cdf9: a Pareto-front design from `racemj optimize` (candidate 3b8b99334eda1fd7).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_f2c5cdf9.yaml TRACK --gains docs/optimize/gains/OPT_f2c5cdf9.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 12.24, lap_time_worst_s 15.43, energy_per_lap_wh 1.032, mass_kg 0.415, peak_current_a 45, effort_v 6.121
name: OPT_f2c5cdf9
shape: NSY
wheelbase_front_mm: 251.6
wheelbase_rear_mm: 249.6
alpha_deg: 77.1
beta_deg: 77.1
frame: {arm_width_mm: 8.4, arm_thickness_mm: 3.3}
components:
  propeller: {mass_g: 4.133}
  battery:
    mass_g: 84.96
    size_mm: [58.94, 26.53, 26.53]
    position_mm: [0.0, 0.0, 41.915]
propulsion:
  motor: {kv_rpm_per_v: 2900.0, resistance_ohm: 0.086597, inductance_uh: 11.5978, no_load_current_a: 2.1608}
  propeller: {diameter_in: 4.96, pitch_in: 4.39}
  battery: {cells: 3, capacity_mah: 960.0, internal_resistance_ohm: 0.042187}
