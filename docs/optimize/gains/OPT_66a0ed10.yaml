# Gains racemj optimize flew OPT_66a0ed10 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.2685677018501493, ki: 0.5457004943883043, kd: 0.004918743296497096, n: 500.0, out_min: -0.3158004470654503,
  out_max: 0.3158004470654503, i_limit: 0.06316008941309006, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.31478951313947695, ki: 0.6396182108461926, kd: 0.0057652830064663495, n: 500.0, out_min: -0.3158004470654503,
  out_max: 0.3158004470654503, i_limit: 0.06316008941309006, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.12080442776517261, ki: 0.5710886226025644, kd: 0.0, n: 500.0, out_min: -0.044017003129840006, out_max: 0.044017003129840006,
  i_limit: 0.008803400625968, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 13.39563938159113, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 13.39563938159113, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 28.75288947847632, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 7.48060134188115, ki: 0.0, kd: 3.555589440272758, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 7.48060134188115, ki: 0.0, kd: 3.555589440272758, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 9.335092644640204, ki: 0.7130466720329451, kd: 4.277473738492709, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
