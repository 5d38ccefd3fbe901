# Gains racemj optimize flew OPT_75e578c6 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.2142096412404261, ki: 0.38179943627658014, kd: 0.004472431361298633, n: 500.0, out_min: -0.31588736031905196,
  out_max: 0.31588736031905196, i_limit: 0.0631774720638104, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.25526364897258846, ki: 0.4549725993436955, kd: 0.005329588072943731, n: 500.0, out_min: -0.3158873603190519,
  out_max: 0.3158873603190519, i_limit: 0.06317747206381039, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.09043898748707237, ki: 0.3750352174480351, kd: 0.0, n: 500.0, out_min: -0.3, out_max: 0.3, i_limit: 0.1,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 11.750575903744704, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 11.750575903744704, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 25.221865164056634, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 5.7560945635244165, ki: 0.0, kd: 3.1189420982692617, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 5.7560945635244165, ki: 0.0, kd: 3.1189420982692617, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 7.183069056357146, ki: 0.4812880417297612, kd: 3.7521747494566404, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
