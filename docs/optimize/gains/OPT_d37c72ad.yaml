# Gains racemj optimize flew OPT_d37c72ad with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.2656365967083138, ki: 0.5415495057597228, kd: 0.004848848225825945, n: 500.0, out_min: -0.34151773331221125,
  out_max: 0.34151773331221125, i_limit: 0.06830354666244225, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.31660163821036114, ki: 0.6454512022069341, kd: 0.005779148320498908, n: 500.0, out_min: -0.3415177333122112,
  out_max: 0.3415177333122112, i_limit: 0.06830354666244225, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.12422199151350416, ki: 0.5892082716953114, kd: 0.0, n: 500.0, out_min: -0.05022376669471483, out_max: 0.05022376669471483,
  i_limit: 0.010044753338942967, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 13.440429263744305, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 13.440429263744305, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 28.849028116925634, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 7.530709498890883, ki: 0.0, kd: 3.5674779681345745, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 7.530709498890883, ki: 0.0, kd: 3.5674779681345745, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 9.397622950234647, ki: 0.7202230778442357, kd: 4.2917759706746, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
