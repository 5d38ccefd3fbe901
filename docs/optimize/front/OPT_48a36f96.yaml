# OPT_48a36f96: a Pareto-front design from `racemj optimize` (candidate 8e6dc732661e7172).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_48a36f96.yaml TRACK --gains docs/optimize/gains/OPT_48a36f96.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 13.6, lap_time_worst_s 17.12, energy_per_lap_wh 1.172, mass_kg 0.431, peak_current_a 44.05, effort_v 8.725
name: OPT_48a36f96
shape: HS
wheelbase_front_mm: 225.9
wheelbase_rear_mm: 245.1
alpha_deg: 72.9
beta_deg: 90.0
frame: {arm_width_mm: 11.9, arm_thickness_mm: 4.9}
components:
  propeller: {mass_g: 3.775}
  battery:
    mass_g: 79.06
    size_mm: [57.55, 25.9, 25.9]
    position_mm: [0.0, 0.0, 42.4]
propulsion:
  motor: {kv_rpm_per_v: 2160.0, resistance_ohm: 0.156096, inductance_uh: 20.9057, no_load_current_a: 1.6094}
  propeller: {diameter_in: 4.74, pitch_in: 2.891}
  battery: {cells: 4, capacity_mah: 670.0, internal_resistance_ohm: 0.080597}
