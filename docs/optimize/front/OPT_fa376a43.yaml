# OPT_fa376a43: a Pareto-front design from `racemj optimize` (candidate 04500d67ec3c5b44).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_fa376a43.yaml TRACK --gains docs/optimize/gains/OPT_fa376a43.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 10.98, lap_time_worst_s 13.81, energy_per_lap_wh 1.342, mass_kg 0.4677, peak_current_a 42.98, effort_v 12.12
name: OPT_fa376a43
shape: SY
wheelbase_front_mm: 219.7
wheelbase_rear_mm: 236.8
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 8.5, arm_thickness_mm: 3.9}
components:
  propeller: {mass_g: 4.301}
  battery:
    mass_g: 134.52
    size_mm: [68.7, 30.92, 30.92]
    position_mm: [0.0, 0.0, 44.41]
propulsion:
  motor: {kv_rpm_per_v: 1960.0, resistance_ohm: 0.189577, inductance_uh: 25.3898, no_load_current_a: 1.4604}
  propeller: {diameter_in: 5.06, pitch_in: 3.77}
  battery: {cells: 6, capacity_mah: 760.0, internal_resistance_ohm: 0.106579}
