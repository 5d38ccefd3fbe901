# Gains racemj optimize flew OPT_4c474fc9 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.1568508567984035, ki: 0.22529699674492618, kd: 0.0034541266159425583, n: 500.0, out_min: -0.29728706891418516,
  out_max: 0.29728706891418516, i_limit: 0.05945741378283703, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.2028007284543172, ki: 0.29129834539039656, kd: 0.004466022106509313, n: 500.0, out_min: -0.3107768244393224,
  out_max: 0.3107768244393224, i_limit: 0.06215536488786449, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.09436222505024916, ki: 0.3153455968729584, kd: 0.0, n: 500.0, out_min: -0.051370850607934324, out_max: 0.051370850607934324,
  i_limit: 0.010274170121586865, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 9.469594674692342, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 9.469594674692342, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 20.325883769428234, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 3.738284899517449, ki: 0.0, kd: 2.5135038253769357, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 3.738284899517449, ki: 0.0, kd: 2.5135038253769357, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 4.665030827625852, ki: 0.25189629844378675, kd: 3.023815540363973, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
