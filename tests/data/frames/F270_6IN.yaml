# Test frame (tests/test_frame_scaling.py): a 270 mm 6-inch 6S frame with no drag section (derived drag).
# 2306.5 1750 KV motors on 6 x 4 in props, 6S 1300 mAh.
name: F270_6IN
shape: SY
wheelbase_front_mm: 270
wheelbase_rear_mm: 270
alpha_deg: 90
beta_deg: 90
frame: {arm_width_mm: 15, arm_thickness_mm: 5.5, plate_length_mm: 140, plate_width_mm: 45}
components:
  motor: {stator_mass_g: 21, bell_mass_g: 12, radius_mm: 14.5, height_mm: 20}
  propeller: {mass_g: 5.5}
  battery: {mass_g: 215, size_mm: [75, 38, 38]}
propulsion:
  motor: {kv_rpm_per_v: 1500, resistance_ohm: 0.12, no_load_current_a: 1.0}
  propeller: {diameter_in: 6.0, pitch_in: 4.0}
  esc: {current_limit_a: 45}
  battery: {cells: 6, capacity_mah: 1300}
