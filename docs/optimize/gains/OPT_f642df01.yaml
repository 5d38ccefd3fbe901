# Gains racemj optimize flew OPT_f642df01 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.23869809871510497, ki: 0.46207187055529586, kd: 0.004588696435123058, n: 500.0, out_min: -0.2807952087581844,
  out_max: 0.2807952087581844, i_limit: 0.056159041751636884, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.3610373498973605, ki: 0.6988962396659568, kd: 0.006940527843908873, n: 500.0, out_min: -0.3251377514913893,
  out_max: 0.3251377514913893, i_limit: 0.06502755029827786, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.13334286750255434, ki: 0.6005517718875234, kd: 0.0, n: 500.0, out_min: -0.04382188180051041, out_max: 0.04382188180051041,
  i_limit: 0.008764376360102083, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 12.762138525796722, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 12.762138525796722, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 27.393120110826082, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 6.789792846633213, ki: 0.0, kd: 3.3874400232048583, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 6.789792846633213, ki: 0.0, kd: 3.3874400232048583, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 8.473028084838075, ki: 0.616592130491412, kd: 4.075185277540473, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
