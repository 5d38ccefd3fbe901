# OPT_ee6d80bc: a Pareto-front design from `racemj optimize` (candidate e89da82d72073803).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_ee6d80bc.yaml TRACK --gains docs/optimize/gains/OPT_ee6d80bc.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 16.43, lap_time_worst_s 20.74, energy_per_lap_wh 0.6887, mass_kg 0.392, peak_current_a 29.74, effort_v 6.014
name: OPT_ee6d80bc
shape: HS
wheelbase_front_mm: 212.2
wheelbase_rear_mm: 220.5
alpha_deg: 78.9
beta_deg: 90.0
frame: {arm_width_mm: 8.6, arm_thickness_mm: 4.2}
components:
  propeller: {mass_g: 4.37}
  battery:
    mass_g: 57.525
    size_mm: [51.76, 23.29, 23.29]
    position_mm: [0.0, 0.0, 40.745]
propulsion:
  motor: {kv_rpm_per_v: 1760.0, resistance_ohm: 0.235111, inductance_uh: 31.4881, no_load_current_a: 1.3114}
  propeller: {diameter_in: 5.1, pitch_in: 4.08}
  battery: {cells: 3, capacity_mah: 650.0, internal_resistance_ohm: 0.062308}
