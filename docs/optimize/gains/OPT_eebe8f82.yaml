# Gains racemj optimize flew OPT_eebe8f82 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.2748026451775628, ki: 0.5662071360426854, kd: 0.0049632644803234306, n: 500.0, out_min: -0.31343143417645697,
  out_max: 0.31343143417645697, i_limit: 0.0626862868352914, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.3205957413679573, ki: 0.6605598589858614, kd: 0.005790342573472647, n: 500.0, out_min: -0.31343143417645697,
  out_max: 0.31343143417645697, i_limit: 0.0626862868352914, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.13101827372944266, ki: 0.6280676056181332, kd: 0.0, n: 500.0, out_min: -0.045853863548333845, out_max: 0.045853863548333845,
  i_limit: 0.009170772709666769, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 13.583675963350075, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 13.583675963350075, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 29.156498063271112, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 7.692087957724787, ki: 0.0, kd: 3.6054997779163562, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 7.692087957724787, ki: 0.0, kd: 3.6054997779163562, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 9.599008212623849, ki: 0.7434975701684243, kd: 4.3375172733653455, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
