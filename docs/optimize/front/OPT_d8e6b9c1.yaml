# OPT_d8e6b9c1: a Pareto-front design from `racemj optimize` (candidate 6e637e51767e14b8).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_d8e6b9c1.yaml TRACK --gains docs/optimize/gains/OPT_d8e6b9c1.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 10.74, lap_time_worst_s 13.58, energy_per_lap_wh 1.492, mass_kg 0.4948, peak_current_a 45, effort_v 12.29
name: OPT_d8e6b9c1
shape: SY
wheelbase_front_mm: 248.3
wheelbase_rear_mm: 285.2
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 8.6, arm_thickness_mm: 3.4}
components:
  propeller: {mass_g: 4.353}
  battery:
    mass_g: 161.07
    size_mm: [72.95, 32.83, 32.83]
    position_mm: [0.0, 0.0, 45.115]
propulsion:
  motor: {kv_rpm_per_v: 2020.0, resistance_ohm: 0.178483, inductance_uh: 23.9039, no_load_current_a: 1.5051}
  propeller: {diameter_in: 5.09, pitch_in: 3.894}
  battery: {cells: 6, capacity_mah: 910.0, internal_resistance_ohm: 0.089011}
