# OPT_82109da2: a Pareto-front design from `racemj optimize` (candidate 0fa8b9835c301a0c).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_82109da2.yaml TRACK --gains docs/optimize/gains/OPT_82109da2.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 17.3, lap_time_worst_s 21.84, energy_per_lap_wh 0.6967, mass_kg 0.3918, peak_current_a 27.84, effort_v 5.941
name: OPT_82109da2
shape: SY
wheelbase_front_mm: 224.9
wheelbase_rear_mm: 220.5
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 8.0, arm_thickness_mm: 4.6}
components:
  propeller: {mass_g: 3.984}
  battery:
    mass_g: 57.525
    size_mm: [51.76, 23.29, 23.29]
    position_mm: [0.0, 0.0, 40.945]
propulsion:
  motor: {kv_rpm_per_v: 1750.0, resistance_ohm: 0.237806, inductance_uh: 31.849, no_load_current_a: 1.3039}
  propeller: {diameter_in: 4.87, pitch_in: 3.92}
  battery: {cells: 3, capacity_mah: 650.0, internal_resistance_ohm: 0.062308}
