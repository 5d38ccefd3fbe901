# Gains racemj optimize flew OPT_fa376a43 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.24922316987503682, ki: 0.490874845949885, kd: 0.004708764735935596, n: 500.0, out_min: -0.3407622353321254,
  out_max: 0.3407622353321254, i_limit: 0.06815244706642508, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.299976131895543, ki: 0.5908388758826082, kd: 0.005667679422424285, n: 500.0, out_min: -0.34076223533212535,
  out_max: 0.34076223533212535, i_limit: 0.06815244706642508, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.09939916022153288, ki: 0.4554966308527243, kd: 0.0, n: 500.0, out_min: -0.046217902034453084, out_max: 0.046217902034453084,
  i_limit: 0.009243580406890618, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 12.98509841979304, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 12.98509841979304, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 27.871689368148648, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 7.02910623433981, ki: 0.0, kd: 3.4466200161947476, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 7.02910623433981, ki: 0.0, kd: 3.4466200161947476, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 8.771668868278354, ki: 0.6494763654178499, kd: 4.146380467567535, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
