# OPT_d250cd55: a Pareto-front design from `racemj optimize` (candidate 3f61c33d7f1fad91).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_d250cd55.yaml TRACK --gains docs/optimize/gains/OPT_d250cd55.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 13.67, lap_time_worst_s 17.21, energy_per_lap_wh 1.048, mass_kg 0.4146, peak_current_a 30.73, effort_v 8.77
name: OPT_d250cd55
shape: HS
wheelbase_front_mm: 223.2
wheelbase_rear_mm: 205.1
alpha_deg: 80.5
beta_deg: 90.0
frame: {arm_width_mm: 8.6, arm_thickness_mm: 4.4}
components:
  propeller: {mass_g: 3.775}
  battery:
    mass_g: 81.42
    size_mm: [58.11, 26.15, 26.15]
    position_mm: [0.0, 0.0, 42.275]
propulsion:
  motor: {kv_rpm_per_v: 1750.0, resistance_ohm: 0.237806, inductance_uh: 31.849, no_load_current_a: 1.3039}
  propeller: {diameter_in: 4.74, pitch_in: 3.721}
  battery: {cells: 4, capacity_mah: 690.0, internal_resistance_ohm: 0.078261}
