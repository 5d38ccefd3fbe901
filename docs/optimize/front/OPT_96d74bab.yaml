# OPT_96d74bab: a Pareto-front design from `racemj optimize` (candidate 9a67f83c9aef05e5).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_96d74bab.yaml TRACK --gains docs/optimize/gains/OPT_96d74bab.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 11.83, lap_time_worst_s 14.88, energy_per_lap_wh 1.099, mass_kg 0.4334, peak_current_a 45, effort_v 5.902
name: OPT_96d74bab
shape: NSY
wheelbase_front_mm: 270.4
wheelbase_rear_mm: 221.5
alpha_deg: 84.8
beta_deg: 84.8
frame: {arm_width_mm: 8.4, arm_thickness_mm: 3.4}
components:
  propeller: {mass_g: 4.438}
  battery:
    mass_g: 101.775
    size_mm: [62.6, 28.17, 28.17]
    position_mm: [0.0, 0.0, 42.785]
propulsion:
  motor: {kv_rpm_per_v: 2930.0, resistance_ohm: 0.084833, inductance_uh: 11.3615, no_load_current_a: 2.1831}
  propeller: {diameter_in: 5.14, pitch_in: 4.806}
  battery: {cells: 3, capacity_mah: 1150.0, internal_resistance_ohm: 0.035217}
