# OPT_66a0ed10: a Pareto-front design from `racemj optimize` (candidate cab6a2e47d250efd).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_66a0ed10.yaml TRACK --gains docs/optimize/gains/OPT_66a0ed10.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 13.01, lap_time_worst_s 16.4, energy_per_lap_wh 0.9085, mass_kg 0.3957, peak_current_a 44.48, effort_v 5.795
name: OPT_66a0ed10
shape: SY
wheelbase_front_mm: 251.7
wheelbase_rear_mm: 233.4
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 8.5, arm_thickness_mm: 3.3}
components:
  propeller: {mass_g: 4.267}
  battery:
    mass_g: 65.49
    size_mm: [54.05, 24.32, 24.32]
    position_mm: [0.0, 0.0, 40.81]
propulsion:
  motor: {kv_rpm_per_v: 2730.0, resistance_ohm: 0.097718, inductance_uh: 13.0872, no_load_current_a: 2.0341}
  propeller: {diameter_in: 5.04, pitch_in: 4.435}
  battery: {cells: 3, capacity_mah: 740.0, internal_resistance_ohm: 0.05473}
