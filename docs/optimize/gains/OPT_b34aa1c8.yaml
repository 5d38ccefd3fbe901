# Gains racemj optimize flew OPT_b34aa1c8 with (scaled: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.31259320367043436, ki: 0.6618933074981456, kd: 0.0038903029014437434, n: 500.0, out_min: -0.39562466840042226,
  out_max: 0.39562466840042226, i_limit: 0.07912493368008446, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.4016776084175355, ki: 0.8505230365268296, kd: 0.004998981254625147, n: 500.0, out_min: -0.41830162784732255,
  out_max: 0.41830162784732255, i_limit: 0.08366032556946451, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.11805840936052225, ki: 0.5816014455153665, kd: 0.0, n: 500.0, out_min: -0.04835588674814432, out_max: 0.04835588674814432,
  i_limit: 0.009671177349628864, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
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
