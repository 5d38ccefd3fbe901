# Gains racemj optimize flew OPT_d3da4204 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.190207839475338, ki: 0.35750273669237576, kd: 0.0037659833334315784, n: 500.0, out_min: -0.27133478316520937,
  out_max: 0.27133478316520937, i_limit: 0.054266956633041874, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.2578908331081406, ki: 0.484715450521644, kd: 0.005106059676662106, n: 500.0, out_min: -0.29021889914989535,
  out_max: 0.29021889914989535, i_limit: 0.058043779829979075, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.10736320837210864, ki: 0.4694901991786208, kd: 0.0, n: 500.0, out_min: -0.3, out_max: 0.3, i_limit: 0.1,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 12.391213541073645, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 12.391213541073645, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 26.596953180175152, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 6.400844819666754, ki: 0.0, kd: 3.2889858232039884, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 6.400844819666754, ki: 0.0, kd: 3.2889858232039884, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 7.987657230311446, ki: 0.564376781611018, kd: 3.9567421158587566, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
