# Gains racemj optimize flew OPT_938eb29c with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.23151590662457155, ki: 0.46978699640110755, kd: 0.0042458203886351015, n: 500.0, out_min: -0.2991151322505654,
  out_max: 0.2991151322505654, i_limit: 0.05982302645011309, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.38063650775878216, ki: 0.7723792473170247, kd: 0.006980575412132727, n: 500.0, out_min: -0.36544739521128683,
  out_max: 0.36544739521128683, i_limit: 0.07308947904225736, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.13042360061963088, ki: 0.6157386755287098, kd: 0.0, n: 500.0, out_min: -0.04569319441283211, out_max: 0.04569319441283211,
  i_limit: 0.009138638882566422, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 13.377748883660098, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 13.377748883660098, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 28.714488660488282, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 7.460633304550646, ki: 0.0, kd: 3.550840785601432, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 7.460633304550646, ki: 0.0, kd: 3.550840785601432, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 9.310174396775786, ki: 0.7101935651402579, kd: 4.2717609738467965, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
