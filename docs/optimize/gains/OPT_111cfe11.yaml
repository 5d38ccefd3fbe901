# Gains racemj optimize flew OPT_111cfe11 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.210556094689798, ki: 0.42275012120887323, kd: 0.0039025891452407835, n: 500.0, out_min: -0.29920433754021136,
  out_max: 0.29920433754021136, i_limit: 0.059840867508042274, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.3180399376226614, ki: 0.6385539320404062, kd: 0.005894767425981296, n: 500.0, out_min: -0.34509630186568924,
  out_max: 0.34509630186568924, i_limit: 0.06901926037313785, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.11928923768630763, ki: 0.5572335779984783, kd: 0.0, n: 500.0, out_min: -0.046874688305938994, out_max: 0.046874688305938994,
  i_limit: 0.009374937661187799, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 13.236671993657916, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 13.236671993657916, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 28.41167607270137, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 7.3041087367096775, ki: 0.0, kd: 3.513394905933484, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 7.3041087367096775, ki: 0.0, kd: 3.513394905933484, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 9.114846337549164, ki: 0.6879613434837472, kd: 4.2267125312228595, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
