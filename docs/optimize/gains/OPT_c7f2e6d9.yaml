# Gains racemj optimize flew OPT_c7f2e6d9 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.17867762893611638, ki: 0.2679913181430761, kd: 0.0037682482106164944, n: 500.0, out_min: -0.3089280753736836,
  out_max: 0.3089280753736836, i_limit: 0.061785615074736726, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.2128878568665042, ki: 0.3193018494705184, kd: 0.004489729858604767, n: 500.0, out_min: -0.3089280753736835,
  out_max: 0.3089280753736835, i_limit: 0.061785615074736705, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.0721795799076327, ki: 0.25187495476314603, kd: 0.0, n: 500.0, out_min: -0.3, out_max: 0.3, i_limit: 0.1,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 9.888113148123864, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 9.888113148123864, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 21.224207102005725, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 4.076021539747058, ki: 0.0, kd: 2.624590711362922, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 4.076021539747058, ki: 0.0, kd: 2.624590711362922, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 5.086494648773695, ki: 0.28679257052848667, kd: 3.157456177304198, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
