# SY230: symmetric true-X, 230 mm motor-to-motor (seed paper Tables 15-17 / SPEC section 2).
# Only the airframe's defining block; frame, motors and components take racemj's defaults.
name: SY230
shape: SY
wheelbase_front_mm: 230
wheelbase_rear_mm: 230
alpha_deg: 90
beta_deg: 90
