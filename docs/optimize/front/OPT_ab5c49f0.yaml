# OPT_ab5c49f0: a Pareto-front design from `racemj optimize` (candidate 1770f12ac9aad893).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_ab5c49f0.yaml TRACK --gains docs/optimize/gains/OPT_ab5c49f0.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 13.26, lap_time_worst_s 16.82, energy_per_lap_wh 1.751, mass_kg 0.6145, peak_current_a 45, effort_v 9.357
name: OPT_ab5c49f0
shape: HS
wheelbase_front_mm: 230.7
wheelbase_rear_mm: 261.0
alpha_deg: 72.5
beta_deg: 90.0
frame: {arm_width_mm: 15.5, arm_thickness_mm: 5.0}
components:
  propeller: {mass_g: 4.017}
  battery:
    mass_g: 244.26
    size_mm: [83.82, 37.72, 37.72]
    position_mm: [0.0, 0.0, 48.36]
propulsion:
  motor: {kv_rpm_per_v: 2170.0, resistance_ohm: 0.15466, inductance_uh: 20.7134, no_load_current_a: 1.6169}
  propeller: {diameter_in: 4.89, pitch_in: 2.958}
  battery: {cells: 4, capacity_mah: 2070.0, internal_resistance_ohm: 0.026087}
