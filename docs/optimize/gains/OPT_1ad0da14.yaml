# Gains racemj optimize flew OPT_1ad0da14 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.16276988274276646, ki: 0.23359969660420457, kd: 0.003587531242289646, n: 500.0, out_min: -0.3053394620806355,
  out_max: 0.3053394620806355, i_limit: 0.061067892416127104, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.19587635862649672, ki: 0.28111255704101956, kd: 0.004317214857917053, n: 500.0, out_min: -0.3053394620806356,
  out_max: 0.3053394620806356, i_limit: 0.061067892416127124, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.09393825513645784, ki: 0.31366120323853813, kd: 0.0, n: 500.0, out_min: -0.05274655054171009, out_max: 0.05274655054171009,
  i_limit: 0.010549310108342019, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 9.461524253857199, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 9.461524253857199, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 20.308561123475513, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 3.7319157406568153, ki: 0.0, kd: 2.5113617026844257, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 3.7319157406568153, ki: 0.0, kd: 2.5113617026844257, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 4.65708271151658, ki: 0.25125281459070065, kd: 3.0212385067340337, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
