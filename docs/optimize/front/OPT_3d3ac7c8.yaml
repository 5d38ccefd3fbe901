# OPT_3d3ac7c8: a Pareto-front design from `racemj optimize` (candidate 1a464589db7df464).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_3d3ac7c8.yaml TRACK --gains docs/optimize/gains/OPT_3d3ac7c8.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 10.68, lap_time_worst_s 13.63, energy_per_lap_wh 1.529, mass_kg 0.4943, peak_current_a 45, effort_v 12.16
name: OPT_3d3ac7c8
shape: HS
wheelbase_front_mm: 247.3
wheelbase_rear_mm: 249.7
alpha_deg: 84.8
beta_deg: 90.0
frame: {arm_width_mm: 8.5, arm_thickness_mm: 3.4}
components:
  propeller: {mass_g: 4.284}
  battery:
    mass_g: 162.84
    size_mm: [73.22, 32.95, 32.95]
    position_mm: [0.0, 0.0, 45.175]
propulsion:
  motor: {kv_rpm_per_v: 1980.0, resistance_ohm: 0.185767, inductance_uh: 24.8795, no_load_current_a: 1.4753}
  propeller: {diameter_in: 5.05, pitch_in: 4.697}
  battery: {cells: 6, capacity_mah: 920.0, internal_resistance_ohm: 0.088043}
