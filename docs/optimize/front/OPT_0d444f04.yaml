# OPT_0d444f04: a Pareto-front design from `racemj optimize` (candidate bb18ac510b6a7148).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_0d444f04.yaml TRACK --gains docs/optimize/gains/OPT_0d444f04.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 11.64, lap_time_worst_s 14.63, energy_per_lap_wh 1.178, mass_kg 0.4529, peak_current_a 45, effort_v 6.382
name: OPT_0d444f04
shape: SY
wheelbase_front_mm: 225.2
wheelbase_rear_mm: 249.6
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 8.1, arm_thickness_mm: 3.3}
components:
  propeller: {mass_g: 4.353}
  battery:
    mass_g: 123.9
    size_mm: [66.84, 30.08, 30.08]
    position_mm: [0.0, 0.0, 43.69]
propulsion:
  motor: {kv_rpm_per_v: 2900.0, resistance_ohm: 0.086597, inductance_uh: 11.5978, no_load_current_a: 2.1608}
  propeller: {diameter_in: 5.09, pitch_in: 4.505}
  battery: {cells: 3, capacity_mah: 1400.0, internal_resistance_ohm: 0.028929}
