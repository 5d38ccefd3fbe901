# OPT_6ee2fa39: a Pareto-front design from `racemj optimize` (candidate faa91c4e2bd46abe).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_6ee2fa39.yaml TRACK --gains docs/optimize/gains/OPT_6ee2fa39.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 10.51, lap_time_worst_s 13.27, energy_per_lap_wh 1.743, mass_kg 0.5322, peak_current_a 45, effort_v 11.97
name: OPT_6ee2fa39
shape: SY
wheelbase_front_mm: 222.2
wheelbase_rear_mm: 217.1
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 8.1, arm_thickness_mm: 4.1}
components:
  propeller: {mass_g: 4.234}
  battery:
    mass_g: 200.01
    size_mm: [78.41, 35.29, 35.29]
    position_mm: [0.0, 0.0, 46.695]
propulsion:
  motor: {kv_rpm_per_v: 2160.0, resistance_ohm: 0.156096, inductance_uh: 20.9057, no_load_current_a: 1.6094}
  propeller: {diameter_in: 5.02, pitch_in: 4.418}
  battery: {cells: 6, capacity_mah: 1130.0, internal_resistance_ohm: 0.071681}
