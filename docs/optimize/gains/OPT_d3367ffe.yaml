# Gains racemj optimize flew OPT_d3367ffe with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.23543059417883636, ki: 0.45441048579652094, kd: 0.004539190319240283, n: 500.0, out_min: -0.32470086930132025,
  out_max: 0.32470086930132025, i_limit: 0.06494017386026406, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.2819634516263891, ki: 0.5442247192949109, kd: 0.005436361295634593, n: 500.0, out_min: -0.3247008693013202,
  out_max: 0.3247008693013202, i_limit: 0.06494017386026404, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.11633503742876262, ki: 0.5224155204463055, kd: 0.0, n: 500.0, out_min: -0.04976661983201786, out_max: 0.04976661983201786,
  i_limit: 0.009953323966403574, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 12.724722761113282, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 12.724722761113282, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 27.31280954736212, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 6.750038868315056, ki: 0.0, kd: 3.3775087990192487, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 6.750038868315056, ki: 0.0, kd: 3.3775087990192487, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 8.423418828358209, ki: 0.6111848795357822, kd: 4.063237736532541, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
