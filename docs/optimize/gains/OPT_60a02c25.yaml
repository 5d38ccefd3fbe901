# Gains racemj optimize flew OPT_60a02c25 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.1821380607240661, ki: 0.35480952246492337, kd: 0.003479421868049348, n: 500.0, out_min: -0.2879151152721296,
  out_max: 0.2879151152721296, i_limit: 0.05758302305442592, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.30343026362212655, ki: 0.5910897838111621, kd: 0.005796492454557614, n: 500.0, out_min: -0.35113805061529274,
  out_max: 0.35113805061529274, i_limit: 0.07022761012305855, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.09025284133097637, ki: 0.40904918650536143, kd: 0.0, n: 500.0, out_min: -0.04790396352585264, out_max: 0.04790396352585264,
  i_limit: 0.009580792705170529, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 12.842732655587762, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 12.842732655587762, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 27.566110293712036, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 6.875820013659283, ki: 0.0, kd: 3.4088320321019325, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 6.875820013659283, ki: 0.0, kd: 3.4088320321019325, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 8.580381964217823, ki: 0.628347571137668, kd: 4.100920463733347, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
