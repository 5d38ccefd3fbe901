# OPT_06e58c88: a Pareto-front design from `racemj optimize` (candidate 18dcec9159cd5b60).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_06e58c88.yaml TRACK --gains docs/optimize/gains/OPT_06e58c88.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 13.54, lap_time_worst_s 17.08, energy_per_lap_wh 1.22, mass_kg 0.4505, peak_current_a 45, effort_v 8.701
name: OPT_06e58c88
shape: HS
wheelbase_front_mm: 230.7
wheelbase_rear_mm: 245.4
alpha_deg: 73.5
beta_deg: 90.0
frame: {arm_width_mm: 16.0, arm_thickness_mm: 5.0}
components:
  propeller: {mass_g: 4.017}
  battery:
    mass_g: 80.24
    size_mm: [57.83, 26.02, 26.02]
    position_mm: [0.0, 0.0, 42.51]
propulsion:
  motor: {kv_rpm_per_v: 2200.0, resistance_ohm: 0.150471, inductance_uh: 20.1524, no_load_current_a: 1.6392}
  propeller: {diameter_in: 4.89, pitch_in: 2.958}
  battery: {cells: 4, capacity_mah: 680.0, internal_resistance_ohm: 0.079412}
