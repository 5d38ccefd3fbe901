# NSY200: non-symmetric stretched-X, 200 mm motor-to-motor (seed paper Tables 15-17 / SPEC section 2).
# Only the airframe's defining block; frame, motors and components take racemj's defaults.
name: NSY200
shape: NSY
wheelbase_front_mm: 200
wheelbase_rear_mm: 200
alpha_deg: 80
beta_deg: 80
