# OPT_0190444d: a Pareto-front design from `racemj optimize` (candidate ecfdda31656c3849).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_0190444d.yaml TRACK --gains docs/optimize/gains/OPT_0190444d.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 10.63, lap_time_worst_s 13.48, energy_per_lap_wh 1.745, mass_kg 0.5304, peak_current_a 45, effort_v 12.6
name: OPT_0190444d
shape: SY
wheelbase_front_mm: 225.1
wheelbase_rear_mm: 275.7
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 8.5, arm_thickness_mm: 3.3}
components:
  propeller: {mass_g: 3.267}
  battery:
    mass_g: 203.55
    size_mm: [78.87, 35.49, 35.49]
    position_mm: [0.0, 0.0, 46.395]
propulsion:
  motor: {kv_rpm_per_v: 2310.0, resistance_ohm: 0.136482, inductance_uh: 18.2788, no_load_current_a: 1.7212}
  propeller: {diameter_in: 4.41, pitch_in: 4.123}
  battery: {cells: 6, capacity_mah: 1150.0, internal_resistance_ohm: 0.070435}
