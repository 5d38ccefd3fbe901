# Gains racemj optimize flew OPT_a0794da8 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.3319469962940763, ki: 0.6500393929765508, kd: 0.006308102616280998, n: 500.0, out_min: -0.41133992229150607,
  out_max: 0.41133992229150607, i_limit: 0.08226798445830122, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.3849946018921801, ki: 0.7539205358301584, kd: 0.007316184458854409, n: 500.0, out_min: -0.4113399222915061,
  out_max: 0.4113399222915061, i_limit: 0.08226798445830123, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.140021104291773, ki: 0.6379468871162237, kd: 0.0, n: 500.0, out_min: -0.049508729793742164, out_max: 0.049508729793742164,
  i_limit: 0.009901745958748433, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 12.91022514528525, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 12.91022514528525, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 27.710978637926047, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 6.948278987754455, ki: 0.0, kd: 3.4267464874578963, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 6.948278987754455, ki: 0.0, kd: 3.4267464874578963, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 8.670804004532558, ki: 0.638306200141687, kd: 4.1224720555613, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
