# Gains racemj optimize flew OPT_f28e822b with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.22541585080284005, ki: 0.4337347019739821, kd: 0.004359590243835168, n: 500.0, out_min: -0.3024242078098011,
  out_max: 0.3024242078098011, i_limit: 0.060484841561960226, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.2690905084677526, ki: 0.5177714480973735, kd: 0.005204267362949255, n: 500.0, out_min: -0.30242420780980117,
  out_max: 0.30242420780980117, i_limit: 0.06048484156196024, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.08621059643779162, ki: 0.3859405929680236, kd: 0.0, n: 500.0, out_min: -0.0406786810907468, out_max: 0.0406786810907468,
  i_limit: 0.00813573621814936, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 12.685354314359829, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 12.685354314359829, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 27.22830767580555, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 6.70833619667468, ki: 0.0, kd: 3.367059276635951, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 6.70833619667468, ki: 0.0, kd: 3.367059276635951, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 8.371377784396625, ki: 0.6055296599774042, kd: 4.050666668268, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
