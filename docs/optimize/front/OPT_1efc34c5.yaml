# OPT_1efc34c5: a Pareto-front design from `racemj optimize` (candidate 00630d8f0aaac503).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_1efc34c5.yaml TRACK --gains docs/optimize/gains/OPT_1efc34c5.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 13.18, lap_time_worst_s 16.74, energy_per_lap_wh 2.039, mass_kg 0.7114, peak_current_a 43.67, effort_v 14.25
name: OPT_1efc34c5
shape: HS
wheelbase_front_mm: 224.9
wheelbase_rear_mm: 204.1
alpha_deg: 81.0
beta_deg: 90.0
frame: {arm_width_mm: 11.4, arm_thickness_mm: 5.0}
components:
  propeller: {mass_g: 4.116}
  battery:
    mass_g: 362.85
    size_mm: [95.63, 43.04, 43.04]
    position_mm: [0.0, 0.0, 51.02]
propulsion:
  motor: {kv_rpm_per_v: 1600.0, resistance_ohm: 0.284484, inductance_uh: 38.1006, no_load_current_a: 1.1922}
  propeller: {diameter_in: 4.95, pitch_in: 2.995}
  battery: {cells: 6, capacity_mah: 2050.0, internal_resistance_ohm: 0.039512}
