# Gains racemj optimize flew OPT_10247ef5 with (scaled: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.3080135201735423, ki: 0.6521961617462231, kd: 0.0038382938553259355, n: 500.0, out_min: -0.3930516869594936,
  out_max: 0.3930516869594936, i_limit: 0.07861033739189872, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.39675543024965604, ki: 0.8401006832914479, kd: 0.00494414637752406, n: 500.0, out_min: -0.41528224092648336,
  out_max: 0.41528224092648336, i_limit: 0.08305644818529667, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.115673870907447, ki: 0.5698542856247023, kd: 0.0, n: 500.0, out_min: -0.04803759376354803, out_max: 0.04803759376354803,
  i_limit: 0.009607518752709605, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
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
