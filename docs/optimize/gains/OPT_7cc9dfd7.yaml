# Gains racemj optimize flew OPT_7cc9dfd7 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.21132805351734832, ki: 0.3745130212911796, kd: 0.004437601737853471, n: 500.0, out_min: -0.3094330883787351,
  out_max: 0.3094330883787351, i_limit: 0.061886617675747026, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.25174973677598145, ki: 0.44614783962647003, kd: 0.0052864021166481754, n: 500.0, out_min: -0.30943308837873523,
  out_max: 0.30943308837873523, i_limit: 0.061886617675747047, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.08719949464913059, ki: 0.3595371972183924, kd: 0.0, n: 500.0, out_min: -0.3, out_max: 0.3, i_limit: 0.1,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 11.683491647950921, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 11.683491647950921, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 25.077873067999228, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 5.690558870033587, ki: 0.0, kd: 3.1011359999775507, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 5.690558870033587, ki: 0.0, kd: 3.1011359999775507, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 7.1012866243964305, ki: 0.4730919648108018, kd: 3.730753514213583, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
