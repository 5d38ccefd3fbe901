# OPT_8a104020: a Pareto-front design from `racemj optimize` (candidate 9b34f4e99823145c).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_8a104020.yaml TRACK --gains docs/optimize/gains/OPT_8a104020.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 15.75, lap_time_worst_s 19.85, energy_per_lap_wh 0.6787, mass_kg 0.4086, peak_current_a 21.01, effort_v 5.67
name: OPT_8a104020
shape: HS
wheelbase_front_mm: 216.4
wheelbase_rear_mm: 219.3
alpha_deg: 84.9
beta_deg: 90.0
frame: {arm_width_mm: 8.5, arm_thickness_mm: 4.7}
components:
  propeller: {mass_g: 4.845}
  battery:
    mass_g: 69.03
    size_mm: [55.0, 24.75, 24.75]
    position_mm: [0.0, 0.0, 41.725]
propulsion:
  motor: {kv_rpm_per_v: 1660.0, resistance_ohm: 0.264291, inductance_uh: 35.3961, no_load_current_a: 1.2369}
  propeller: {diameter_in: 5.37, pitch_in: 5.021}
  battery: {cells: 3, capacity_mah: 780.0, internal_resistance_ohm: 0.051923}
