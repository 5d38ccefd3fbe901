# Gains racemj optimize flew OPT_dc85ec9a with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.1839004916759361, ki: 0.36248936019910727, kd: 0.0034719339641230804, n: 500.0, out_min: -0.2553773148461688,
  out_max: 0.2553773148461688, i_limit: 0.051075462969233765, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.2841078644121406, ki: 0.5600098023651318, kd: 0.005363790683415881, n: 500.0, out_min: -0.2952169066554898,
  out_max: 0.2952169066554898, i_limit: 0.05904338133109796, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.10751119404860203, ki: 0.4930445355609877, kd: 0.0, n: 500.0, out_min: -0.3, out_max: 0.3, i_limit: 0.1,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 12.994969260574878, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 12.994969260574878, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 27.892876501212996, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 7.03979688259402, ki: 0.0, kd: 3.449240022321424, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 7.03979688259402, ki: 0.0, kd: 3.449240022321424, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 8.78500980001944, ki: 0.6509586227312412, kd: 4.149532408360982, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
