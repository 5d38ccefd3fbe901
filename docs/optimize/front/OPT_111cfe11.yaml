# OPT_111cfe11: a Pareto-front design from `racemj optimize` (candidate 78cf112aa7da4a2b).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_111cfe11.yaml TRACK --gains docs/optimize/gains/OPT_111cfe11.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 11.3, lap_time_worst_s 14.22, energy_per_lap_wh 1.229, mass_kg 0.4561, peak_current_a 45, effort_v 8.093
name: OPT_111cfe11
shape: HS
wheelbase_front_mm: 221.1
wheelbase_rear_mm: 223.9
alpha_deg: 73.6
beta_deg: 90.0
frame: {arm_width_mm: 8.4, arm_thickness_mm: 3.3}
components:
  propeller: {mass_g: 4.387}
  battery:
    mass_g: 127.44
    size_mm: [67.47, 30.36, 30.36]
    position_mm: [0.0, 0.0, 43.83]
propulsion:
  motor: {kv_rpm_per_v: 2370.0, resistance_ohm: 0.129659, inductance_uh: 17.365, no_load_current_a: 1.7659}
  propeller: {diameter_in: 5.11, pitch_in: 4.727}
  battery: {cells: 4, capacity_mah: 1080.0, internal_resistance_ohm: 0.05}
