# Gains racemj optimize flew OPT_8e34c15d with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.1342182818516372, ki: 0.1835983637941887, kd: 0.0031036619260397824, n: 500.0, out_min: -0.2795104280342154,
  out_max: 0.2795104280342154, i_limit: 0.05590208560684308, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.20196726291145936, ki: 0.2762727886170029, kd: 0.004670288544578899, n: 500.0, out_min: -0.3198448044586971,
  out_max: 0.3198448044586971, i_limit: 0.06396896089173942, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.06862568486033845, ki: 0.21840567275702213, kd: 0.0, n: 500.0, out_min: -0.044852741238108215, out_max: 0.044852741238108215,
  i_limit: 0.008970548247621644, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 9.01820315818354, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 9.01820315818354, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 19.357000536908895, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 3.3903898957387457, ki: 0.0, kd: 2.393691484673512, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 3.3903898957387457, ki: 0.0, kd: 2.393691484673512, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 4.230890316394577, ki: 0.2175643124547491, kd: 2.8796779368765124, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
