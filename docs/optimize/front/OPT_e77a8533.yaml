# OPT_e77a8533: a Pareto-front design from `racemj optimize` (candidate ae877100fd9b58ac).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_e77a8533.yaml TRACK --gains docs/optimize/gains/OPT_e77a8533.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 13.36, lap_time_worst_s 16.93, energy_per_lap_wh 1.503, mass_kg 0.569, peak_current_a 33.93, effort_v 9.258
name: OPT_e77a8533
shape: NSY
wheelbase_front_mm: 223.8
wheelbase_rear_mm: 205.1
alpha_deg: 81.1
beta_deg: 81.1
frame: {arm_width_mm: 8.6, arm_thickness_mm: 4.4}
components:
  propeller: {mass_g: 4.017}
  battery:
    mass_g: 234.82
    size_mm: [82.72, 37.22, 37.22]
    position_mm: [0.0, 0.0, 47.81]
propulsion:
  motor: {kv_rpm_per_v: 1750.0, resistance_ohm: 0.237806, inductance_uh: 31.849, no_load_current_a: 1.3039}
  propeller: {diameter_in: 4.89, pitch_in: 3.814}
  battery: {cells: 4, capacity_mah: 1990.0, internal_resistance_ohm: 0.027136}
