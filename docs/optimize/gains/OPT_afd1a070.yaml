# Gains racemj optimize flew OPT_afd1a070 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.34722224790252826, ki: 0.7017247071367785, kd: 0.006393655911326183, n: 500.0, out_min: -0.4128576435544724,
  out_max: 0.4128576435544724, i_limit: 0.08257152871089449, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.4021408965637887, ki: 0.8127134841548597, kd: 0.007404912951381066, n: 500.0, out_min: -0.4128576435544723,
  out_max: 0.4128576435544723, i_limit: 0.08257152871089446, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.17448462167594916, ki: 0.8204204383467156, kd: 0.0, n: 500.0, out_min: -0.05528811977939466, out_max: 0.05528811977939466,
  i_limit: 0.011057623955878932, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 13.323615981795825, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 13.323615981795825, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 28.59829582339298, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 7.400376737457577, ki: 0.0, kd: 3.5364723505639497, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 7.400376737457577, ki: 0.0, kd: 3.5364723505639497, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 9.234979822094665, ki: 0.7016070348914565, kd: 4.254475343835658, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
