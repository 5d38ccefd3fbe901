# Gains racemj optimize flew OPT_6bed71d8 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.24622090634969424, ki: 0.5116879750936449, kd: 0.004409055641381944, n: 500.0, out_min: -0.33515053511932047,
  out_max: 0.33515053511932047, i_limit: 0.0670301070238641, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.2990368782322576, ki: 0.6214483447789436, kd: 0.005354826503150912, n: 500.0, out_min: -0.33515053511932036,
  out_max: 0.33515053511932036, i_limit: 0.06703010702386407, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.12077354248434931, ki: 0.5839453193367523, kd: 0.0, n: 500.0, out_min: -0.05268563902337503, out_max: 0.05268563902337503,
  i_limit: 0.010537127804675007, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 13.700712989147249, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 13.700712989147249, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 29.40771060877008, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 7.825209127253966, ki: 0.0, kd: 3.6365647835641814, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 7.825209127253966, ki: 0.0, kd: 3.6365647835641814, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 9.765131013950036, ki: 0.7628815648668427, kd: 4.374889345725451, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
