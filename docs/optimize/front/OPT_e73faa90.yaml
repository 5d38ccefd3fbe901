# OPT_e73faa90: a Pareto-front design from `racemj optimize` (candidate 8e04002ff68c0250).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_e73faa90.yaml TRACK --gains docs/optimize/gains/OPT_e73faa90.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 13.45, lap_time_worst_s 17.01, energy_per_lap_wh 1.373, mass_kg 0.4985, peak_current_a 45, effort_v 8.959
name: OPT_e73faa90
shape: NSY
wheelbase_front_mm: 213.9
wheelbase_rear_mm: 244.1
alpha_deg: 73.7
beta_deg: 73.7
frame: {arm_width_mm: 15.3, arm_thickness_mm: 5.0}
components:
  propeller: {mass_g: 3.952}
  battery:
    mass_g: 133.34
    size_mm: [68.5, 30.83, 30.83]
    position_mm: [0.0, 0.0, 44.915]
propulsion:
  motor: {kv_rpm_per_v: 2170.0, resistance_ohm: 0.15466, inductance_uh: 20.7134, no_load_current_a: 1.6169}
  propeller: {diameter_in: 4.85, pitch_in: 2.934}
  battery: {cells: 4, capacity_mah: 1130.0, internal_resistance_ohm: 0.047788}
