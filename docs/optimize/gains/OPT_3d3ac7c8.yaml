# Gains racemj optimize flew OPT_3d3ac7c8 with (scaled: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.3022594847211744, ki: 0.6400124113885388, kd: 0.005373199580963996, n: 500.0, out_min: -0.38260802209416855,
  out_max: 0.38260802209416855, i_limit: 0.07652160441883371, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.38431558911536984, ki: 0.8137602270804898, kd: 0.00683189268418671, n: 500.0, out_min: -0.40028856311345196,
  out_max: 0.40028856311345196, i_limit: 0.0800577126226904, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.15589249179592657, ki: 0.7679867877655965, kd: 0.0, n: 500.0, out_min: -0.05328341162158754, out_max: 0.05328341162158754,
  i_limit: 0.01065668232431751, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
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
