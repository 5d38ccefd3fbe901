# OPT_d93d7189: a Pareto-front design from `racemj optimize` (candidate e795d695d5e852c6).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_d93d7189.yaml TRACK --gains docs/optimize/gains/OPT_d93d7189.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 13.34, lap_time_worst_s 16.9, energy_per_lap_wh 1.556, mass_kg 0.5786, peak_current_a 38.68, effort_v 9.472
name: OPT_d93d7189
shape: SY
wheelbase_front_mm: 225.0
wheelbase_rear_mm: 242.8
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 11.2, arm_thickness_mm: 4.7}
components:
  propeller: {mass_g: 4.116}
  battery:
    mass_g: 230.1
    size_mm: [82.16, 36.97, 36.97]
    position_mm: [0.0, 0.0, 47.835]
propulsion:
  motor: {kv_rpm_per_v: 1830.0, resistance_ohm: 0.217468, inductance_uh: 29.1252, no_load_current_a: 1.3635}
  propeller: {diameter_in: 4.95, pitch_in: 3.539}
  battery: {cells: 4, capacity_mah: 1950.0, internal_resistance_ohm: 0.027692}
