# Gains racemj optimize flew OPT_df087e4f with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.2585844046755592, ki: 0.5160269588346992, kd: 0.004822066617359201, n: 500.0, out_min: -0.38586525011345335,
  out_max: 0.38586525011345335, i_limit: 0.07717305002269068, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.31813134488295425, ki: 0.6348578933672256, kd: 0.005932494421001234, n: 500.0, out_min: -0.38586525011345346,
  out_max: 0.38586525011345346, i_limit: 0.0771730500226907, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.1088673216230557, ki: 0.5054610462290029, kd: 0.0, n: 500.0, out_min: -0.05450169162909558, out_max: 0.05450169162909558,
  i_limit: 0.010900338325819117, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 13.156275081052469, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 13.156275081052469, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 28.23910920398348, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 7.215650786002803, ki: 0.0, kd: 3.4920552441713664, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 7.215650786002803, ki: 0.0, kd: 3.4920552441713664, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 9.00445906689212, ki: 0.6755017071554759, kd: 4.201040320100314, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
