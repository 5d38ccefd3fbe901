# OPT_5c9ae7ad: a Pareto-front design from `racemj optimize` (candidate d05b36e79f57d068).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_5c9ae7ad.yaml TRACK --gains docs/optimize/gains/OPT_5c9ae7ad.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 10.95, lap_time_worst_s 13.74, energy_per_lap_wh 1.346, mass_kg 0.4688, peak_current_a 43.14, effort_v 12.01
name: OPT_5c9ae7ad
shape: SY
wheelbase_front_mm: 225.4
wheelbase_rear_mm: 236.8
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 8.1, arm_thickness_mm: 3.9}
components:
  propeller: {mass_g: 4.37}
  battery:
    mass_g: 136.29
    size_mm: [69.0, 31.05, 31.05]
    position_mm: [0.0, 0.0, 44.475]
propulsion:
  motor: {kv_rpm_per_v: 1960.0, resistance_ohm: 0.189577, inductance_uh: 25.3898, no_load_current_a: 1.4604}
  propeller: {diameter_in: 5.1, pitch_in: 3.901}
  battery: {cells: 6, capacity_mah: 770.0, internal_resistance_ohm: 0.105195}
