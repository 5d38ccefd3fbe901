# Gains racemj optimize flew OPT_35194307 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.23012874810254944, ki: 0.4653975267414449, kd: 0.004234660696809709, n: 500.0, out_min: -0.3074572554077067,
  out_max: 0.3074572554077067, i_limit: 0.06149145108154134, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.39327431719762634, ki: 0.7953325956179316, kd: 0.007236745986030997, n: 500.0, out_min: -0.38514500854888534,
  out_max: 0.38514500854888534, i_limit: 0.07702900170977707, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.13264106116603694, ki: 0.6240958217659234, kd: 0.0, n: 500.0, out_min: -0.047113198176600445, out_max: 0.047113198176600445,
  i_limit: 0.00942263963532009, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 13.332637746269167, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 13.332637746269167, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 28.617660468066777, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 7.410402102943835, ki: 0.0, kd: 3.538866987324486, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 7.410402102943835, ki: 0.0, kd: 3.538866987324486, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 9.247490543002439, ki: 0.7030332288969685, kd: 4.257356158965887, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
