# Gains racemj optimize flew OPT_4ba2a3cb with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.16812959412814404, ki: 0.2523517169282875, kd: 0.0035432510968267297, n: 500.0, out_min: -0.29957268408829335,
  out_max: 0.29957268408829335, i_limit: 0.059914536817658674, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.22315205360334084, ki: 0.33493689290629075, kd: 0.0047028232167534755, n: 500.0, out_min: -0.3198369736002066,
  out_max: 0.3198369736002066, i_limit: 0.06396739472004132, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.07219083733746219, ki: 0.25209502190976724, kd: 0.0, n: 500.0, out_min: -0.3, out_max: 0.3, i_limit: 0.1,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 9.8952092512488, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 9.8952092512488, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 21.23943843685037, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 4.081873869147279, ki: 0.0, kd: 2.626474222005406, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 4.081873869147279, ki: 0.0, kd: 2.626474222005406, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 5.093797809928956, ki: 0.2874104549874507, kd: 3.159722093390612, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
