# OPT_d3da4204: a Pareto-front design from `racemj optimize` (candidate f268193b1c2a79b4).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_d3da4204.yaml TRACK --gains docs/optimize/gains/OPT_d3da4204.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 14.3, lap_time_worst_s 17.95, energy_per_lap_wh 0.8699, mass_kg 0.3975, peak_current_a 24.52, effort_v 6.638
name: OPT_d3da4204
shape: HS
wheelbase_front_mm: 223.0
wheelbase_rear_mm: 205.4
alpha_deg: 82.6
beta_deg: 90.0
frame: {arm_width_mm: 8.1, arm_thickness_mm: 4.8}
components:
  propeller: {mass_g: 4.578}
  battery:
    mass_g: 60.18
    size_mm: [52.54, 23.64, 23.64]
    position_mm: [0.0, 0.0, 41.22]
propulsion:
  motor: {kv_rpm_per_v: 1720.0, resistance_ohm: 0.246174, inductance_uh: 32.9697, no_load_current_a: 1.2816}
  propeller: {diameter_in: 5.22, pitch_in: 4.959}
  battery: {cells: 3, capacity_mah: 680.0, internal_resistance_ohm: 0.059559}
