# Gains racemj optimize flew OPT_7cdef047 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.20769891566869803, ki: 0.4111343353713839, kd: 0.003904681815257382, n: 500.0, out_min: -0.276545666149083,
  out_max: 0.276545666149083, i_limit: 0.0553091332298166, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.2826700264349291, ki: 0.5595376031385354, kd: 0.005314117834391437, n: 500.0, out_min: -0.2994925779453668,
  out_max: 0.2994925779453668, i_limit: 0.059898515589073366, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.10986779577316647, ki: 0.5059877719002909, kd: 0.0, n: 500.0, out_min: -0.042250091799747765, out_max: 0.042250091799747765,
  i_limit: 0.008450018359949553, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 13.050056797645217, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 13.050056797645217, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 28.01111840217083, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 7.099608805898111, ki: 0.0, kd: 3.4638618451040752, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 7.099608805898111, ki: 0.0, kd: 3.4638618451040752, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 8.859649500730638, ki: 0.659272286837904, kd: 4.167122870930499, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
