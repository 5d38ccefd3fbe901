# Gains racemj optimize flew OPT_96d74bab with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.25577440226926784, ki: 0.5040949769817953, kd: 0.004829506179983964, n: 500.0, out_min: -0.31805429115673195,
  out_max: 0.31805429115673195, i_limit: 0.06361085823134639, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.3473455076879807, ki: 0.6845686047909137, kd: 0.006558542454153664, n: 500.0, out_min: -0.3483138522255354,
  out_max: 0.3483138522255354, i_limit: 0.06966277044510709, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.14080428717013654, ki: 0.6456412372874101, kd: 0.0, n: 500.0, out_min: -0.04945072791317258, out_max: 0.04945072791317258,
  i_limit: 0.009890145582634517, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 12.993261371362358, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 12.993261371362358, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 27.889210625447742, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 7.037946566086576, ki: 0.0, kd: 3.4487866992155825, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 7.037946566086576, ki: 0.0, kd: 3.4487866992155825, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 8.78270077762545, ki: 0.6507019959371895, kd: 4.148987047960728, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
