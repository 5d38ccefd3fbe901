# OPT_881b676d: a Pareto-front design from `racemj optimize` (candidate cc25cba6ffa53d70).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_881b676d.yaml TRACK --gains docs/optimize/gains/OPT_881b676d.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 10.48, lap_time_worst_s 13.24, energy_per_lap_wh 1.76, mass_kg 0.5378, peak_current_a 45, effort_v 12.2
name: OPT_881b676d
shape: SY
wheelbase_front_mm: 222.2
wheelbase_rear_mm: 217.1
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 8.5, arm_thickness_mm: 4.2}
components:
  propeller: {mass_g: 4.301}
  battery:
    mass_g: 203.55
    size_mm: [78.87, 35.49, 35.49]
    position_mm: [0.0, 0.0, 46.845]
propulsion:
  motor: {kv_rpm_per_v: 2160.0, resistance_ohm: 0.156096, inductance_uh: 20.9057, no_load_current_a: 1.6094}
  propeller: {diameter_in: 5.06, pitch_in: 4.478}
  battery: {cells: 6, capacity_mah: 1150.0, internal_resistance_ohm: 0.070435}
