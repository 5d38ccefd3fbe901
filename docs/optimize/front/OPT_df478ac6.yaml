# OPT_df478ac6: a Pareto-front design from `racemj optimize` (candidate 122a57af5f9fb906).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_df478ac6.yaml TRACK --gains docs/optimize/gains/OPT_df478ac6.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 11.56, lap_time_worst_s 14.53, energy_per_lap_wh 1.184, mass_kg 0.4565, peak_current_a 44.88, effort_v 6.081
name: OPT_df478ac6
shape: SY
wheelbase_front_mm: 224.4
wheelbase_rear_mm: 214.5
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 8.2, arm_thickness_mm: 4.1}
components:
  propeller: {mass_g: 4.508}
  battery:
    mass_g: 123.015
    size_mm: [66.68, 30.01, 30.01]
    position_mm: [0.0, 0.0, 44.055]
propulsion:
  motor: {kv_rpm_per_v: 2990.0, resistance_ohm: 0.081462, inductance_uh: 10.9101, no_load_current_a: 2.2278}
  propeller: {diameter_in: 5.18, pitch_in: 4.584}
  battery: {cells: 3, capacity_mah: 1390.0, internal_resistance_ohm: 0.029137}
