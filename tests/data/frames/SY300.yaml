# Test frame (tests/test_frame_scaling.py, issue 20): the SY250 stretched to 300 mm (the paper's racing
# limit), every other part racemj's 5-inch default; no drag section (derived drag).
name: SY300
shape: SY
wheelbase_front_mm: 300
wheelbase_rear_mm: 300
alpha_deg: 90
beta_deg: 90
