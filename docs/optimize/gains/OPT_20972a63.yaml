# Gains racemj optimize flew OPT_20972a63 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.2822205288452088, ki: 0.5682689675123945, kd: 0.005215839290861558, n: 500.0, out_min: -0.37292095931112756,
  out_max: 0.37292095931112756, i_limit: 0.07458419186222552, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.33719255974870854, ki: 0.6789586447354325, kd: 0.006231801098665382, n: 500.0, out_min: -0.37292095931112756,
  out_max: 0.37292095931112756, i_limit: 0.07458419186222552, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.1401819999996332, ki: 0.6567161281637512, kd: 0.0, n: 500.0, out_min: -0.05442838063704371, out_max: 0.05442838063704371,
  i_limit: 0.010885676127408742, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 13.274807201838312, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 13.274807201838312, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 28.49353087595596, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 7.346256030733142, ki: 0.0, kd: 3.523517091194395, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 7.346256030733142, ki: 0.0, kd: 3.523517091194395, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 9.167442228768117, ki: 0.6939245962508247, kd: 4.238889803755873, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
