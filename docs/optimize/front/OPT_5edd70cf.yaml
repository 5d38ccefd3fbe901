# OPT_5edd70cf: a Pareto-front design from `racemj optimize` (candidate e3f2483dd1e1eccb).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_5edd70cf.yaml TRACK --gains docs/optimize/gains/OPT_5edd70cf.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 13.6, lap_time_worst_s 17.13, energy_per_lap_wh 1.082, mass_kg 0.4317, peak_current_a 31.51, effort_v 8.835
name: OPT_5edd70cf
shape: NSY
wheelbase_front_mm: 222.7
wheelbase_rear_mm: 205.4
alpha_deg: 81.9
beta_deg: 81.9
frame: {arm_width_mm: 11.2, arm_thickness_mm: 5.3}
components:
  propeller: {mass_g: 4.116}
  battery:
    mass_g: 81.42
    size_mm: [58.11, 26.15, 26.15]
    position_mm: [0.0, 0.0, 42.725]
propulsion:
  motor: {kv_rpm_per_v: 1730.0, resistance_ohm: 0.243336, inductance_uh: 32.5896, no_load_current_a: 1.289}
  propeller: {diameter_in: 4.95, pitch_in: 3.861}
  battery: {cells: 4, capacity_mah: 690.0, internal_resistance_ohm: 0.078261}
