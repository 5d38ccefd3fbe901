# Gains racemj optimize flew OPT_1f453038 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.30556052769412817, ki: 0.6353141645801075, kd: 0.00546898716068416, n: 500.0, out_min: -0.3516331231474138,
  out_max: 0.3516331231474138, i_limit: 0.07032662462948276, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.3981011424514581, ki: 0.8277224046036191, kd: 0.007125298719539289, n: 500.0, out_min: -0.3830190009419859,
  out_max: 0.3830190009419859, i_limit: 0.07660380018839719, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.1598771211699668, ki: 0.7733884780215299, kd: 0.0, n: 500.0, out_min: -0.047122478347139, out_max: 0.047122478347139,
  i_limit: 0.009424495669427801, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 13.707371083027203, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 13.707371083027203, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 29.422001784578438, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 7.832816561511963, ki: 0.0, kd: 3.6383320339071887, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 7.832816561511963, ki: 0.0, kd: 3.6383320339071887, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 9.774624382242346, ki: 0.7639943111608628, kd: 4.377015397413515, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
