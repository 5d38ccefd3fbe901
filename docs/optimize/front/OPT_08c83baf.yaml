# OPT_08c83baf: a Pareto-front design from `racemj optimize` (candidate c6721361babd5655).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_08c83baf.yaml TRACK --gains docs/optimize/gains/OPT_08c83baf.yaml --pilot envelope
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 11.88, lap_time_worst_s 14.92, energy_per_lap_wh 1.094, mass_kg 0.435, peak_current_a 45, effort_v 5.948
name: OPT_08c83baf
shape: NSY
wheelbase_front_mm: 270.9
wheelbase_rear_mm: 221.7
alpha_deg: 78.9
beta_deg: 78.9
frame: {arm_width_mm: 8.5, arm_thickness_mm: 3.7}
components:
  propeller: {mass_g: 4.438}
  battery:
    mass_g: 100.89
    size_mm: [62.42, 28.09, 28.09]
    position_mm: [0.0, 0.0, 42.895]
propulsion:
  motor: {kv_rpm_per_v: 2930.0, resistance_ohm: 0.084833, inductance_uh: 11.3615, no_load_current_a: 2.1831}
  propeller: {diameter_in: 5.14, pitch_in: 4.626}
  battery: {cells: 3, capacity_mah: 1140.0, internal_resistance_ohm: 0.035526}
