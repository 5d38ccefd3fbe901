# Gains racemj optimize flew OPT_5dbf33dd with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.2483078025520961, ki: 0.4953476218680589, kd: 0.004632032416656006, n: 500.0, out_min: -0.3507482380685836,
  out_max: 0.3507482380685836, i_limit: 0.07014964761371671, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.35913384757856315, ki: 0.716433778970936, kd: 0.00669942549853337, n: 500.0, out_min: -0.3925176414671053,
  out_max: 0.3925176414671053, i_limit: 0.07850352829342107, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.1155106191530999, ki: 0.5361196418216281, kd: 0.0, n: 500.0, out_min: -0.050192362659905745, out_max: 0.050192362659905745,
  i_limit: 0.01003847253198115, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 13.151721356818129, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 13.151721356818129, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 28.229334924018517, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 7.210656606854744, ki: 0.0, kd: 3.4908465542880167, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 7.210656606854744, ki: 0.0, kd: 3.4908465542880167, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 8.998226797198765, ki: 0.6748005245109593, kd: 4.1995862322983175, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
