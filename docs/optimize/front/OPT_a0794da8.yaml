# OPT_a0794da8: a Pareto-front design from `racemj optimize` (candidate 99a54347fac7ca10).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_a0794da8.yaml TRACK --gains docs/optimize/gains/OPT_a0794da8.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 10.72, lap_time_worst_s 13.53, energy_per_lap_wh 1.5, mass_kg 0.4966, peak_current_a 45, effort_v 12.33
name: OPT_a0794da8
shape: SY
wheelbase_front_mm: 248.3
wheelbase_rear_mm: 285.2
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 8.6, arm_thickness_mm: 3.4}
components:
  propeller: {mass_g: 4.353}
  battery:
    mass_g: 162.84
    size_mm: [73.22, 32.95, 32.95]
    position_mm: [0.0, 0.0, 45.175]
propulsion:
  motor: {kv_rpm_per_v: 2020.0, resistance_ohm: 0.178483, inductance_uh: 23.9039, no_load_current_a: 1.5051}
  propeller: {diameter_in: 5.09, pitch_in: 3.894}
  battery: {cells: 6, capacity_mah: 920.0, internal_resistance_ohm: 0.088043}
