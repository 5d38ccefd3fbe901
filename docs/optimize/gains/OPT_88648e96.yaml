# Gains racemj optimize flew OPT_88648e96 with (scaled: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.3147461265305097, ki: 0.6664519646151633, kd: 0.003897883796356275, n: 500.0, out_min: -0.39794969750765097,
  out_max: 0.39794969750765097, i_limit: 0.0795899395015302, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.4519495813137202, ki: 0.9569702721800851, kd: 0.005597040920540095, n: 500.0, out_min: -0.44979999508620827,
  out_max: 0.44979999508620827, i_limit: 0.08995999901724167, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.1287597921175234, ki: 0.6343206013484647, kd: 0.0, n: 500.0, out_min: -0.053738190628635184, out_max: 0.053738190628635184,
  i_limit: 0.010747638125727037, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 13.959547527036298, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 13.959547527036298, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 29.963282511621077, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 8.123670483618943, ki: 0.0, kd: 3.7052669427877953, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 8.123670483618943, ki: 0.0, kd: 3.7052669427877953, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 10.137582944640865, ki: 0.8069407350096531, kd: 4.457539968580886, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
