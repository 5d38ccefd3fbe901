# OPT_f6f26415: a Pareto-front design from `racemj optimize` (candidate 444982b86fab26bc).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_f6f26415.yaml TRACK --gains docs/optimize/gains/OPT_f6f26415.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 17.51, lap_time_worst_s 22, energy_per_lap_wh 0.7102, mass_kg 0.4004, peak_current_a 23.09, effort_v 6.2
name: OPT_f6f26415
shape: NSY
wheelbase_front_mm: 214.5
wheelbase_rear_mm: 228.9
alpha_deg: 82.1
beta_deg: 82.1
frame: {arm_width_mm: 8.0, arm_thickness_mm: 4.9}
components:
  propeller: {mass_g: 4.578}
  battery:
    mass_g: 61.95
    size_mm: [53.05, 23.87, 23.87]
    position_mm: [0.0, 0.0, 41.385]
propulsion:
  motor: {kv_rpm_per_v: 1520.0, resistance_ohm: 0.315218, inductance_uh: 42.2167, no_load_current_a: 1.1325}
  propeller: {diameter_in: 5.22, pitch_in: 3.158}
  battery: {cells: 3, capacity_mah: 700.0, internal_resistance_ohm: 0.057857}
