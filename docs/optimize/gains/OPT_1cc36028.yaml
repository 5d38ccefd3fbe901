# Gains racemj optimize flew OPT_1cc36028 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.13753134441921613, ki: 0.16740357131642092, kd: 0.003574032710549856, n: 500.0, out_min: -0.30165681949269896,
  out_max: 0.30165681949269896, i_limit: 0.0603313638985398, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.16547356535341307, ki: 0.2014149277432069, kd: 0.004300168356543565, n: 500.0, out_min: -0.30165681949269896,
  out_max: 0.30165681949269896, i_limit: 0.0603313638985398, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.07607512864176999, ki: 0.21543974040748712, kd: 0.0, n: 500.0, out_min: -0.04999499726805192, out_max: 0.04999499726805192,
  i_limit: 0.009998999453610385, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 8.024646566178028, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 8.024646566178028, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 17.224394390478512, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 2.6844878517160957, ki: 0.0, kd: 2.129972879968241, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 2.6844878517160957, ki: 0.0, kd: 2.129972879968241, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 3.3499904157276035, ki: 0.1532870108701979, kd: 2.56241706496544, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
