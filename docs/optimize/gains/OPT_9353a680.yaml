# Gains racemj optimize flew OPT_9353a680 with (scaled: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.2896174591119379, ki: 0.6132438442996784, kd: 0.0050904341653444886, n: 500.0, out_min: -0.42817585399504854,
  out_max: 0.42817585399504854, i_limit: 0.08563517079900972, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.4258537961154096, ki: 0.9017143505098193, kd: 0.007484979392591364, n: 500.0, out_min: -0.4921383356561292,
  out_max: 0.4921383356561292, i_limit: 0.09658731648600771, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.09921551801732882, ki: 0.4887740653884333, kd: 0.0, n: 500.0, out_min: -0.3, out_max: 0.3, i_limit: 0.1,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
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
