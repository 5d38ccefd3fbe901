# Gains racemj optimize flew OPT_36ef4e3a with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.21524800988059856, ki: 0.3836278628518668, kd: 0.004494372726784307, n: 500.0, out_min: -0.3161247124484385,
  out_max: 0.3161247124484385, i_limit: 0.0632249424896877, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.2562916114675151, ki: 0.4567782216833679, kd: 0.005351362037317606, n: 500.0, out_min: -0.31612471244843854,
  out_max: 0.31612471244843854, i_limit: 0.06322494248968771, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.09084421524875383, ki: 0.3766937083486804, kd: 0.0, n: 500.0, out_min: -0.3, out_max: 0.3, i_limit: 0.1,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 11.749892164149255, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 11.749892164149255, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 25.22039756042384, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 5.755424714608657, ki: 0.0, kd: 3.118760614040236, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 5.755424714608657, ki: 0.0, kd: 3.118760614040236, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 7.1822331473973255, ki: 0.4812040314108189, kd: 3.7519564188432084, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
