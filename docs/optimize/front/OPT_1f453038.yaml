# OPT_1f453038: a Pareto-front design from `racemj optimize` (candidate 5a0b468685050e62).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_1f453038.yaml TRACK --gains docs/optimize/gains/OPT_1f453038.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 11.28, lap_time_worst_s 14.23, energy_per_lap_wh 1.263, mass_kg 0.4584, peak_current_a 45, effort_v 8.67
name: OPT_1f453038
shape: HS
wheelbase_front_mm: 221.1
wheelbase_rear_mm: 294.0
alpha_deg: 78.6
beta_deg: 90.0
frame: {arm_width_mm: 8.3, arm_thickness_mm: 3.3}
components:
  propeller: {mass_g: 4.284}
  battery:
    mass_g: 127.44
    size_mm: [67.47, 30.36, 30.36]
    position_mm: [0.0, 0.0, 43.83]
propulsion:
  motor: {kv_rpm_per_v: 2370.0, resistance_ohm: 0.129659, inductance_uh: 17.365, no_load_current_a: 1.7659}
  propeller: {diameter_in: 5.05, pitch_in: 4.722}
  battery: {cells: 4, capacity_mah: 1080.0, internal_resistance_ohm: 0.05}
