# Gains racemj optimize flew OPT_675211eb with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.17106484002866354, ki: 0.3218632824900338, kd: 0.003383381843387344, n: 500.0, out_min: -0.26372794802392285,
  out_max: 0.26372794802392285, i_limit: 0.05274558960478457, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.3209515909850351, ki: 0.603879397879382, kd: 0.0063478958350710515, n: 500.0, out_min: -0.34556647347611447,
  out_max: 0.34556647347611447, i_limit: 0.0691132946952229, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.12441834783404447, ki: 0.5446471077859976, kd: 0.0, n: 500.0, out_min: -0.3, out_max: 0.3, i_limit: 0.1,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 12.40433720297149, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 12.40433720297149, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 26.625122287251905, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 6.414410400949672, ki: 0.0, kd: 3.292469221967754, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 6.414410400949672, ki: 0.0, kd: 3.292469221967754, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 8.00458581028341, ki: 0.5661718932789956, kd: 3.960932742190339, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
