# OPT_aa4ef6f5: a Pareto-front design from `racemj optimize` (candidate a1c80317ed04e964).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_aa4ef6f5.yaml TRACK --gains docs/optimize/gains/OPT_aa4ef6f5.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 16.2, lap_time_worst_s 20.44, energy_per_lap_wh 0.715, mass_kg 0.4008, peak_current_a 29.79, effort_v 6.065
name: OPT_aa4ef6f5
shape: HS
wheelbase_front_mm: 212.2
wheelbase_rear_mm: 220.5
alpha_deg: 78.9
beta_deg: 90.0
frame: {arm_width_mm: 8.0, arm_thickness_mm: 4.2}
components:
  propeller: {mass_g: 4.37}
  battery:
    mass_g: 68.145
    size_mm: [54.77, 24.65, 24.65]
    position_mm: [0.0, 0.0, 41.425]
propulsion:
  motor: {kv_rpm_per_v: 1760.0, resistance_ohm: 0.235111, inductance_uh: 31.4881, no_load_current_a: 1.3114}
  propeller: {diameter_in: 5.1, pitch_in: 4.08}
  battery: {cells: 3, capacity_mah: 770.0, internal_resistance_ohm: 0.052597}
