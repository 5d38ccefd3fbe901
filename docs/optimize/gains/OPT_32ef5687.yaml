# Gains racemj optimize flew OPT_32ef5687 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.20031000102988902, ki: 0.4114472428330856, kd: 0.0036290424578436283, n: 500.0, out_min: -0.2830999493491574,
  out_max: 0.2830999493491574, i_limit: 0.05661998986983148, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.374405760583495, ki: 0.7690490594621746, kd: 0.006783158078143076, n: 500.0, out_min: -0.37432501962012316,
  out_max: 0.37432501962012316, i_limit: 0.07486500392402463, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.1022626108366463, ki: 0.48870692255130216, kd: 0.0, n: 500.0, out_min: -0.045135013818944365, out_max: 0.045135013818944365,
  i_limit: 0.009027002763788873, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 13.541737982714013, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 13.541737982714013, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 29.06648085036851, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 7.644664468439548, ki: 0.0, kd: 3.5943682270550465, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 7.644664468439548, ki: 0.0, kd: 3.5943682270550465, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 9.53982812190958, ki: 0.7366324287532449, kd: 4.324125705728589, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
