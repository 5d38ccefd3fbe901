# OPT_dcbbbb60: a Pareto-front design from `racemj optimize` (candidate 4727f03e859bae3a).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_dcbbbb60.yaml TRACK --gains docs/optimize/gains/OPT_dcbbbb60.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 13.43, lap_time_worst_s 16.97, energy_per_lap_wh 1.303, mass_kg 0.5061, peak_current_a 33.14, effort_v 9.254
name: OPT_dcbbbb60
shape: SY
wheelbase_front_mm: 222.7
wheelbase_rear_mm: 205.9
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 12.3, arm_thickness_mm: 5.1}
components:
  propeller: {mass_g: 4.116}
  battery:
    mass_g: 153.4
    size_mm: [71.78, 32.3, 32.3]
    position_mm: [0.0, 0.0, 45.7]
propulsion:
  motor: {kv_rpm_per_v: 1730.0, resistance_ohm: 0.243336, inductance_uh: 32.5896, no_load_current_a: 1.289}
  propeller: {diameter_in: 4.95, pitch_in: 3.564}
  battery: {cells: 4, capacity_mah: 1300.0, internal_resistance_ohm: 0.041538}
