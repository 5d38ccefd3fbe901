# Gains racemj optimize flew OPT_882a6d1b with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.2257052967062637, ki: 0.46904488692149227, kd: 0.004041755473150205, n: 500.0, out_min: -0.3102566177068367,
  out_max: 0.3102566177068367, i_limit: 0.062051323541367345, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.31940873748914506, ki: 0.6637727928569918, kd: 0.005719724046169991, n: 500.0, out_min: -0.34259608531862146,
  out_max: 0.34259608531862146, i_limit: 0.0685192170637243, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.12073057608379623, ki: 0.5837273192036834, kd: 0.0, n: 500.0, out_min: -0.04846351932456611, out_max: 0.04846351932456611,
  i_limit: 0.009692703864913221, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 13.7004722804699, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 13.7004722804699, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 29.407193942876116, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 7.824934166499151, ki: 0.0, kd: 3.636500892531661, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 7.824934166499151, ki: 0.0, kd: 3.636500892531661, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 9.764787888577821, ki: 0.7628413562325099, kd: 4.374812483022846, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
