# OPT_882a6d1b: a Pareto-front design from `racemj optimize` (candidate 8ac04f49181cfefd).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_882a6d1b.yaml TRACK --gains docs/optimize/gains/OPT_882a6d1b.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 11.32, lap_time_worst_s 14.26, energy_per_lap_wh 1.24, mass_kg 0.4559, peak_current_a 45, effort_v 8.19
name: OPT_882a6d1b
shape: HS
wheelbase_front_mm: 221.1
wheelbase_rear_mm: 223.3
alpha_deg: 78.6
beta_deg: 90.0
frame: {arm_width_mm: 8.5, arm_thickness_mm: 3.3}
components:
  propeller: {mass_g: 4.284}
  battery:
    mass_g: 127.44
    size_mm: [67.47, 30.36, 30.36]
    position_mm: [0.0, 0.0, 43.83]
propulsion:
  motor: {kv_rpm_per_v: 2370.0, resistance_ohm: 0.129659, inductance_uh: 17.365, no_load_current_a: 1.7659}
  propeller: {diameter_in: 5.05, pitch_in: 4.722}
  battery: {cells: 4, capacity_mah: 1080.0, internal_resistance_ohm: 0.05}
