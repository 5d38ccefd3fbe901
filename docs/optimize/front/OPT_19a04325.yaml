# OPT_19a04325: a Pareto-front design from `racemj optimize` (candidate 0f9282eef3d48a62).
# Airframe keys + propulsion (the vehicle format); propeller k_t/k_q follow from the size rule.
# Flown with its own gains: racemj fly docs/optimize/front/OPT_19a04325.yaml TRACK --gains docs/optimize/gains/OPT_19a04325.yaml --pilot limit
# (without --gains, racemj designs full gains for it on first use, which fly a little differently).
# Objectives when optimised: lap_time_mean_s 13.27, lap_time_worst_s 16.84, energy_per_lap_wh 1.725, mass_kg 0.6079, peak_current_a 45, effort_v 9.44
name: OPT_19a04325
shape: SY
wheelbase_front_mm: 230.5
wheelbase_rear_mm: 245.4
alpha_deg: 90.0
beta_deg: 90.0
frame: {arm_width_mm: 15.3, arm_thickness_mm: 4.7}
components:
  propeller: {mass_g: 3.952}
  battery:
    mass_g: 244.26
    size_mm: [83.82, 37.72, 37.72]
    position_mm: [0.0, 0.0, 48.21]
propulsion:
  motor: {kv_rpm_per_v: 2180.0, resistance_ohm: 0.153245, inductance_uh: 20.5238, no_load_current_a: 1.6243}
  propeller: {diameter_in: 4.85, pitch_in: 2.958}
  battery: {cells: 4, capacity_mah: 2070.0, internal_resistance_ohm: 0.026087}
