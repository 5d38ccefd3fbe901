# OPT_35194307: a Pareto-front design from `racemj optimize` (candidate f19ab77a51423cf5).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_35194307.yaml TRACK --gains docs/optimize/gains/OPT_35194307.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 12.12, lap_time_worst_s 15.23, energy_per_lap_wh 1.028, mass_kg 0.4166, peak_current_a 45, effort_v 6.078
name: OPT_35194307
shape: NSY
wheelbase_front_mm: 251.6
wheelbase_rear_mm: 249.6
alpha_deg: 77.2
beta_deg: 77.2
frame: {arm_width_mm: 8.4, arm_thickness_mm: 3.3}
components:
  propeller: {mass_g: 4.301}
  battery:
    mass_g: 85.845
    size_mm: [59.15, 26.62, 26.62]
    position_mm: [0.0, 0.0, 41.96]
propulsion:
  motor: {kv_rpm_per_v: 2900.0, resistance_ohm: 0.086597, inductance_uh: 11.5978, no_load_current_a: 2.1608}
  propeller: {diameter_in: 5.06, pitch_in: 4.478}
  battery: {cells: 3, capacity_mah: 970.0, internal_resistance_ohm: 0.041753}
