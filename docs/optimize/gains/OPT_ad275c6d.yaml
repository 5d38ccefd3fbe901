# Gains racemj optimize flew OPT_ad275c6d with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.1517221361320366, ki: 0.2103403148243854, kd: 0.0034617463470489615, n: 500.0, out_min: -0.28818065141902827,
  out_max: 0.28818065141902827, i_limit: 0.05763613028380565, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.1832878309922247, ki: 0.25410148484089745, kd: 0.004181960494173964, n: 500.0, out_min: -0.28818065141902827,
  out_max: 0.28818065141902827, i_limit: 0.05763613028380565, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.09081925938601822, ki: 0.29293523863646076, kd: 0.0, n: 500.0, out_min: -0.3, out_max: 0.3, i_limit: 0.1,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 9.139794986064066, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 9.139794986064066, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 19.617989675907307, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 3.4824310317546154, ki: 0.0, kd: 2.425965466296934, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 3.4824310317546154, ki: 0.0, kd: 2.425965466296934, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 4.345749068058785, ki: 0.2264837134917526, kd: 2.918504441215606, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
