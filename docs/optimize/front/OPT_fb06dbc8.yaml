# OPT_fb06dbc8: a Pareto-front design from `racemj optimize` (candidate 5580d9b5c8bb6cc3).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_fb06dbc8.yaml TRACK --gains docs/optimize/gains/OPT_fb06dbc8.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 13.42, lap_time_worst_s 16.96, energy_per_lap_wh 1.323, mass_kg 0.5194, peak_current_a 31.55, effort_v 9.112
name: OPT_fb06dbc8
shape: HS
wheelbase_front_mm: 231.3
wheelbase_rear_mm: 205.1
alpha_deg: 73.1
beta_deg: 90.0
frame: {arm_width_mm: 8.1, arm_thickness_mm: 4.7}
components:
  propeller: {mass_g: 4.116}
  battery:
    mass_g: 184.08
    size_mm: [76.27, 34.32, 34.32]
    position_mm: [0.0, 0.0, 46.51]
propulsion:
  motor: {kv_rpm_per_v: 1720.0, resistance_ohm: 0.246174, inductance_uh: 32.9697, no_load_current_a: 1.2816}
  propeller: {diameter_in: 4.95, pitch_in: 3.514}
  battery: {cells: 4, capacity_mah: 1560.0, internal_resistance_ohm: 0.034615}
