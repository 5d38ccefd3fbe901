# OPT_bba42a1d: a Pareto-front design from `racemj optimize` (candidate 9ec4d66c07875523).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_bba42a1d.yaml TRACK --gains docs/optimize/gains/OPT_bba42a1d.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 13.56, lap_time_worst_s 17.08, energy_per_lap_wh 1.172, mass_kg 0.4377, peak_current_a 43.37, effort_v 8.488
name: OPT_bba42a1d
shape: SY
wheelbase_front_mm: 213.6
wheelbase_rear_mm: 214.4
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 15.3, arm_thickness_mm: 4.9}
components:
  propeller: {mass_g: 3.775}
  battery:
    mass_g: 77.88
    size_mm: [57.26, 25.77, 25.77]
    position_mm: [0.0, 0.0, 42.335]
propulsion:
  motor: {kv_rpm_per_v: 2160.0, resistance_ohm: 0.156096, inductance_uh: 20.9057, no_load_current_a: 1.6094}
  propeller: {diameter_in: 4.74, pitch_in: 2.868}
  battery: {cells: 4, capacity_mah: 660.0, internal_resistance_ohm: 0.081818}
