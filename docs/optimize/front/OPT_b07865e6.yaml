# OPT_b07865e6: a Pareto-front design from `racemj optimize` (candidate 2aa0348c4b37278e).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_b07865e6.yaml TRACK --gains docs/optimize/gains/OPT_b07865e6.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 10.72, lap_time_worst_s 13.61, energy_per_lap_wh 1.519, mass_kg 0.4934, peak_current_a 45, effort_v 12.61
name: OPT_b07865e6
shape: NSY
wheelbase_front_mm: 249.0
wheelbase_rear_mm: 285.2
alpha_deg: 83.1
beta_deg: 83.1
frame: {arm_width_mm: 8.6, arm_thickness_mm: 3.4}
components:
  propeller: {mass_g: 4.001}
  battery:
    mass_g: 161.07
    size_mm: [72.95, 32.83, 32.83]
    position_mm: [0.0, 0.0, 45.115]
propulsion:
  motor: {kv_rpm_per_v: 2020.0, resistance_ohm: 0.178483, inductance_uh: 23.9039, no_load_current_a: 1.5051}
  propeller: {diameter_in: 4.88, pitch_in: 3.733}
  battery: {cells: 6, capacity_mah: 910.0, internal_resistance_ohm: 0.089011}
