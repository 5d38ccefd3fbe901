# Gains racemj optimize flew OPT_5752fe3c with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.24523873659545847, ki: 0.5090241069860548, kd: 0.004396840675784812, n: 500.0, out_min: -0.3490119018295165,
  out_max: 0.3490119018295165, i_limit: 0.0698023803659033, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.2994322111648248, ki: 0.6215095380403186, kd: 0.005368465618306688, n: 500.0, out_min: -0.3490119018295166,
  out_max: 0.3490119018295166, i_limit: 0.06980238036590332, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.08771522530967968, ki: 0.42358868939749317, kd: 0.0, n: 500.0, out_min: -0.3, out_max: 0.3, i_limit: 0.1,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 13.683971588446385, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 13.683971588446385, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 29.37177625503342, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 7.806096994651557, ki: 0.0, kd: 3.632121132473576, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 7.806096994651557, ki: 0.0, kd: 3.632121132473576, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 9.741280855342966, ki: 0.7600884023245075, kd: 4.369543508934567, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
