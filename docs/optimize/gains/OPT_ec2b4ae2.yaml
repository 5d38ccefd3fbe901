# Gains racemj optimize flew OPT_ec2b4ae2 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.16763935231308144, ki: 0.25038163871287716, kd: 0.003550335017297595, n: 500.0, out_min: -0.29827384954670894,
  out_max: 0.29827384954670894, i_limit: 0.05965476990934179, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.222287424603524, ki: 0.3320025332330779, kd: 0.004707694324664883, n: 500.0, out_min: -0.3184229700830942,
  out_max: 0.3184229700830942, i_limit: 0.06368459401661884, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.07036498681254087, ki: 0.24451370432012573, kd: 0.0, n: 500.0, out_min: -0.3, out_max: 0.3, i_limit: 0.1,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 9.846670072819506, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 9.846670072819506, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 21.135252171977378, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 4.041926284121402, ki: 0.0, kd: 2.6135905226651652, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 4.041926284121402, ki: 0.0, kd: 2.6135905226651652, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 5.043946950338513, ki: 0.28320164654392915, kd: 3.14422264203149, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
