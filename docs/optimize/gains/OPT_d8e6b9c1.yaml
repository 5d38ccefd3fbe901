# Gains racemj optimize flew OPT_d8e6b9c1 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.33146907233667583, ki: 0.6488917766361754, kd: 0.006301075662305949, n: 500.0, out_min: -0.4098216546486022,
  out_max: 0.4098216546486022, i_limit: 0.08196433092972044, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.3842909896399073, ki: 0.7522972241568084, kd: 0.007305196183141953, n: 500.0, out_min: -0.40982165464860226,
  out_max: 0.40982165464860226, i_limit: 0.08196433092972046, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.13970450499922463, ki: 0.6362968301308187, kd: 0.0, n: 500.0, out_min: -0.04931748658770656, out_max: 0.04931748658770656,
  i_limit: 0.009863497317541312, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 12.906014264173471, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 12.906014264173471, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 27.701940248957442, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 6.943747137245172, ki: 0.0, kd: 3.425628798037572, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 6.943747137245172, ki: 0.0, kd: 3.425628798037572, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 8.665148677851937, ki: 0.6376818218121304, kd: 4.121127443866519, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
