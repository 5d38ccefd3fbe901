# Gains racemj optimize flew OPT_7265c70b with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.2169571945890795, ki: 0.41846252697849784, kd: 0.004185934987350007, n: 500.0, out_min: -0.29073669740715496,
  out_max: 0.29073669740715496, i_limit: 0.058147339481431, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.2606977971061635, ki: 0.5028284918663123, kd: 0.0050298586875564795, n: 500.0, out_min: -0.290736697407155,
  out_max: 0.290736697407155, i_limit: 0.058147339481431005, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.11170579876749795, ki: 0.501277632606654, kd: 0.0, n: 500.0, out_min: -0.3, out_max: 0.3, i_limit: 0.1, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_roll: {kp: 12.715850112433037, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 12.715850112433037, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 27.293764970271233, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 6.740628864751604, ki: 0.0, kd: 3.3751537418953546, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 6.740628864751604, ki: 0.0, kd: 3.3751537418953546, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 8.411676021725885, ki: 0.6099072764433651, kd: 4.060404536814371, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
