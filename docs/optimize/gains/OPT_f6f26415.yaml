# Gains racemj optimize flew OPT_f6f26415 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.14678171984921765, ki: 0.2133771592842209, kd: 0.0031938600349235373, n: 500.0, out_min: -0.28003385471602227,
  out_max: 0.28003385471602227, i_limit: 0.056006770943204456, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.22127566868220966, ki: 0.32166930357968554, kd: 0.0048147924389431935, n: 500.0, out_min: -0.3215751468427461,
  out_max: 0.3215751468427461, i_limit: 0.06431502936854921, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.05694001647839407, ki: 0.1925810883511108, kd: 0.0, n: 500.0, out_min: -0.3, out_max: 0.3, i_limit: 0.1,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 9.58382423346711, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 9.58382423346711, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 20.571070265202348, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 3.829017013759543, ki: 0.0, kd: 2.543823648222028, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 3.829017013759543, ki: 0.0, kd: 2.543823648222028, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 4.7782560422288585, ki: 0.2611224038573619, kd: 3.060291136929387, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
