# Gains racemj optimize flew OPT_e0851ce0 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.2436218620502766, ki: 0.44686445873663716, kd: 0.004942624769753424, n: 500.0, out_min: -0.3198680454189778,
  out_max: 0.3198680454189778, i_limit: 0.06397360908379555, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.28553222386834326, ki: 0.5237387219561752, kd: 0.005792906393446765, n: 500.0, out_min: -0.3198680454189778,
  out_max: 0.3198680454189778, i_limit: 0.06397360908379555, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.10416174670127709, ki: 0.44451651573899026, kd: 0.0, n: 500.0, out_min: -0.042765970720964754, out_max: 0.042765970720964754,
  i_limit: 0.008553194144192951, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 12.092676627325691, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 12.092676627325691, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 25.95616264814302, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 6.096133858466245, ki: 0.0, kd: 3.209745507171551, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 6.096133858466245, ki: 0.0, kd: 3.209745507171551, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 7.60740637578204, ki: 0.5245597129272767, kd: 3.8614137950409813, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
