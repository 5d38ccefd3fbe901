# Gains racemj optimize flew OPT_44ae22d4 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.24111802846368477, ki: 0.4902818691392594, kd: 0.004412802331699279, n: 500.0, out_min: -0.31936580813848936,
  out_max: 0.31936580813848936, i_limit: 0.06387316162769788, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.2915476234519694, ki: 0.5928238327092539, kd: 0.005335735534864837, n: 500.0, out_min: -0.3193658081384893,
  out_max: 0.3193658081384893, i_limit: 0.06387316162769786, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.12080653313907617, ki: 0.5715137213926191, kd: 0.0, n: 500.0, out_min: -0.0513743527689752, out_max: 0.0513743527689752,
  i_limit: 0.010274870553795041, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 13.405377007975622, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 13.405377007975622, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 28.7737906752942, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 7.491480968412504, ki: 0.0, kd: 3.5581740874523176, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 7.491480968412504, ki: 0.0, kd: 3.5581740874523176, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 9.34866940364227, ki: 0.7146027972235452, kd: 4.280583141481876, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
