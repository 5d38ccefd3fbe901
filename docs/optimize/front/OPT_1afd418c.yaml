# OPT_1afd418c: a Pareto-front design from `racemj optimize` (candidate 98ee9029c6dcba32).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_1afd418c.yaml TRACK --gains docs/optimize/gains/OPT_1afd418c.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 13.41, lap_time_worst_s 16.96, energy_per_lap_wh 1.379, mass_kg 0.5058, peak_current_a 45, effort_v 8.902
name: OPT_1afd418c
shape: NSY
wheelbase_front_mm: 221.5
wheelbase_rear_mm: 210.6
alpha_deg: 84.2
beta_deg: 84.2
frame: {arm_width_mm: 15.5, arm_thickness_mm: 5.3}
components:
  propeller: {mass_g: 4.017}
  battery:
    mass_g: 139.24
    size_mm: [69.5, 31.27, 31.27]
    position_mm: [0.0, 0.0, 45.285]
propulsion:
  motor: {kv_rpm_per_v: 2170.0, resistance_ohm: 0.15466, inductance_uh: 20.7134, no_load_current_a: 1.6169}
  propeller: {diameter_in: 4.89, pitch_in: 2.958}
  battery: {cells: 4, capacity_mah: 1180.0, internal_resistance_ohm: 0.045763}
