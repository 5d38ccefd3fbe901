# Test frame (tests/test_frame_scaling.py): a 150 mm 3-inch racer with no drag section (derived drag).
# 1404 4600 KV motors on 3 x 3 in props, 4S 650 mAh.
name: F150_3IN
shape: SY
wheelbase_front_mm: 150
wheelbase_rear_mm: 150
alpha_deg: 90
beta_deg: 90
frame: {arm_width_mm: 8, arm_thickness_mm: 3, plate_length_mm: 75, plate_width_mm: 32}
components:
  motor: {stator_mass_g: 5.5, bell_mass_g: 3.5, radius_mm: 9, height_mm: 14}
  propeller: {mass_g: 1.6}
  battery: {mass_g: 80, size_mm: [55, 30, 24]}
  fc_stack: {mass_g: 9, size_mm: [26, 26, 8]}
  wiring: {mass_g: 15}
propulsion:
  motor: {kv_rpm_per_v: 4600, resistance_ohm: 0.25, no_load_current_a: 0.6}
  propeller: {diameter_in: 3.0, pitch_in: 3.0}
  esc: {current_limit_a: 25}
  battery: {cells: 4, capacity_mah: 650}
