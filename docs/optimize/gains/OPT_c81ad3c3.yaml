# Gains racemj optimize flew OPT_c81ad3c3 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.1573518957602932, ki: 0.23600596677853036, kd: 0.0033184925052983437, n: 500.0, out_min: -0.2879639154369531,
  out_max: 0.2879639154369531, i_limit: 0.057592783087390624, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.23421110578567325, ki: 0.3512840959693403, kd: 0.0049394244375130245, n: 500.0, out_min: -0.32893854523105176,
  out_max: 0.32893854523105176, i_limit: 0.06578770904621035, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.07217867132561878, ki: 0.25187205061410983, kd: 0.0, n: 500.0, out_min: -0.3, out_max: 0.3, i_limit: 0.1,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 9.888123606678171, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 9.888123606678171, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 21.224229550628557, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 4.076030162082691, ki: 0.0, kd: 2.624593487365186, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 4.076030162082691, ki: 0.0, kd: 2.624593487365186, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 5.0865054086442285, ki: 0.28679348054199516, kd: 3.1574595169127164, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
