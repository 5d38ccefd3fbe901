# Gains racemj optimize flew OPT_9b56a68b with (scaled: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.20306494624449675, ki: 0.4299752116441026, kd: 0.003474535653561579, n: 500.0, out_min: -0.27229144304890585,
  out_max: 0.27229144304890585, i_limit: 0.05445828860978117, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.2854526393531784, ki: 0.6044251422521275, kd: 0.004884227392164947, n: 500.0, out_min: -0.29851621741709605,
  out_max: 0.29851621741709605, i_limit: 0.05970324348341921, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.08363163195070179, ki: 0.41200180738333897, kd: 0.0, n: 500.0, out_min: -0.03749422265645222, out_max: 0.03749422265645222,
  i_limit: 0.007498844531290444, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 13.959547527036298, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 13.959547527036298, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 29.963282511621077, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 8.123670483618943, ki: 0.0, kd: 3.7052669427877953, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 8.123670483618943, ki: 0.0, kd: 3.7052669427877953, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 10.137582944640865, ki: 0.8069407350096531, kd: 4.457539968580886, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
