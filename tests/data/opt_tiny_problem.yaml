# Tiny optimisation problem for the tests: one short track, pop 6, 2 generations, 4 free variables.
name: tiny
variables:
  shape: [SY, NSY, HS]
  wheelbase_front_mm: [200, 260]
  wheelbase_rear_mm: 230
  alpha_deg: [65, 85]
  arm_width_mm: 14
  arm_thickness_mm: 5
  prop_diameter_in: [4.0, 5.5]
  prop_pitch_ratio: 0.86
  kv_rpm_per_v: 2550
  cells: 4
  capacity_mah: [1000, 1800]
objectives: [lap_time, energy_per_lap, mass]
tracks: [opt_tiny_track.yaml]
laps: 1
pilot: paper
optimizer: {pop: 6, gen: 2}
