# OPT_7b1318e4: a Pareto-front design from `racemj optimize` (candidate 1c37c06b4e05b959).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_7b1318e4.yaml TRACK --gains docs/optimize/gains/OPT_7b1318e4.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 13.64, lap_time_worst_s 17.21, energy_per_lap_wh 1.322, mass_kg 0.418, peak_current_a 45, effort_v 8.37
name: OPT_7b1318e4
shape: SY
wheelbase_front_mm: 222.9
wheelbase_rear_mm: 210.4
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 9.1, arm_thickness_mm: 5.9}
components:
  propeller: {mass_g: 2.426}
  battery:
    mass_g: 77.88
    size_mm: [57.26, 25.77, 25.77]
    position_mm: [0.0, 0.0, 42.835]
propulsion:
  motor: {kv_rpm_per_v: 2820.0, resistance_ohm: 0.09158, inductance_uh: 12.2652, no_load_current_a: 2.1012}
  propeller: {diameter_in: 3.8, pitch_in: 2.546}
  battery: {cells: 4, capacity_mah: 660.0, internal_resistance_ohm: 0.081818}
