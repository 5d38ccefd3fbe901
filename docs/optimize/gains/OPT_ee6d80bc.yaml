# Gains racemj optimize flew OPT_ee6d80bc with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.1910762780946617, ki: 0.36785076019112384, kd: 0.00369354018011228, n: 500.0, out_min: -0.27338023284356416,
  out_max: 0.27338023284356416, i_limit: 0.05467604656871283, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.26930312574870685, ki: 0.5184492837956072, kd: 0.005205679770933681, n: 500.0, out_min: -0.30066994559988747,
  out_max: 0.30066994559988747, i_limit: 0.0601339891199775, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.08861582237891533, ki: 0.3969138450622743, kd: 0.0, n: 500.0, out_min: -0.039876494959586964, out_max: 0.039876494959586964,
  i_limit: 0.007975298991917392, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 12.691932913963187, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 12.691932913963187, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 27.24242822219608, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 6.71529586055036, ki: 0.0, kd: 3.3688054269028527, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 6.71529586055036, ki: 0.0, kd: 3.3688054269028527, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 8.380062795679248, ki: 0.6064722280666628, kd: 4.0527673359732015, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
