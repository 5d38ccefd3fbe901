# A user airframe of your own, as the README's sweep example flies it: NSY230's geometry under a name of its
# own (a user file may not take a seed airframe's name). racemj designs its gains on first use, once, and keeps
# them in the per-user cache. Copy it, change any key (see "Airframes" in the README) and give it a new name.
name: MYFRAME
shape: NSY
wheelbase_front_mm: 230
wheelbase_rear_mm: 230
alpha_deg: 68
beta_deg: 68
