# Gains racemj optimize flew OPT_87ecf879 with (scaled: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.3404021325620643, ki: 0.7207766859783368, kd: 0.004781810627599837, n: 500.0, out_min: -0.4209236823556098,
  out_max: 0.4209236823556098, i_limit: 0.08418473647112196, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.43405945320607847, ki: 0.919089230859632, kd: 0.0060974650503182876, n: 500.0, out_min: -0.44402414967767917,
  out_max: 0.44402414967767917, i_limit: 0.08880482993553585, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.14792364148096648, ki: 0.7287291449819883, kd: 0.0, n: 500.0, out_min: -0.053866704184801925, out_max: 0.053866704184801925,
  i_limit: 0.010773340836960386, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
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
