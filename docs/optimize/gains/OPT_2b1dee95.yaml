# Gains racemj optimize flew OPT_2b1dee95 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.2113282009494508, ki: 0.3745135438461407, kd: 0.004437601737853471, n: 500.0, out_min: -0.30995863393163137,
  out_max: 0.30995863393163137, i_limit: 0.06199172678632628, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.2517499124080964, ki: 0.4461484621329084, kd: 0.005286402116648176, n: 500.0, out_min: -0.3099586339316315,
  out_max: 0.3099586339316315, i_limit: 0.0619917267863263, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.08719949464913059, ki: 0.3595374480479629, kd: 0.0, n: 500.0, out_min: -0.3, out_max: 0.3, i_limit: 0.1,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 11.683499798888336, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 11.683499798888336, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 25.077890563468905, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 5.690566810023921, ki: 0.0, kd: 3.101138163471668, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 5.690566810023921, ki: 0.0, kd: 3.101138163471668, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 7.1012965327636834, ki: 0.47309295496318154, kd: 3.7307561169576355, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
