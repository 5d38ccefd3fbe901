# Gains racemj optimize flew OPT_e66715d7 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.14009453876611092, ki: 0.20364922241260042, kd: 0.0030484531170616117, n: 500.0, out_min: -0.275573111007039,
  out_max: 0.275573111007039, i_limit: 0.05511462220140781, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.21541046974277198, ki: 0.3131326534854211, kd: 0.004687325599689319, n: 500.0, out_min: -0.3192544378475656,
  out_max: 0.3192544378475656, i_limit: 0.06385088756951311, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.05492027127503293, ki: 0.1857437953933231, kd: 0.0, n: 500.0, out_min: -0.3, out_max: 0.3, i_limit: 0.1,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 9.583506321507004, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 9.583506321507004, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 20.570387887363378, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 3.8287629877914813, ki: 0.0, kd: 2.543739265209311, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 3.8287629877914813, ki: 0.0, kd: 2.543739265209311, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 4.777939041517602, ki: 0.2610964190794075, kd: 3.060189621800338, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
