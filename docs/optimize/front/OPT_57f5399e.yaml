# OPT_57f5399e: a Pareto-front design from `racemj optimize` (candidate 04c46259fd2defed).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_57f5399e.yaml TRACK --gains docs/optimize/gains/OPT_57f5399e.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 10.23, lap_time_worst_s 13.07, energy_per_lap_wh 1.994, mass_kg 0.5687, peak_current_a 45, effort_v 12.21
name: OPT_57f5399e
shape: NSY
wheelbase_front_mm: 214.9
wheelbase_rear_mm: 288.7
alpha_deg: 83.0
beta_deg: 83.0
frame: {arm_width_mm: 8.5, arm_thickness_mm: 4.2}
components:
  propeller: {mass_g: 3.617}
  battery:
    mass_g: 233.64
    size_mm: [82.58, 37.16, 37.16]
    position_mm: [0.0, 0.0, 47.68]
propulsion:
  motor: {kv_rpm_per_v: 2540.0, resistance_ohm: 0.112884, inductance_uh: 15.1183, no_load_current_a: 1.8925}
  propeller: {diameter_in: 4.64, pitch_in: 4.338}
  battery: {cells: 6, capacity_mah: 1320.0, internal_resistance_ohm: 0.061364}
