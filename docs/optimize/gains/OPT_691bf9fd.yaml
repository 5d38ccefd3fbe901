# Gains racemj optimize flew OPT_691bf9fd with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.19495009254870965, ki: 0.35748535782446544, kd: 0.003956303245865696, n: 500.0, out_min: -0.2800485380826508,
  out_max: 0.2800485380826508, i_limit: 0.05600970761653016, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.2720852099858409, ki: 0.4989301486288368, kd: 0.005521677806590798, n: 500.0, out_min: -0.30728741592753406,
  out_max: 0.30728741592753406, i_limit: 0.06145748318550681, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.08831173516329188, ki: 0.37676740316586566, kd: 0.0, n: 500.0, out_min: -0.03933042079230284, out_max: 0.03933042079230284,
  i_limit: 0.007866084158460568, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 12.089203712418852, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 12.089203712418852, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 25.948708256781774, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 6.092632844640076, ki: 0.0, kd: 3.208823695287999, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 6.092632844640076, ki: 0.0, kd: 3.208823695287999, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 7.603037437120053, ki: 0.5241078953120837, kd: 3.860304829512211, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
