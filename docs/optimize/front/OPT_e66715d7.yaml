# OPT_e66715d7: a Pareto-front design from `racemj optimize` (candidate d541a63675f9ede9).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_e66715d7.yaml TRACK --gains docs/optimize/gains/OPT_e66715d7.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 17.43, lap_time_worst_s 21.88, energy_per_lap_wh 0.7102, mass_kg 0.4002, peak_current_a 22.37, effort_v 6.12
name: OPT_e66715d7
shape: NSY
wheelbase_front_mm: 214.5
wheelbase_rear_mm: 219.1
alpha_deg: 81.6
beta_deg: 81.6
frame: {arm_width_mm: 8.6, arm_thickness_mm: 4.9}
components:
  propeller: {mass_g: 4.578}
  battery:
    mass_g: 60.18
    size_mm: [52.54, 23.64, 23.64]
    position_mm: [0.0, 0.0, 41.27]
propulsion:
  motor: {kv_rpm_per_v: 1530.0, resistance_ohm: 0.311111, inductance_uh: 41.6667, no_load_current_a: 1.14}
  propeller: {diameter_in: 5.22, pitch_in: 3.158}
  battery: {cells: 3, capacity_mah: 680.0, internal_resistance_ohm: 0.059559}
