# OPT_612fd8a7: a Pareto-front design from `racemj optimize` (candidate 72247b857ab3b508).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_612fd8a7.yaml TRACK --gains docs/optimize/gains/OPT_612fd8a7.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 15.17, lap_time_worst_s 19.16, energy_per_lap_wh 0.7504, mass_kg 0.3866, peak_current_a 36.85, effort_v 6.193
name: OPT_612fd8a7
shape: HS
wheelbase_front_mm: 211.8
wheelbase_rear_mm: 218.6
alpha_deg: 78.9
beta_deg: 90.0
frame: {arm_width_mm: 8.1, arm_thickness_mm: 3.4}
components:
  propeller: {mass_g: 4.234}
  battery:
    mass_g: 59.295
    size_mm: [52.29, 23.53, 23.53]
    position_mm: [0.0, 0.0, 40.465]
propulsion:
  motor: {kv_rpm_per_v: 2000.0, resistance_ohm: 0.18207, inductance_uh: 24.3844, no_load_current_a: 1.4902}
  propeller: {diameter_in: 5.02, pitch_in: 4.016}
  battery: {cells: 3, capacity_mah: 670.0, internal_resistance_ohm: 0.060448}
