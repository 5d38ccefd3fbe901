# Gains racemj optimize flew OPT_3fd65a35 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.2488905257819827, ki: 0.4792791062573787, kd: 0.004809823864826846, n: 500.0, out_min: -0.31429206279577737,
  out_max: 0.31429206279577737, i_limit: 0.06285841255915547, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.2933847526190568, ki: 0.5649599621480761, kd: 0.0056696773824149015, n: 500.0, out_min: -0.31429206279577737,
  out_max: 0.31429206279577737, i_limit: 0.06285841255915547, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.10689830746647686, ki: 0.4789289081798312, kd: 0.0, n: 500.0, out_min: -0.04385013851032858, out_max: 0.04385013851032858,
  i_limit: 0.008770027702065716, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 12.69530136630588, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 12.69530136630588, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 27.249658391295437, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 6.718860826727386, ki: 0.0, kd: 3.3696995114059183, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 6.718860826727386, ki: 0.0, kd: 3.3696995114059183, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 8.38451154090929, ki: 0.6069552313349156, kd: 4.053842944686215, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
