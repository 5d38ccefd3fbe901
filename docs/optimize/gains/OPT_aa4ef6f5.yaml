# Gains racemj optimize flew OPT_aa4ef6f5 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.19250868819827477, ki: 0.3713276298866571, kd: 0.0037140208968319795, n: 500.0, out_min: -0.2794486963593922,
  out_max: 0.2794486963593922, i_limit: 0.05588973927187844, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.27136742922251766, ki: 0.5234372810116926, kd: 0.0052354224231892935, n: 500.0, out_min: -0.3073441830756563,
  out_max: 0.3073441830756563, i_limit: 0.061468836615131264, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.0894263823612858, ki: 0.4013217380804254, kd: 0.0, n: 500.0, out_min: -0.040761668888529466, out_max: 0.040761668888529466,
  i_limit: 0.008152333777705894, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 12.71656496162045, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 12.71656496162045, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 27.295299348668113, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 6.741386764296847, ki: 0.0, kd: 3.3753434835082596, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 6.741386764296847, ki: 0.0, kd: 3.3753434835082596, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 8.412621809657471, ki: 0.6100101440207094, kd: 4.060632801292015, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
