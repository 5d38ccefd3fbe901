# OPT_b34aa1c8: a Pareto-front design from `racemj optimize` (candidate c6259203b9efc836).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_b34aa1c8.yaml TRACK --gains docs/optimize/gains/OPT_b34aa1c8.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 10.48, lap_time_worst_s 13.33, energy_per_lap_wh 1.779, mass_kg 0.5307, peak_current_a 45, effort_v 11.6
name: OPT_b34aa1c8
shape: HS
wheelbase_front_mm: 225.1
wheelbase_rear_mm: 275.6
alpha_deg: 82.9
beta_deg: 90.0
frame: {arm_width_mm: 8.0, arm_thickness_mm: 4.3}
components:
  propeller: {mass_g: 3.267}
  battery:
    mass_g: 198.24
    size_mm: [78.18, 35.18, 35.18]
    position_mm: [0.0, 0.0, 46.74]
propulsion:
  motor: {kv_rpm_per_v: 2520.0, resistance_ohm: 0.114683, inductance_uh: 15.3593, no_load_current_a: 1.8776}
  propeller: {diameter_in: 4.41, pitch_in: 4.123}
  battery: {cells: 6, capacity_mah: 1120.0, internal_resistance_ohm: 0.072321}
