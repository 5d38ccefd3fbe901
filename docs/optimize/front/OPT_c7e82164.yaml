# OPT_c7e82164: a Pareto-front design from `racemj optimize` (candidate 8afa95fbeda0dda4).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_c7e82164.yaml TRACK --gains docs/optimize/gains/OPT_c7e82164.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 13.78, lap_time_worst_s 17.35, energy_per_lap_wh 0.8438, mass_kg 0.3949, peak_current_a 38.4, effort_v 5.333
name: OPT_c7e82164
shape: SY
wheelbase_front_mm: 212.5
wheelbase_rear_mm: 219.9
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 8.6, arm_thickness_mm: 4.4}
components:
  propeller: {mass_g: 4.318}
  battery:
    mass_g: 59.295
    size_mm: [52.29, 23.53, 23.53]
    position_mm: [0.0, 0.0, 40.965]
propulsion:
  motor: {kv_rpm_per_v: 2560.0, resistance_ohm: 0.111127, inductance_uh: 14.883, no_load_current_a: 1.9075}
  propeller: {diameter_in: 5.07, pitch_in: 3.726}
  battery: {cells: 3, capacity_mah: 670.0, internal_resistance_ohm: 0.060448}
