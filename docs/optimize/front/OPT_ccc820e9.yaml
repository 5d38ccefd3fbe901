# OPT_ccc820e9: a Pareto-front design from `racemj optimize` (candidate c399ed52ec8e3b80).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_ccc820e9.yaml TRACK --gains docs/optimize/gains/OPT_ccc820e9.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 13.69, lap_time_worst_s 17.31, energy_per_lap_wh 1.277, mass_kg 0.4132, peak_current_a 45, effort_v 8.298
name: OPT_ccc820e9
shape: HS
wheelbase_front_mm: 223.1
wheelbase_rear_mm: 205.1
alpha_deg: 73.0
beta_deg: 90.0
frame: {arm_width_mm: 8.1, arm_thickness_mm: 5.1}
components:
  propeller: {mass_g: 2.439}
  battery:
    mass_g: 82.6
    size_mm: [58.39, 26.28, 26.28]
    position_mm: [0.0, 0.0, 42.69]
propulsion:
  motor: {kv_rpm_per_v: 2800.0, resistance_ohm: 0.092893, inductance_uh: 12.441, no_load_current_a: 2.0863}
  propeller: {diameter_in: 3.81, pitch_in: 2.705}
  battery: {cells: 4, capacity_mah: 700.0, internal_resistance_ohm: 0.077143}
