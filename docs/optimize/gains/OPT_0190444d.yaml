# Gains racemj optimize flew OPT_0190444d with (scaled: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.3222887089379951, ki: 0.6824228326895418, kd: 0.004011344819091031, n: 500.0, out_min: -0.40329804026137284,
  out_max: 0.40329804026137284, i_limit: 0.08065960805227457, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.38478707269112816, ki: 0.8147585591610513, kd: 0.004789226515502027, n: 500.0, out_min: -0.4032980402613728,
  out_max: 0.4032980402613728, i_limit: 0.08065960805227457, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.1167170917022951, ki: 0.5749935952728826, kd: 0.0, n: 500.0, out_min: -0.05145566393987288, out_max: 0.05145566393987288,
  i_limit: 0.010291132787974576, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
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
