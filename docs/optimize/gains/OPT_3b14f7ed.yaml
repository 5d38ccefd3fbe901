# Gains racemj optimize flew OPT_3b14f7ed with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.26315771835844837, ki: 0.5353925776955628, kd: 0.004813498244189494, n: 500.0, out_min: -0.344310862319475,
  out_max: 0.344310862319475, i_limit: 0.068862172463895, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.3139076197390654, ki: 0.6386429048661089, kd: 0.005741780198875122, n: 500.0, out_min: -0.344310862319475,
  out_max: 0.344310862319475, i_limit: 0.068862172463895, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.13199805718566537, ki: 0.6248040905894978, kd: 0.0, n: 500.0, out_min: -0.05222981076263991, out_max: 0.05222981076263991,
  i_limit: 0.010445962152527983, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 13.412789754071847, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 13.412789754071847, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 28.789701664173887, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 7.499768359376094, ki: 0.0, kd: 3.56014164428125, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 7.499768359376094, ki: 0.0, kd: 3.56014164428125, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 9.359011294473206, ki: 0.7157889105565433, kd: 4.282950167485898, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
