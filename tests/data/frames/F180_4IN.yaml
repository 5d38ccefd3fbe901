# Test frame (tests/test_frame_scaling.py): a 180 mm 4-inch racer with no drag section (derived drag).
# 1804 2800 KV motors on 4 x 3.5 in props, 4S 850 mAh.
name: F180_4IN
shape: SY
wheelbase_front_mm: 180
wheelbase_rear_mm: 180
alpha_deg: 90
beta_deg: 90
frame: {arm_width_mm: 10, arm_thickness_mm: 4, plate_length_mm: 95, plate_width_mm: 36}
components:
  motor: {stator_mass_g: 9, bell_mass_g: 6, radius_mm: 11.5, height_mm: 15}
  propeller: {mass_g: 2.6}
  battery: {mass_g: 105, size_mm: [62, 33, 28]}
  fc_stack: {mass_g: 14, size_mm: [30, 30, 10]}
  wiring: {mass_g: 25}
propulsion:
  motor: {kv_rpm_per_v: 2800, resistance_ohm: 0.16, no_load_current_a: 0.8}
  propeller: {diameter_in: 4.0, pitch_in: 3.5}
  esc: {current_limit_a: 35}
  battery: {cells: 4, capacity_mah: 850}
