# OPT_7cc9dfd7: a Pareto-front design from `racemj optimize` (candidate 1914e30859c1164e).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_7cc9dfd7.yaml TRACK --gains docs/optimize/gains/OPT_7cc9dfd7.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 15.41, lap_time_worst_s 19.36, energy_per_lap_wh 0.8119, mass_kg 0.4012, peak_current_a 23.32, effort_v 6.35
name: OPT_7cc9dfd7
shape: SY
wheelbase_front_mm: 222.1
wheelbase_rear_mm: 228.9
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 8.2, arm_thickness_mm: 5.1}
components:
  propeller: {mass_g: 4.578}
  battery:
    mass_g: 60.18
    size_mm: [52.54, 23.64, 23.64]
    position_mm: [0.0, 0.0, 41.37]
propulsion:
  motor: {kv_rpm_per_v: 1660.0, resistance_ohm: 0.264291, inductance_uh: 35.3961, no_load_current_a: 1.2369}
  propeller: {diameter_in: 5.22, pitch_in: 3.811}
  battery: {cells: 3, capacity_mah: 680.0, internal_resistance_ohm: 0.059559}
