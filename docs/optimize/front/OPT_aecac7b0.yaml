# OPT_aecac7b0: a Pareto-front design from `racemj optimize` (candidate b1eab99f95355a3c).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_aecac7b0.yaml TRACK --gains docs/optimize/gains/OPT_aecac7b0.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 13.52, lap_time_worst_s 17.13, energy_per_lap_wh 1.272, mass_kg 0.4619, peak_current_a 36.56, effort_v 13.74
name: OPT_aecac7b0
shape: HS
wheelbase_front_mm: 231.1
wheelbase_rear_mm: 211.9
alpha_deg: 84.5
beta_deg: 90.0
frame: {arm_width_mm: 8.5, arm_thickness_mm: 4.4}
components:
  propeller: {mass_g: 3.952}
  battery:
    mass_g: 127.44
    size_mm: [67.47, 30.36, 30.36]
    position_mm: [0.0, 0.0, 44.38]
propulsion:
  motor: {kv_rpm_per_v: 1630.0, resistance_ohm: 0.274109, inductance_uh: 36.711, no_load_current_a: 1.2145}
  propeller: {diameter_in: 4.85, pitch_in: 3.007}
  battery: {cells: 6, capacity_mah: 720.0, internal_resistance_ohm: 0.1125}
