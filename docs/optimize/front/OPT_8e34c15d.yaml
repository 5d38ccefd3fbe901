# OPT_8e34c15d: a Pareto-front design from `racemj optimize` (candidate 40fb9577e7a026d1).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_8e34c15d.yaml TRACK --gains docs/optimize/gains/OPT_8e34c15d.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 16.54, lap_time_worst_s 20.77, energy_per_lap_wh 0.64, mass_kg 0.4067, peak_current_a 19.98, effort_v 5.394
name: OPT_8e34c15d
shape: NSY
wheelbase_front_mm: 212.8
wheelbase_rear_mm: 219.8
alpha_deg: 82.3
beta_deg: 82.3
frame: {arm_width_mm: 8.6, arm_thickness_mm: 4.5}
components:
  propeller: {mass_g: 4.899}
  battery:
    mass_g: 68.145
    size_mm: [54.77, 24.65, 24.65]
    position_mm: [0.0, 0.0, 41.575]
propulsion:
  motor: {kv_rpm_per_v: 1680.0, resistance_ohm: 0.258036, inductance_uh: 34.5584, no_load_current_a: 1.2518}
  propeller: {diameter_in: 5.4, pitch_in: 3.942}
  battery: {cells: 3, capacity_mah: 770.0, internal_resistance_ohm: 0.052597}
