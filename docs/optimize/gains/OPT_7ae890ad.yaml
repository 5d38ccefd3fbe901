# Gains racemj optimize flew OPT_7ae890ad with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.2113284614359075, ki: 0.37451446710925196, kd: 0.004437601737853471, n: 500.0, out_min: -0.30867584251862545,
  out_max: 0.30867584251862545, i_limit: 0.061735168503725096, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.25175022271898895, ki: 0.4461495619927772, kd: 0.005286402116648177, n: 500.0, out_min: -0.3086758425186255,
  out_max: 0.3086758425186255, i_limit: 0.0617351685037251, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.0871994946491306, ki: 0.35953789121946333, kd: 0.0, n: 500.0, out_min: -0.3, out_max: 0.3, i_limit: 0.1,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 11.683514200153528, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 11.683514200153528, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 25.07792147487034, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 5.690580838596462, ki: 0.0, kd: 3.1011419859832317, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 5.690580838596462, ki: 0.0, kd: 3.1011419859832317, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 7.101314039113555, ki: 0.47309470439073836, kd: 3.730760715546169, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
