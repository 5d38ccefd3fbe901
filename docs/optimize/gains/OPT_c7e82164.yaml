# Gains racemj optimize flew OPT_c7e82164 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.20903459347726258, ki: 0.40267543407687856, kd: 0.00403814707099688, n: 500.0, out_min: -0.2871348928542464,
  out_max: 0.2871348928542464, i_limit: 0.05742697857084929, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.2528001465170058, ki: 0.4869835515742353, kd: 0.0048836135408193565, n: 500.0, out_min: -0.28713489285424637,
  out_max: 0.28713489285424637, i_limit: 0.057426978570849274, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.08061954855350921, ki: 0.36132451177569674, kd: 0.0, n: 500.0, out_min: -0.04044544271558195, out_max: 0.04044544271558195,
  i_limit: 0.008089088543116392, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 12.699886936581022, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 12.699886936581022, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 27.259501026765168, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 6.723715437403479, ki: 0.0, kd: 3.370916654147931, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 6.723715437403479, ki: 0.0, kd: 3.370916654147931, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 8.390569642169314, ki: 0.6076131695481165, kd: 4.055307201514067, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
