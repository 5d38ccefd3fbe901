# Test frame (tests/test_frame_scaling.py, issue 20): a 315 mm 7-inch 6S frame, 2806.5 1300 KV motors on
# 7 x 3.5 in props, 6S 1800 mAh; no drag section (derived drag).
name: LR7_315
shape: SY
wheelbase_front_mm: 315
wheelbase_rear_mm: 315
alpha_deg: 90
beta_deg: 90
max_wheelbase_mm: 330
frame: {arm_width_mm: 16, arm_thickness_mm: 6, plate_length_mm: 150, plate_width_mm: 50}
components:
  motor: {stator_mass_g: 32, bell_mass_g: 18, radius_mm: 17, height_mm: 22}
  propeller: {mass_g: 8}
  battery: {mass_g: 290, size_mm: [100, 40, 40]}
propulsion:
  motor: {kv_rpm_per_v: 1300, resistance_ohm: 0.10, no_load_current_a: 1.0}
  propeller: {diameter_in: 7.0, pitch_in: 3.5}
  esc: {current_limit_a: 50}
  battery: {cells: 6, capacity_mah: 1800}
