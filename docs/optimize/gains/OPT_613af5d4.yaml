# Gains racemj optimize flew OPT_613af5d4 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.23313388790378137, ki: 0.4275490225290786, kd: 0.004730704642268239, n: 500.0, out_min: -0.3129151745993155,
  out_max: 0.3129151745993155, i_limit: 0.0625830349198631, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.3171739169485563, ki: 0.5816717568706358, kd: 0.0064360275325318714, n: 500.0, out_min: -0.3434815913956542,
  out_max: 0.3434815913956542, i_limit: 0.06869631827913085, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.10510742481700482, ki: 0.44847062164917095, kd: 0.0, n: 500.0, out_min: -0.03891488260864821, out_max: 0.03891488260864821,
  i_limit: 0.007782976521729643, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 12.090475873732819, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 12.090475873732819, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 25.95143887027601, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 6.093915182137752, ki: 0.0, kd: 3.2091613636295704, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 6.093915182137752, ki: 0.0, kd: 3.2091613636295704, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 7.604637674693936, ki: 0.5242733702192719, kd: 3.860711053989939, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
