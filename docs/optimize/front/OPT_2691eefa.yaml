# OPT_2691eefa: a Pareto-front design from `racemj optimize` (candidate f028422323993195).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_2691eefa.yaml TRACK --gains docs/optimize/gains/OPT_2691eefa.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 16.57, lap_time_worst_s 20.81, energy_per_lap_wh 0.7328, mass_kg 0.3972, peak_current_a 22.82, effort_v 5.82
name: OPT_2691eefa
shape: NSY
wheelbase_front_mm: 216.4
wheelbase_rear_mm: 228.4
alpha_deg: 82.4
beta_deg: 82.4
frame: {arm_width_mm: 8.1, arm_thickness_mm: 4.6}
components:
  propeller: {mass_g: 4.578}
  battery:
    mass_g: 60.18
    size_mm: [52.54, 23.64, 23.64]
    position_mm: [0.0, 0.0, 41.12]
propulsion:
  motor: {kv_rpm_per_v: 1520.0, resistance_ohm: 0.315218, inductance_uh: 42.2167, no_load_current_a: 1.1325}
  propeller: {diameter_in: 5.22, pitch_in: 3.732}
  battery: {cells: 3, capacity_mah: 680.0, internal_resistance_ohm: 0.059559}
