# Gains racemj optimize flew OPT_9cd7ddb1 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.21479867255068572, ki: 0.41413175958486714, kd: 0.0041459645834833435, n: 500.0, out_min: -0.28903204435585267,
  out_max: 0.28903204435585267, i_limit: 0.057806408871170535, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.25846696604900693, ki: 0.49832421296355744, kd: 0.004988833843871694, n: 500.0, out_min: -0.28903204435585267,
  out_max: 0.28903204435585267, i_limit: 0.057806408871170535, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.11059653679020384, ki: 0.49609924206646105, kd: 0.0, n: 500.0, out_min: -0.3, out_max: 0.3, i_limit: 0.1,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 12.71071051273577, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 12.71071051273577, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 27.28273314582079, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 6.735180997344068, ki: 0.0, kd: 3.373789543749206, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 6.735180997344068, ki: 0.0, kd: 3.373789543749206, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 8.404877591407143, ki: 0.6091680228987187, kd: 4.058763368214263, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
