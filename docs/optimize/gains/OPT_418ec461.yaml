# Gains racemj optimize flew OPT_418ec461 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.22932805896672365, ki: 0.4622936279346543, kd: 0.004233479121916557, n: 500.0, out_min: -0.2972820500847619,
  out_max: 0.2972820500847619, i_limit: 0.05945641001695238, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.275795369751804, ki: 0.555965295413944, kd: 0.005091282527860835, n: 500.0, out_min: -0.2972820500847618,
  out_max: 0.2972820500847618, i_limit: 0.05945641001695236, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.10557324061887731, ki: 0.49514757457854697, kd: 0.0, n: 500.0, out_min: -0.045450709408484766, out_max: 0.045450709408484766,
  i_limit: 0.009090141881696953, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 13.289957599626115, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 13.289957599626115, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 28.526050242948347, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 7.3630340089654, ki: 0.0, kd: 3.5275384441776856, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 7.3630340089654, ki: 0.0, kd: 3.5275384441776856, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 9.188379580463495, ki: 0.6963032154011114, kd: 4.243727604089174, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
