# Gains racemj optimize flew OPT_a81d3fbf with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.20921164181810464, ki: 0.4105232251278718, kd: 0.0039676641416625325, n: 500.0, out_min: -0.2938323681205705,
  out_max: 0.2938323681205705, i_limit: 0.05876647362411411, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.3685049837481317, ki: 0.7230948196253084, kd: 0.006988635992410961, n: 500.0, out_min: -0.37339431815492186,
  out_max: 0.37339431815492186, i_limit: 0.07467886363098437, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.11140384940255392, ki: 0.5085951018220473, kd: 0.0, n: 500.0, out_min: -0.04405254771992458, out_max: 0.04405254771992458,
  i_limit: 0.008810509543984917, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 12.936439675425662, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 12.936439675425662, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 27.767246462580484, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 6.976524938964945, ki: 0.0, kd: 3.433704580602525, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 6.976524938964945, ki: 0.0, kd: 3.433704580602525, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 8.706052316711643, ki: 0.6422023901361056, kd: 4.1308428366079015, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
