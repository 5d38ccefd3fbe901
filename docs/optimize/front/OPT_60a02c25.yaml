# OPT_60a02c25: a Pareto-front design from `racemj optimize` (candidate 59ceab2169f97714).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_60a02c25.yaml TRACK --gains docs/optimize/gains/OPT_60a02c25.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 11.12, lap_time_worst_s 13.97, energy_per_lap_wh 1.294, mass_kg 0.4684, peak_current_a 29.49, effort_v 12.37
name: OPT_60a02c25
shape: NSY
wheelbase_front_mm: 204.3
wheelbase_rear_mm: 219.4
alpha_deg: 78.7
beta_deg: 78.7
frame: {arm_width_mm: 8.0, arm_thickness_mm: 4.2}
components:
  propeller: {mass_g: 4.353}
  battery:
    mass_g: 136.29
    size_mm: [69.0, 31.05, 31.05]
    position_mm: [0.0, 0.0, 44.625]
propulsion:
  motor: {kv_rpm_per_v: 1750.0, resistance_ohm: 0.237806, inductance_uh: 31.849, no_load_current_a: 1.3039}
  propeller: {diameter_in: 5.09, pitch_in: 3.894}
  battery: {cells: 6, capacity_mah: 770.0, internal_resistance_ohm: 0.105195}
