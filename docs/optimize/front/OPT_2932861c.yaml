# OPT_2932861c: a Pareto-front design from `racemj optimize` (candidate 738e9c8ac38f75a2).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_2932861c.yaml TRACK --gains docs/optimize/gains/OPT_2932861c.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 10.91, lap_time_worst_s 13.76, energy_per_lap_wh 1.356, mass_kg 0.4624, peak_current_a 45, effort_v 12.22
name: OPT_2932861c
shape: NSY
wheelbase_front_mm: 224.0
wheelbase_rear_mm: 232.9
alpha_deg: 73.4
beta_deg: 73.4
frame: {arm_width_mm: 8.1, arm_thickness_mm: 3.2}
components:
  propeller: {mass_g: 3.984}
  battery:
    mass_g: 136.29
    size_mm: [69.0, 31.05, 31.05]
    position_mm: [0.0, 0.0, 44.125]
propulsion:
  motor: {kv_rpm_per_v: 1960.0, resistance_ohm: 0.189577, inductance_uh: 25.3898, no_load_current_a: 1.4604}
  propeller: {diameter_in: 4.87, pitch_in: 3.726}
  battery: {cells: 6, capacity_mah: 770.0, internal_resistance_ohm: 0.105195}
