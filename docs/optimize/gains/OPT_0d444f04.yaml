# Gains racemj optimize flew OPT_0d444f04 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.26670387729830286, ki: 0.5350632151719489, kd: 0.004947143446476427, n: 500.0, out_min: -0.3486948768972716,
  out_max: 0.3486948768972716, i_limit: 0.06973897537945432, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.3170811091027502, ki: 0.6361303758514375, kd: 0.005881600773072562, n: 500.0, out_min: -0.3486948768972714,
  out_max: 0.3486948768972714, i_limit: 0.06973897537945428, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.12658084586289112, ki: 0.5908317838650491, kd: 0.0, n: 500.0, out_min: -0.05077126297133825, out_max: 0.05077126297133825,
  i_limit: 0.010154252594267651, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 13.226308511444822, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 13.226308511444822, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 28.38943151608134, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 7.292675897940822, ki: 0.0, kd: 3.5106441385477956, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 7.292675897940822, ki: 0.0, kd: 3.5106441385477956, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 9.100579221281254, ki: 0.6863467168194641, kd: 4.223403280970366, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
