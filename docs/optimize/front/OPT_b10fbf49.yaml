# OPT_b10fbf49: a Pareto-front design from `racemj optimize` (candidate 41977d14bc7485c0).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_b10fbf49.yaml TRACK --gains docs/optimize/gains/OPT_b10fbf49.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 13.39, lap_time_worst_s 16.92, energy_per_lap_wh 1.395, mass_kg 0.5331, peak_current_a 35.35, effort_v 9.3
name: OPT_b10fbf49
shape: HS
wheelbase_front_mm: 223.3
wheelbase_rear_mm: 228.5
alpha_deg: 83.9
beta_deg: 90.0
frame: {arm_width_mm: 8.3, arm_thickness_mm: 5.1}
components:
  propeller: {mass_g: 4.116}
  battery:
    mass_g: 193.52
    size_mm: [77.56, 34.9, 34.9]
    position_mm: [0.0, 0.0, 47.0]
propulsion:
  motor: {kv_rpm_per_v: 1740.0, resistance_ohm: 0.240547, inductance_uh: 32.2161, no_load_current_a: 1.2965}
  propeller: {diameter_in: 4.95, pitch_in: 3.539}
  battery: {cells: 4, capacity_mah: 1640.0, internal_resistance_ohm: 0.032927}
