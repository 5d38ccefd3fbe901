# OPT_df087e4f: a Pareto-front design from `racemj optimize` (candidate 1d7cdd83b7b32aa3).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_df087e4f.yaml TRACK --gains docs/optimize/gains/OPT_df087e4f.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 10.6, lap_time_worst_s 13.36, energy_per_lap_wh 1.704, mass_kg 0.54, peak_current_a 45, effort_v 12.58
name: OPT_df087e4f
shape: SY
wheelbase_front_mm: 224.3
wheelbase_rear_mm: 218.8
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 9.3, arm_thickness_mm: 4.6}
components:
  propeller: {mass_g: 4.318}
  battery:
    mass_g: 200.01
    size_mm: [78.41, 35.29, 35.29]
    position_mm: [0.0, 0.0, 46.945]
propulsion:
  motor: {kv_rpm_per_v: 2120.0, resistance_ohm: 0.162042, inductance_uh: 21.702, no_load_current_a: 1.5796}
  propeller: {diameter_in: 5.07, pitch_in: 3.879}
  battery: {cells: 6, capacity_mah: 1130.0, internal_resistance_ohm: 0.071681}
