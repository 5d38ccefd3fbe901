# Gains racemj optimize flew OPT_612fd8a7 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.19354048464999746, ki: 0.38900494373029193, kd: 0.0035833519604020142, n: 500.0, out_min: -0.26666969863815815,
  out_max: 0.26666969863815815, i_limit: 0.05333393972763163, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.27431977182810896, ki: 0.5513665401689974, kd: 0.00507895954655139, n: 500.0, out_min: -0.29338626693626824,
  out_max: 0.29338626693626824, i_limit: 0.05867725338725365, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.08604415012515884, ki: 0.4023692069289232, kd: 0.0, n: 500.0, out_min: -0.03862026311795119, out_max: 0.03862026311795119,
  i_limit: 0.007724052623590239, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 13.250924504264875, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 13.250924504264875, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 28.44226818186458, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 7.319846519265455, ki: 0.0, kd: 3.517177933735884, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 7.319846519265455, ki: 0.0, kd: 3.517177933735884, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 9.134485622075244, ki: 0.6901860124503602, kd: 4.231263619684724, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
