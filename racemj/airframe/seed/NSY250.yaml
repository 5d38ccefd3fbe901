# NSY250: non-symmetric stretched-X, 250 mm motor-to-motor (seed paper Tables 15-17 / SPEC section 2).
# Only the airframe's defining block; frame, motors and components take racemj's defaults.
name: NSY250
shape: NSY
wheelbase_front_mm: 250
wheelbase_rear_mm: 250
alpha_deg: 65
beta_deg: 65
