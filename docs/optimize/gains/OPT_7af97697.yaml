# Gains racemj optimize flew OPT_7af97697 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.1459065049447522, ki: 0.21203877173460803, kd: 0.0031758054821083843, n: 500.0, out_min: -0.2781517550973679,
  out_max: 0.2781517550973679, i_limit: 0.055630351019473584, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.2213166712721529, ki: 0.3216286700768317, kd: 0.004817185485830267, n: 500.0, out_min: -0.32054159133094223,
  out_max: 0.32054159133094223, i_limit: 0.06410831826618844, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.05677154037293692, ki: 0.19195144892480925, kd: 0.0, n: 500.0, out_min: -0.3, out_max: 0.3, i_limit: 0.1,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 9.580838259387152, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 9.580838259387152, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 20.5646610614114, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 3.8266314181627936, ki: 0.0, kd: 2.543031084492504, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 3.8266314181627936, ki: 0.0, kd: 2.543031084492504, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 4.77527904146508, ki: 0.2608784109142606, kd: 3.059337660551962, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
