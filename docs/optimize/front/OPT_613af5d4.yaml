# OPT_613af5d4: a Pareto-front design from `racemj optimize` (candidate 0f90db0917e5a265).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_613af5d4.yaml TRACK --gains docs/optimize/gains/OPT_613af5d4.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 12.76, lap_time_worst_s 16.01, energy_per_lap_wh 0.9035, mass_kg 0.4, peak_current_a 42.17, effort_v 5.794
name: OPT_613af5d4
shape: HS
wheelbase_front_mm: 242.6
wheelbase_rear_mm: 253.3
alpha_deg: 79.1
beta_deg: 90.0
frame: {arm_width_mm: 8.3, arm_thickness_mm: 3.3}
components:
  propeller: {mass_g: 4.49}
  battery:
    mass_g: 69.03
    size_mm: [55.0, 24.75, 24.75]
    position_mm: [0.0, 0.0, 41.025]
propulsion:
  motor: {kv_rpm_per_v: 2820.0, resistance_ohm: 0.09158, inductance_uh: 12.2652, no_load_current_a: 2.1012}
  propeller: {diameter_in: 5.17, pitch_in: 3.903}
  battery: {cells: 3, capacity_mah: 780.0, internal_resistance_ohm: 0.051923}
