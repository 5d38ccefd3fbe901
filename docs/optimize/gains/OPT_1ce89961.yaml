# Gains racemj optimize flew OPT_1ce89961 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.16894373060097004, ki: 0.23902224162848304, kd: 0.003777162853441425, n: 500.0, out_min: -0.30015249633047697,
  out_max: 0.30015249633047697, i_limit: 0.0600304992660954, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.27304606451810487, ki: 0.38630662515142844, kd: 0.00610463287691976, n: 500.0, out_min: -0.3654121128266312,
  out_max: 0.3654121128266312, i_limit: 0.07308242256532625, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.1147721172428054, ki: 0.3777919672965524, kd: 0.0, n: 500.0, out_min: -0.05132777288803988, out_max: 0.05132777288803988,
  i_limit: 0.010265554577607977, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 9.327368141517766, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 9.327368141517766, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 20.020603545559617, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 3.6268354514437133, ki: 0.0, kd: 2.475752797219439, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 3.6268354514437133, ki: 0.0, kd: 2.475752797219439, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 4.525952313023347, ki: 0.2407160062320306, kd: 2.9783999955556264, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
