# Gains racemj optimize flew OPT_8a104020 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.1604586509291142, ki: 0.2370012168953879, kd: 0.003436335526488999, n: 500.0, out_min: -0.296567475898272,
  out_max: 0.296567475898272, i_limit: 0.059313495179654396, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.20753681433515778, ki: 0.30653677606795837, kd: 0.00444454770138451, n: 500.0, out_min: -0.30997730879877866,
  out_max: 0.30997730879877866, i_limit: 0.06199546175975573, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.0934693090148639, ki: 0.321200758970033, kd: 0.0, n: 500.0, out_min: -0.05015792965621733, out_max: 0.05015792965621733,
  i_limit: 0.010031585931243467, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 9.737563945088977, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 9.737563945088977, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 20.901062795666487, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 3.9528493320850777, ki: 0.0, kd: 2.5846306063388984, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 3.9528493320850777, ki: 0.0, kd: 2.5846306063388984, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 4.932787223766029, ki: 0.27389151764911995, kd: 3.109383051118246, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
