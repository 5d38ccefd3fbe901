# OPT_10247ef5: a Pareto-front design from `racemj optimize` (candidate 1e1a72c81688c5db).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_10247ef5.yaml TRACK --gains docs/optimize/gains/OPT_10247ef5.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 10.38, lap_time_worst_s 13.19, energy_per_lap_wh 1.783, mass_kg 0.5286, peak_current_a 45, effort_v 11.82
name: OPT_10247ef5
shape: HS
wheelbase_front_mm: 225.1
wheelbase_rear_mm: 275.0
alpha_deg: 83.0
beta_deg: 90.0
frame: {arm_width_mm: 8.5, arm_thickness_mm: 3.3}
components:
  propeller: {mass_g: 3.267}
  battery:
    mass_g: 201.78
    size_mm: [78.64, 35.39, 35.39]
    position_mm: [0.0, 0.0, 46.345]
propulsion:
  motor: {kv_rpm_per_v: 2540.0, resistance_ohm: 0.112884, inductance_uh: 15.1183, no_load_current_a: 1.8925}
  propeller: {diameter_in: 4.41, pitch_in: 4.101}
  battery: {cells: 6, capacity_mah: 1140.0, internal_resistance_ohm: 0.071053}
