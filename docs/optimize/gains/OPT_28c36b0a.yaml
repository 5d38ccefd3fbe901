# Gains racemj optimize flew OPT_28c36b0a with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.20885399455811152, ki: 0.4017275339810965, kd: 0.004040684228351946, n: 500.0, out_min: -0.2910890108903339,
  out_max: 0.2910890108903339, i_limit: 0.05821780217806678, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.2524692247910342, ki: 0.48562077683029964, kd: 0.0048845051631202, n: 500.0, out_min: -0.291089010890334,
  out_max: 0.291089010890334, i_limit: 0.0582178021780668, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.07998104011125298, ki: 0.35792822909217786, kd: 0.0, n: 500.0, out_min: -0.04081068263066121, out_max: 0.04081068263066121,
  i_limit: 0.008162136526132242, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 12.680947251363202, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 12.680947251363202, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 27.218848194876198, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 6.703675873594636, ki: 0.0, kd: 3.3658895148793784, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 6.703675873594636, ki: 0.0, kd: 3.3658895148793784, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 8.365562135932297, ki: 0.604898771721006, kd: 4.049259412093438, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
