# Gains racemj optimize flew OPT_08c83baf with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.2303658869065815, ki: 0.4500030786191332, kd: 0.0043885574778045585, n: 500.0, out_min: -0.3018833299960326,
  out_max: 0.3018833299960326, i_limit: 0.060376665999206526, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.37199410840848435, ki: 0.7266635536184287, kd: 0.007086628788998243, n: 500.0, out_min: -0.366866093165494,
  out_max: 0.366866093165494, i_limit: 0.0733732186330988, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.1360414815331025, ki: 0.6182850719287597, kd: 0.0, n: 500.0, out_min: -0.04860962276899318, out_max: 0.04860962276899318,
  i_limit: 0.009721924553798637, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 12.878349289251958, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 12.878349289251958, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 27.642559136665316, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 6.91401019478177, ki: 0.0, kd: 3.418285714971935, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 6.91401019478177, ki: 0.0, kd: 3.418285714971935, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 8.62803974767676, ki: 0.6335898544841249, kd: 4.112293509155985, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
