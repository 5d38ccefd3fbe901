# Gains racemj optimize flew OPT_8a345b47 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.21539581445789244, ki: 0.437163543038864, kd: 0.003949403638735603, n: 500.0, out_min: -0.30218164926548574,
  out_max: 0.30218164926548574, i_limit: 0.06043632985309715, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.311339587543306, ki: 0.631889331374624, kd: 0.005708586784848363, n: 500.0, out_min: -0.3373127687007204,
  out_max: 0.3373127687007204, i_limit: 0.06746255374014408, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.1119173868094438, ki: 0.5284748566381927, kd: 0.0, n: 500.0, out_min: -0.047789908380045334, out_max: 0.047789908380045334,
  i_limit: 0.009557981676009068, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 13.380414289124154, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 13.380414289124154, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 28.720209784097253, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 7.463606539280927, ki: 0.0, kd: 3.551548261165089, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 7.463606539280927, ki: 0.0, kd: 3.551548261165089, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 9.313884716360128, ki: 0.7106181502492884, kd: 4.2726120867761725, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
