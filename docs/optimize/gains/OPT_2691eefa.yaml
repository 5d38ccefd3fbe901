# Gains racemj optimize flew OPT_2691eefa with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.152054173626426, ki: 0.22788849677479878, kd: 0.003209180553631136, n: 500.0, out_min: -0.28011063090657323,
  out_max: 0.28011063090657323, i_limit: 0.05602212618131465, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.22725076917480472, ki: 0.34058806110378714, kd: 0.004796242890545398, n: 500.0, out_min: -0.3199679209179743,
  out_max: 0.3199679209179743, i_limit: 0.06399358418359487, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.06962607279342262, ki: 0.24278175666828053, kd: 0.0, n: 500.0, out_min: -0.3, out_max: 0.3, i_limit: 0.1,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 9.880682441925577, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 9.880682441925577, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 21.2082575629072, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 4.069897755000893, ki: 0.0, kd: 2.6226183874043723, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 4.069897755000893, ki: 0.0, kd: 2.6226183874043723, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 5.078852736669487, ki: 0.2861465007740142, kd: 3.155083416309653, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
