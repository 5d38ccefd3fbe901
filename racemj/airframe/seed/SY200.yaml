# SY200: symmetric true-X, 200 mm motor-to-motor (seed paper Tables 15-17 / SPEC section 2).
# Only the airframe's defining block; frame, motors and components take racemj's defaults.
name: SY200
shape: SY
wheelbase_front_mm: 200
wheelbase_rear_mm: 200
alpha_deg: 90
beta_deg: 90
