# Gains racemj optimize flew OPT_881b676d with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.26207102254998893, ki: 0.5439334965451518, kd: 0.004698866878039786, n: 500.0, out_min: -0.3756805134041276,
  out_max: 0.3756805134041276, i_limit: 0.07513610268082553, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.3244380415235602, ki: 0.6733774555502788, kd: 0.005817091689335336, n: 500.0, out_min: -0.37568051340412767,
  out_max: 0.37568051340412767, i_limit: 0.07513610268082554, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.12581380588032637, ki: 0.6075404414718184, kd: 0.0, n: 500.0, out_min: -0.05820031160927293, out_max: 0.05820031160927293,
  i_limit: 0.011640062321854586, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 13.683263313512644, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 13.683263313512644, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 29.37025598785467, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 7.8052889368869725, ki: 0.0, kd: 3.6319331358574023, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 7.8052889368869725, ki: 0.0, kd: 3.6319331358574023, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 9.740272474632663, ki: 0.7599703831452779, kd: 4.369317343736892, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
