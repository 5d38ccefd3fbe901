# OPT_5dbf33dd: a Pareto-front design from `racemj optimize` (candidate 5ef5d8c9d8a0b656).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_5dbf33dd.yaml TRACK --gains docs/optimize/gains/OPT_5dbf33dd.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 10.57, lap_time_worst_s 13.3, energy_per_lap_wh 1.719, mass_kg 0.5386, peak_current_a 45, effort_v 12.13
name: OPT_5dbf33dd
shape: HS
wheelbase_front_mm: 242.7
wheelbase_rear_mm: 217.6
alpha_deg: 77.8
beta_deg: 90.0
frame: {arm_width_mm: 8.4, arm_thickness_mm: 4.7}
components:
  propeller: {mass_g: 4.318}
  battery:
    mass_g: 200.01
    size_mm: [78.41, 35.29, 35.29]
    position_mm: [0.0, 0.0, 46.995]
propulsion:
  motor: {kv_rpm_per_v: 2160.0, resistance_ohm: 0.156096, inductance_uh: 20.9057, no_load_current_a: 1.6094}
  propeller: {diameter_in: 5.07, pitch_in: 3.879}
  battery: {cells: 6, capacity_mah: 1130.0, internal_resistance_ohm: 0.071681}
