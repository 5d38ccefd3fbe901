# OPT_09f5f0a4: a Pareto-front design from `racemj optimize` (candidate 3891704cc933cde4).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_09f5f0a4.yaml TRACK --gains docs/optimize/gains/OPT_09f5f0a4.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 13.55, lap_time_worst_s 17.06, energy_per_lap_wh 1.206, mass_kg 0.4632, peak_current_a 35.49, effort_v 8.986
name: OPT_09f5f0a4
shape: HS
wheelbase_front_mm: 225.1
wheelbase_rear_mm: 242.9
alpha_deg: 80.2
beta_deg: 90.0
frame: {arm_width_mm: 16.5, arm_thickness_mm: 4.7}
components:
  propeller: {mass_g: 4.116}
  battery:
    mass_g: 95.58
    size_mm: [61.3, 27.59, 27.59]
    position_mm: [0.0, 0.0, 43.145]
propulsion:
  motor: {kv_rpm_per_v: 1830.0, resistance_ohm: 0.217468, inductance_uh: 29.1252, no_load_current_a: 1.3635}
  propeller: {diameter_in: 4.95, pitch_in: 3.589}
  battery: {cells: 4, capacity_mah: 810.0, internal_resistance_ohm: 0.066667}
