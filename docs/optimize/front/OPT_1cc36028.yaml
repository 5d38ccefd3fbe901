# OPT_1cc36028: a Pareto-front design from `racemj optimize` (candidate f20f139b26e59208).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_1cc36028.yaml TRACK --gains docs/optimize/gains/OPT_1cc36028.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 15.89, lap_time_worst_s 19.94, energy_per_lap_wh 0.6441, mass_kg 0.4099, peak_current_a 20.8, effort_v 5.559
name: OPT_1cc36028
shape: SY
wheelbase_front_mm: 212.4
wheelbase_rear_mm: 219.8
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 10.4, arm_thickness_mm: 3.9}
components:
  propeller: {mass_g: 5.401}
  battery:
    mass_g: 68.145
    size_mm: [54.77, 24.65, 24.65]
    position_mm: [0.0, 0.0, 41.275]
propulsion:
  motor: {kv_rpm_per_v: 1660.0, resistance_ohm: 0.264291, inductance_uh: 35.3961, no_load_current_a: 1.2369}
  propeller: {diameter_in: 5.67, pitch_in: 4.536}
  battery: {cells: 3, capacity_mah: 770.0, internal_resistance_ohm: 0.052597}
