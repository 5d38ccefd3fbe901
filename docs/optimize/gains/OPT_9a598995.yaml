# Gains racemj optimize flew OPT_9a598995 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.21296720086131313, ki: 0.4249825663990798, kd: 0.003971506429736875, n: 500.0, out_min: -0.3416757685104403,
  out_max: 0.3416757685104403, i_limit: 0.06833515370208806, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.35945891826495235, ki: 0.7173112713199351, kd: 0.006703348681589644, n: 500.0, out_min: -0.4242002138432801,
  out_max: 0.4242002138432801, i_limit: 0.08484004276865603, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.10792043569200167, ki: 0.5010512769777167, kd: 0.0, n: 500.0, out_min: -0.05456479577141959, out_max: 0.05456479577141959,
  i_limit: 0.010912959154283919, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 13.155921555811624, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 13.155921555811624, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 28.238350384498403, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 7.215263004447135, ki: 0.0, kd: 3.491961408365743, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 7.215263004447135, ki: 0.0, kd: 3.491961408365743, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 9.003975151684958, ki: 0.6754472539416448, kd: 4.200927432996494, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
