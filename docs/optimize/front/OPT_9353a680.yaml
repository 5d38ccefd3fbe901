# OPT_9353a680: a Pareto-front design from `racemj optimize` (candidate d60574dba93e5cd7).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_9353a680.yaml TRACK --gains docs/optimize/gains/OPT_9353a680.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 13.3, lap_time_worst_s 16.85, energy_per_lap_wh 1.631, mass_kg 0.5822, peak_current_a 45, effort_v 9.297
name: OPT_9353a680
shape: HS
wheelbase_front_mm: 230.7
wheelbase_rear_mm: 245.1
alpha_deg: 73.6
beta_deg: 90.0
frame: {arm_width_mm: 11.9, arm_thickness_mm: 4.9}
components:
  propeller: {mass_g: 4.017}
  battery:
    mass_g: 228.92
    size_mm: [82.02, 36.91, 36.91]
    position_mm: [0.0, 0.0, 47.905]
propulsion:
  motor: {kv_rpm_per_v: 2160.0, resistance_ohm: 0.156096, inductance_uh: 20.9057, no_load_current_a: 1.6094}
  propeller: {diameter_in: 4.89, pitch_in: 2.934}
  battery: {cells: 4, capacity_mah: 1940.0, internal_resistance_ohm: 0.027835}
