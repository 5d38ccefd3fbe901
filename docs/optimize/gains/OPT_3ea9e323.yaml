# Gains racemj optimize flew OPT_3ea9e323 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.35175225103084423, ki: 0.7107794559357464, kd: 0.0064779835876384514, n: 500.0, out_min: -0.4116188758718133,
  out_max: 0.4116188758718133, i_limit: 0.08232377517436267, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.4064398911751756, ki: 0.8212857881462239, kd: 0.007485128912973105, n: 500.0, out_min: -0.41161887587181334,
  out_max: 0.41161887587181334, i_limit: 0.08232377517436268, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.17666709543903877, ki: 0.8305652208513442, kd: 0.0, n: 500.0, out_min: -0.055022009234931085, out_max: 0.055022009234931085,
  i_limit: 0.011004401846986218, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 13.321737276438594, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 13.321737276438594, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 28.594263301617772, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 7.39828989448172, ki: 0.0, kd: 3.5359736879216324, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 7.39828989448172, ki: 0.0, kd: 3.5359736879216324, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 9.232375636732538, ki: 0.7013102850352004, kd: 4.253875438702427, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
