# OPT_01a71627: a Pareto-front design from `racemj optimize` (candidate b67ff9208c3a2a01).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_01a71627.yaml TRACK --gains docs/optimize/gains/OPT_01a71627.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 14.75, lap_time_worst_s 18.52, energy_per_lap_wh 0.8681, mass_kg 0.3973, peak_current_a 24.64, effort_v 6.553
name: OPT_01a71627
shape: NSY
wheelbase_front_mm: 225.8
wheelbase_rear_mm: 210.4
alpha_deg: 83.1
beta_deg: 83.1
frame: {arm_width_mm: 8.1, arm_thickness_mm: 4.7}
components:
  propeller: {mass_g: 4.133}
  battery:
    mass_g: 61.95
    size_mm: [53.05, 23.87, 23.87]
    position_mm: [0.0, 0.0, 41.285]
propulsion:
  motor: {kv_rpm_per_v: 1670.0, resistance_ohm: 0.261135, inductance_uh: 34.9735, no_load_current_a: 1.2443}
  propeller: {diameter_in: 4.96, pitch_in: 4.712}
  battery: {cells: 3, capacity_mah: 700.0, internal_resistance_ohm: 0.057857}
