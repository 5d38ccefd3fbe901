# OPT_a81d3fbf: a Pareto-front design from `racemj optimize` (candidate 5ffff030189995ab).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_a81d3fbf.yaml TRACK --gains docs/optimize/gains/OPT_a81d3fbf.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 15.91, lap_time_worst_s 20.08, energy_per_lap_wh 0.7479, mass_kg 0.403, peak_current_a 27.56, effort_v 6.27
name: OPT_a81d3fbf
shape: NSY
wheelbase_front_mm: 247.8
wheelbase_rear_mm: 240.7
alpha_deg: 76.4
beta_deg: 76.4
frame: {arm_width_mm: 8.5, arm_thickness_mm: 3.9}
components:
  propeller: {mass_g: 4.318}
  battery:
    mass_g: 68.145
    size_mm: [54.77, 24.65, 24.65]
    position_mm: [0.0, 0.0, 41.275]
propulsion:
  motor: {kv_rpm_per_v: 1820.0, resistance_ohm: 0.219865, inductance_uh: 29.4462, no_load_current_a: 1.3561}
  propeller: {diameter_in: 5.07, pitch_in: 4.056}
  battery: {cells: 3, capacity_mah: 770.0, internal_resistance_ohm: 0.052597}
