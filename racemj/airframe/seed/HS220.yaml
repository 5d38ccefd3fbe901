# HS220: hybrid: stretched front, square rear, 220 mm motor-to-motor (seed paper Tables 15-17 / SPEC section 2).
# Only the airframe's defining block; frame, motors and components take racemj's defaults.
name: HS220
shape: HS
wheelbase_front_mm: 220
wheelbase_rear_mm: 220
alpha_deg: 72
beta_deg: 90
