# OPT_0192b08a: a Pareto-front design from `racemj optimize` (candidate 54dda56f08d69615).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_0192b08a.yaml TRACK --gains docs/optimize/gains/OPT_0192b08a.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 11.9, lap_time_worst_s 14.95, energy_per_lap_wh 1.083, mass_kg 0.4322, peak_current_a 45, effort_v 5.938
name: OPT_0192b08a
shape: SY
wheelbase_front_mm: 249.3
wheelbase_rear_mm: 221.7
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 8.5, arm_thickness_mm: 3.7}
components:
  propeller: {mass_g: 4.438}
  battery:
    mass_g: 99.12
    size_mm: [62.05, 27.92, 27.92]
    position_mm: [0.0, 0.0, 42.81]
propulsion:
  motor: {kv_rpm_per_v: 2930.0, resistance_ohm: 0.084833, inductance_uh: 11.3615, no_load_current_a: 2.1831}
  propeller: {diameter_in: 5.14, pitch_in: 4.626}
  battery: {cells: 3, capacity_mah: 1120.0, internal_resistance_ohm: 0.036161}
