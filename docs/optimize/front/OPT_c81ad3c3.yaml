# OPT_c81ad3c3: a Pareto-front design from `racemj optimize` (candidate 4ba733ae9b79e122).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_c81ad3c3.yaml TRACK --gains docs/optimize/gains/OPT_c81ad3c3.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 15.81, lap_time_worst_s 19.81, energy_per_lap_wh 0.7861, mass_kg 0.4008, peak_current_a 25.44, effort_v 6.157
name: OPT_c81ad3c3
shape: NSY
wheelbase_front_mm: 222.1
wheelbase_rear_mm: 228.9
alpha_deg: 82.4
beta_deg: 82.4
frame: {arm_width_mm: 8.1, arm_thickness_mm: 5.1}
components:
  propeller: {mass_g: 4.578}
  battery:
    mass_g: 60.18
    size_mm: [52.54, 23.64, 23.64]
    position_mm: [0.0, 0.0, 41.37]
propulsion:
  motor: {kv_rpm_per_v: 1670.0, resistance_ohm: 0.261135, inductance_uh: 34.9735, no_load_current_a: 1.2443}
  propeller: {diameter_in: 5.22, pitch_in: 3.732}
  battery: {cells: 3, capacity_mah: 680.0, internal_resistance_ohm: 0.059559}
