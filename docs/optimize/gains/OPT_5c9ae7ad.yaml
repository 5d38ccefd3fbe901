# Gains racemj optimize flew OPT_5c9ae7ad with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.2503808487865312, ki: 0.4851208361113738, kd: 0.004808982822999476, n: 500.0, out_min: -0.34752912289256,
  out_max: 0.34752912289256, i_limit: 0.069505824578512, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.30055691189463896, ki: 0.582338549869247, kd: 0.005772698006417321, n: 500.0, out_min: -0.34752912289256,
  out_max: 0.34752912289256, i_limit: 0.069505824578512, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.1045719348310343, ki: 0.471394005648776, kd: 0.0, n: 500.0, out_min: -0.047473539616927726, out_max: 0.047473539616927726,
  i_limit: 0.009494707923385547, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 12.77355269685011, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 12.77355269685011, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 27.417619904336313, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 6.801943555369143, ki: 0.0, kd: 3.390469673743426, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 6.801943555369143, ki: 0.0, kd: 3.390469673743426, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 8.48819103585819, ki: 0.6182480091921813, kd: 4.078830032041302, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
