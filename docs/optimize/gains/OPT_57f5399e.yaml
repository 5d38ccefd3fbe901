# Gains racemj optimize flew OPT_57f5399e with (scaled: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.31013056646587495, ki: 0.6566788528479659, kd: 0.004357514404470528, n: 500.0, out_min: -0.38195012194185,
  out_max: 0.38195012194185, i_limit: 0.07639002438837, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.44482197910670956, ki: 0.9418780944105927, kd: 0.006250006903449994, n: 500.0, out_min: -0.43171672268592404,
  out_max: 0.43171672268592404, i_limit: 0.08634334453718481, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.14354906637304196, ki: 0.7071782938391875, kd: 0.0, n: 500.0, out_min: -0.05621530833462227, out_max: 0.05621530833462227,
  i_limit: 0.011243061666924455, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 13.959547527036298, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 13.959547527036298, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 29.963282511621077, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 8.123670483618943, ki: 0.0, kd: 3.7052669427877953, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 8.123670483618943, ki: 0.0, kd: 3.7052669427877953, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 10.137582944640865, ki: 0.8069407350096531, kd: 4.457539968580886, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
