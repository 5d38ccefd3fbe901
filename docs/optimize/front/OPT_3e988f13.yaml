# OPT_3e988f13: a Pareto-front design from `racemj optimize` (candidate 9d8af6c929e94153).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_3e988f13.yaml TRACK --gains docs/optimize/gains/OPT_3e988f13.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 13.65, lap_time_worst_s 17.18, energy_per_lap_wh 1.051, mass_kg 0.4138, peak_current_a 32.9, effort_v 8.875
name: OPT_3e988f13
shape: SY
wheelbase_front_mm: 214.9
wheelbase_rear_mm: 205.1
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 8.6, arm_thickness_mm: 4.4}
components:
  propeller: {mass_g: 3.695}
  battery:
    mass_g: 81.42
    size_mm: [58.11, 26.15, 26.15]
    position_mm: [0.0, 0.0, 42.275]
propulsion:
  motor: {kv_rpm_per_v: 1750.0, resistance_ohm: 0.237806, inductance_uh: 31.849, no_load_current_a: 1.3039}
  propeller: {diameter_in: 4.69, pitch_in: 3.682}
  battery: {cells: 4, capacity_mah: 690.0, internal_resistance_ohm: 0.078261}
