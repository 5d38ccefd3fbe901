# Gains racemj optimize flew OPT_55fe8237 with (scaled: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.3378866080966891, ki: 0.7154502464110992, kd: 0.005719738467597414, n: 500.0, out_min: -0.38459068212149805,
  out_max: 0.38459068212149805, i_limit: 0.07691813642429962, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.39361999390063, ki: 0.8334616255283919, kd: 0.0066631922271528305, n: 500.0, out_min: -0.3845906821214981,
  out_max: 0.3845906821214981, i_limit: 0.07691813642429962, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.12769114368374956, ki: 0.6290560253034615, kd: 0.0, n: 500.0, out_min: -0.04714821322043301, out_max: 0.04714821322043301,
  i_limit: 0.009429642644086604, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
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
