# Gains racemj optimize flew OPT_b142b4ae with (scaled: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.3322384836572613, ki: 0.7034907548979202, kd: 0.0041164054354258595, n: 500.0, out_min: -0.4222567680161702,
  out_max: 0.4222567680161702, i_limit: 0.08445135360323404, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.42542947825707345, ki: 0.9008158883955222, kd: 0.005271033618412466, n: 500.0, out_min: -0.44548426187823176,
  out_max: 0.44548426187823176, i_limit: 0.08909685237564635, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.1269919720633614, ki: 0.6256116351301255, kd: 0.0, n: 500.0, out_min: -0.05122258371454445, out_max: 0.05122258371454445,
  i_limit: 0.01024451674290889, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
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
