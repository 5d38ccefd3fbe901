# OPT_da3cf99f: a Pareto-front design from `racemj optimize` (candidate 38192f1d91ecc063).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_da3cf99f.yaml TRACK --gains docs/optimize/gains/OPT_da3cf99f.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 10.94, lap_time_worst_s 13.85, energy_per_lap_wh 1.352, mass_kg 0.4619, peak_current_a 45, effort_v 12.03
name: OPT_da3cf99f
shape: HS
wheelbase_front_mm: 224.1
wheelbase_rear_mm: 235.4
alpha_deg: 74.1
beta_deg: 90.0
frame: {arm_width_mm: 8.1, arm_thickness_mm: 3.1}
components:
  propeller: {mass_g: 3.984}
  battery:
    mass_g: 136.29
    size_mm: [69.0, 31.05, 31.05]
    position_mm: [0.0, 0.0, 44.075]
propulsion:
  motor: {kv_rpm_per_v: 1990.0, resistance_ohm: 0.183904, inductance_uh: 24.6301, no_load_current_a: 1.4827}
  propeller: {diameter_in: 4.87, pitch_in: 3.726}
  battery: {cells: 6, capacity_mah: 770.0, internal_resistance_ohm: 0.105195}
