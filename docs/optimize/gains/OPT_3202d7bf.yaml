# Gains racemj optimize flew OPT_3202d7bf with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.2610984003319506, ki: 0.5415330569223106, kd: 0.0046847280913901584, n: 500.0, out_min: -0.3730230335307594,
  out_max: 0.3730230335307594, i_limit: 0.07460460670615188, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.32291671511496356, ki: 0.669747787214299, kd: 0.0057938961117923946, n: 500.0, out_min: -0.3730230335307595,
  out_max: 0.3730230335307595, i_limit: 0.0746046067061519, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.12520991732639256, ki: 0.6041984148316077, kd: 0.0, n: 500.0, out_min: -0.057785863490366615, out_max: 0.057785863490366615,
  i_limit: 0.011557172698073324, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 13.673624354794867, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 13.673624354794867, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 29.349566574919244, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 7.794296185068034, ki: 0.0, kd: 3.6293746779252456, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 7.794296185068034, ki: 0.0, kd: 3.6293746779252456, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 9.726554545824614, ki: 0.7583654668357033, kd: 4.366239447146278, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
