# Gains racemj optimize flew OPT_d384f962 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.14479528377180992, ki: 0.19654902815460526, kd: 0.003374098812225804, n: 500.0, out_min: -0.2845290464011677,
  out_max: 0.2845290464011677, i_limit: 0.056905809280233546, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.19406666900546388, ki: 0.26343133696493737, kd: 0.0045222475506583905, n: 500.0, out_min: -0.30430162199061866,
  out_max: 0.30430162199061866, i_limit: 0.060860324398123736, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.06939714722004245, ki: 0.21916852936622572, kd: 0.0, n: 500.0, out_min: -0.04182009949920548, out_max: 0.04182009949920548,
  i_limit: 0.008364019899841096, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 8.949100135240371, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 8.949100135240371, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 19.208675285331577, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 3.338630456709908, ki: 0.0, kd: 2.375349547296091, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 3.338630456709908, ki: 0.0, kd: 2.375349547296091, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 4.1662993648806035, ki: 0.21260120288338336, kd: 2.8576120721969906, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
