# OPT_3ea9e323: a Pareto-front design from `racemj optimize` (candidate cb83f00d2eaa0fd6).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_3ea9e323.yaml TRACK --gains docs/optimize/gains/OPT_3ea9e323.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 10.65, lap_time_worst_s 13.46, energy_per_lap_wh 1.542, mass_kg 0.5028, peak_current_a 45, effort_v 12.27
name: OPT_3ea9e323
shape: SY
wheelbase_front_mm: 246.8
wheelbase_rear_mm: 289.3
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 8.1, arm_thickness_mm: 4.4}
components:
  propeller: {mass_g: 4.387}
  battery:
    mass_g: 162.84
    size_mm: [73.22, 32.95, 32.95]
    position_mm: [0.0, 0.0, 45.675]
propulsion:
  motor: {kv_rpm_per_v: 1980.0, resistance_ohm: 0.185767, inductance_uh: 24.8795, no_load_current_a: 1.4753}
  propeller: {diameter_in: 5.11, pitch_in: 4.65}
  battery: {cells: 6, capacity_mah: 920.0, internal_resistance_ohm: 0.088043}
