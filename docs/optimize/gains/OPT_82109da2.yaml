# Gains racemj optimize flew OPT_82109da2 with (scaled: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.23973296388855422, ki: 0.5076170643550579, kd: 0.004070547030857531, n: 500.0, out_min: -0.2992197936172586,
  out_max: 0.2992197936172586, i_limit: 0.05984395872345172, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.28778379822165717, ki: 0.6093612011159915, kd: 0.004886426407027784, n: 500.0, out_min: -0.2992197936172587,
  out_max: 0.2992197936172587, i_limit: 0.059843958723451746, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.0911466026050175, ki: 0.44902346318261754, kd: 0.0, n: 500.0, out_min: -0.041449933530778735, out_max: 0.041449933530778735,
  i_limit: 0.008289986706155748, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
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
