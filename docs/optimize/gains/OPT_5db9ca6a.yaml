# Gains racemj optimize flew OPT_5db9ca6a with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.13585278100624693, ki: 0.16340991307047836, kd: 0.00357255178217417, n: 500.0, out_min: -0.2952461773111387,
  out_max: 0.2952461773111387, i_limit: 0.05904923546222775, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.1634649208709126, ki: 0.1966230526290085, kd: 0.004298674565620302, n: 500.0, out_min: -0.2952461773111386,
  out_max: 0.2952461773111386, i_limit: 0.05904923546222773, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.07212201147628028, ki: 0.2018356082217105, kd: 0.0, n: 500.0, out_min: -0.04768512795955125, out_max: 0.04768512795955125,
  i_limit: 0.009537025591910251, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 7.929991996734433, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 7.929991996734433, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 17.021224366538892, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 2.6215317004551077, ki: 0.0, kd: 2.1048488244453885, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 2.6215317004551077, ki: 0.0, kd: 2.1048488244453885, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 3.2714270118363986, ki: 0.14792645906036608, kd: 2.5321921220948735, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
