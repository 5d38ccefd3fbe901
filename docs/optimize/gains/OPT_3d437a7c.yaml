# Gains racemj optimize flew OPT_3d437a7c with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.1482017306379827, ki: 0.21938085505410904, kd: 0.003166851438677704, n: 500.0, out_min: -0.26892139355334155,
  out_max: 0.26892139355334155, i_limit: 0.053784278710668314, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.20616942925765716, ki: 0.3051895917939473, kd: 0.004405535285217773, n: 500.0, out_min: -0.2920756268634326,
  out_max: 0.2920756268634326, i_limit: 0.05841512537268652, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.06070878639673809, ki: 0.20908221489254306, kd: 0.0, n: 500.0, out_min: -0.3, out_max: 0.3, i_limit: 0.1,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 9.759067747497786, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 9.759067747497786, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 20.947219342316824, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 3.9703270394722634, ki: 0.0, kd: 2.5903383363391215, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 3.9703270394722634, ki: 0.0, kd: 2.5903383363391215, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 4.954597772172324, ki: 0.2757100602952987, kd: 3.1162496102619492, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
