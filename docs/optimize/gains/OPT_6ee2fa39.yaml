# Gains racemj optimize flew OPT_6ee2fa39 with (scaled: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.2648129841711068, ki: 0.5607221779084574, kd: 0.0046606356348427224, n: 500.0, out_min: -0.3724491854775113,
  out_max: 0.3724491854775113, i_limit: 0.07448983709550226, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.3279056483186685, ki: 0.6943162921155189, kd: 0.005771049158347635, n: 500.0, out_min: -0.3724491854775114,
  out_max: 0.3724491854775114, i_limit: 0.07448983709550228, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.12389977101253644, ki: 0.6103782552233035, kd: 0.0, n: 500.0, out_min: -0.05705799021069979, out_max: 0.05705799021069979,
  i_limit: 0.011411598042139958, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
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
