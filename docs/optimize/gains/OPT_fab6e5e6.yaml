# Gains racemj optimize flew OPT_fab6e5e6 with (scaled: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.33998550280105283, ki: 0.719894502849337, kd: 0.0057553367029378934, n: 500.0, out_min: -0.41001220796421844,
  out_max: 0.41001220796421844, i_limit: 0.0820024415928437, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.43022432102662495, ki: 0.9109686182130841, kd: 0.007282915903475994, n: 500.0, out_min: -0.43405696674756705,
  out_max: 0.43405696674756705, i_limit: 0.08681139334951342, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.13520001602515672, ki: 0.6660476384516317, kd: 0.0, n: 500.0, out_min: -0.04532411881029756, out_max: 0.04532411881029756,
  i_limit: 0.009064823762059512, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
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
