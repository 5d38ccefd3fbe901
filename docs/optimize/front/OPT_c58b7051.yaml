# OPT_c58b7051: a Pareto-front design from `racemj optimize` (candidate f1124b4072574a2f).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_c58b7051.yaml TRACK --gains docs/optimize/gains/OPT_c58b7051.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 10.86, lap_time_worst_s 13.63, energy_per_lap_wh 1.472, mass_kg 0.4993, peak_current_a 42.86, effort_v 11.92
name: OPT_c58b7051
shape: HS
wheelbase_front_mm: 249.9
wheelbase_rear_mm: 217.8
alpha_deg: 73.6
beta_deg: 90.0
frame: {arm_width_mm: 8.9, arm_thickness_mm: 4.3}
components:
  propeller: {mass_g: 4.387}
  battery:
    mass_g: 161.07
    size_mm: [72.95, 32.83, 32.83]
    position_mm: [0.0, 0.0, 45.565]
propulsion:
  motor: {kv_rpm_per_v: 1940.0, resistance_ohm: 0.193506, inductance_uh: 25.916, no_load_current_a: 1.4455}
  propeller: {diameter_in: 5.11, pitch_in: 4.011}
  battery: {cells: 6, capacity_mah: 910.0, internal_resistance_ohm: 0.089011}
