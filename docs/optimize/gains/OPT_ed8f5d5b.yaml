# Gains racemj optimize flew OPT_ed8f5d5b with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.19946896565320324, ki: 0.38410885802560063, kd: 0.0038547595042673103, n: 500.0, out_min: -0.2772913519385164,
  out_max: 0.2772913519385164, i_limit: 0.05545827038770328, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.3426459330324409, ki: 0.6598186219756625, kd: 0.006621670005807899, n: 500.0, out_min: -0.3473570294926236,
  out_max: 0.3473570294926236, i_limit: 0.06947140589852473, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.10686352585334127, ki: 0.4787718168000153, kd: 0.0, n: 500.0, out_min: -0.043848771954156665, out_max: 0.043848771954156665,
  i_limit: 0.008769754390831334, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 12.69526790842393, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 12.69526790842393, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 27.249586576075984, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 6.718825412277634, ki: 0.0, kd: 3.369690630718079, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 6.718825412277634, ki: 0.0, kd: 3.369690630718079, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 8.384467346979646, ki: 0.6069504325399029, kd: 4.053832260969871, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
