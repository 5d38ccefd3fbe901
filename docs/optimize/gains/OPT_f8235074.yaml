# Gains racemj optimize flew OPT_f8235074 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.1716207264081841, ki: 0.31781190445888086, kd: 0.0034488177909097334, n: 500.0, out_min: -0.2537024230008015,
  out_max: 0.2537024230008015, i_limit: 0.0507404846001603, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.272004633916177, ki: 0.5037055403258015, kd: 0.005466090490893445, n: 500.0, out_min: -0.29790536780071186,
  out_max: 0.29790536780071186, i_limit: 0.059581073560142375, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.0770809813102863, ki: 0.3320991401819431, kd: 0.0, n: 500.0, out_min: -0.3, out_max: 0.3, i_limit: 0.1, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_roll: {kp: 12.208528128659367, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 12.208528128659367, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 26.204830540646935, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 6.213498989138886, ki: 0.0, kd: 3.2404958403992308, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 6.213498989138886, ki: 0.0, kd: 3.2404958403992308, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 7.753867110421841, ki: 0.5397809322482661, kd: 3.8984073076612717, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
