# OPT_bf95102c: a Pareto-front design from `racemj optimize` (candidate fb4bdbf238d4c641).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_bf95102c.yaml TRACK --gains docs/optimize/gains/OPT_bf95102c.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 14.97, lap_time_worst_s 18.97, energy_per_lap_wh 0.7919, mass_kg 0.3911, peak_current_a 37.11, effort_v 6.129
name: OPT_bf95102c
shape: SY
wheelbase_front_mm: 248.4
wheelbase_rear_mm: 249.7
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 8.6, arm_thickness_mm: 3.4}
components:
  propeller: {mass_g: 4.284}
  battery:
    mass_g: 59.295
    size_mm: [52.29, 23.53, 23.53]
    position_mm: [0.0, 0.0, 40.465]
propulsion:
  motor: {kv_rpm_per_v: 1980.0, resistance_ohm: 0.185767, inductance_uh: 24.8795, no_load_current_a: 1.4753}
  propeller: {diameter_in: 5.05, pitch_in: 4.747}
  battery: {cells: 3, capacity_mah: 670.0, internal_resistance_ohm: 0.060448}
