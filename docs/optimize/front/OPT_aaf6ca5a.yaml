# OPT_aaf6ca5a: a Pareto-front design from `racemj optimize` (candidate eb26baf6e63dba0e).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_aaf6ca5a.yaml TRACK --gains docs/optimize/gains/OPT_aaf6ca5a.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 13.52, lap_time_worst_s 17.05, energy_per_lap_wh 1.262, mass_kg 0.4635, peak_current_a 45, effort_v 8.755
name: OPT_aaf6ca5a
shape: SY
wheelbase_front_mm: 230.7
wheelbase_rear_mm: 245.2
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 16.0, arm_thickness_mm: 5.0}
components:
  propeller: {mass_g: 4.017}
  battery:
    mass_g: 93.22
    size_mm: [60.8, 27.36, 27.36]
    position_mm: [0.0, 0.0, 43.18]
propulsion:
  motor: {kv_rpm_per_v: 2160.0, resistance_ohm: 0.156096, inductance_uh: 20.9057, no_load_current_a: 1.6094}
  propeller: {diameter_in: 4.89, pitch_in: 2.958}
  battery: {cells: 4, capacity_mah: 790.0, internal_resistance_ohm: 0.068354}
