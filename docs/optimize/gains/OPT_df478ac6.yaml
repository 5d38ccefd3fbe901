# Gains racemj optimize flew OPT_df478ac6 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.22516647121010172, ki: 0.43104274451360114, kd: 0.0043771158698745795, n: 500.0, out_min: -0.3293234553240456,
  out_max: 0.3293234553240456, i_limit: 0.06586469106480912, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.2734896254760617, ki: 0.523549168433696, kd: 0.005316492164591951, n: 500.0, out_min: -0.3293234553240456,
  out_max: 0.3293234553240456, i_limit: 0.06586469106480912, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.11160081766592915, ki: 0.4970545864049872, kd: 0.0, n: 500.0, out_min: -0.052323886409137044, out_max: 0.052323886409137044,
  i_limit: 0.01046477728182741, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 12.620585426755525, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 12.620585426755525, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 27.08928537057019, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 6.640008225848202, ki: 0.0, kd: 3.3498677439092224, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 6.640008225848202, ki: 0.0, kd: 3.3498677439092224, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 8.286110850799407, ki: 0.5963017955889504, kd: 4.029984772622203, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
