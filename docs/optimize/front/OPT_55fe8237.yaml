# OPT_55fe8237: a Pareto-front design from `racemj optimize` (candidate 4b62288399dbb774).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_55fe8237.yaml TRACK --gains docs/optimize/gains/OPT_55fe8237.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 10.87, lap_time_worst_s 13.77, energy_per_lap_wh 1.48, mass_kg 0.4942, peak_current_a 45, effort_v 12.73
name: OPT_55fe8237
shape: SY
wheelbase_front_mm: 224.2
wheelbase_rear_mm: 289.0
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 8.5, arm_thickness_mm: 3.9}
components:
  propeller: {mass_g: 4.001}
  battery:
    mass_g: 159.3
    size_mm: [72.68, 32.71, 32.71]
    position_mm: [0.0, 0.0, 45.305]
propulsion:
  motor: {kv_rpm_per_v: 1920.0, resistance_ohm: 0.197559, inductance_uh: 26.4587, no_load_current_a: 1.4306}
  propeller: {diameter_in: 4.88, pitch_in: 3.733}
  battery: {cells: 6, capacity_mah: 900.0, internal_resistance_ohm: 0.09}
