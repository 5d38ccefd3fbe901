# Gains racemj optimize flew OPT_fc573ee4 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.19949305289826497, ki: 0.38848522194771506, kd: 0.0038122554107219643, n: 500.0, out_min: -0.3067651748465519,
  out_max: 0.3067651748465519, i_limit: 0.06135303496931038, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.28287360886862667, ki: 0.5508573613363923, kd: 0.005405634082455057, n: 500.0, out_min: -0.33760401224257275,
  out_max: 0.33760401224257275, i_limit: 0.06752080244851455, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.08957879192621017, ki: 0.405856044841036, kd: 0.0, n: 500.0, out_min: -0.04406948569599777, out_max: 0.04406948569599777,
  i_limit: 0.008813897139199554, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 12.838361772538208, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 12.838361772538208, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 27.5567284707421, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 6.871140590396014, ki: 0.0, kd: 3.407671873547872, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 6.871140590396014, ki: 0.0, kd: 3.407671873547872, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 8.574542480506597, ki: 0.6277062358683735, kd: 4.099524760480527, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
