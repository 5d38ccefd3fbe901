# OPT_fc573ee4: a Pareto-front design from `racemj optimize` (candidate 10f064649236afbb).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_fc573ee4.yaml TRACK --gains docs/optimize/gains/OPT_fc573ee4.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 11.17, lap_time_worst_s 14.04, energy_per_lap_wh 1.283, mass_kg 0.4666, peak_current_a 29.15, effort_v 12.17
name: OPT_fc573ee4
shape: HS
wheelbase_front_mm: 204.9
wheelbase_rear_mm: 217.6
alpha_deg: 78.7
beta_deg: 90.0
frame: {arm_width_mm: 8.0, arm_thickness_mm: 4.2}
components:
  propeller: {mass_g: 4.353}
  battery:
    mass_g: 134.52
    size_mm: [68.7, 30.92, 30.92]
    position_mm: [0.0, 0.0, 44.56]
propulsion:
  motor: {kv_rpm_per_v: 1750.0, resistance_ohm: 0.237806, inductance_uh: 31.849, no_load_current_a: 1.3039}
  propeller: {diameter_in: 5.09, pitch_in: 3.894}
  battery: {cells: 6, capacity_mah: 760.0, internal_resistance_ohm: 0.106579}
