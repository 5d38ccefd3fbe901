# Gains racemj optimize flew OPT_9b16ed71 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.2553476566798166, ki: 0.4948172790406717, kd: 0.004903654191141944, n: 500.0, out_min: -0.3564326736675204,
  out_max: 0.3564326736675204, i_limit: 0.07128653473350409, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.3820400649685195, ki: 0.7403241051445548, kd: 0.007336634258273574, n: 500.0, out_min: -0.41459124767570843,
  out_max: 0.41459124767570843, i_limit: 0.0829182495351417, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.12431232348734889, ki: 0.5604633975646798, kd: 0.0, n: 500.0, out_min: -0.044795339107221624, out_max: 0.044795339107221624,
  i_limit: 0.008959067821444325, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 12.775439902653279, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 12.775439902653279, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 27.421670671779054, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 6.803953585925321, ki: 0.0, kd: 3.3909705926495133, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 6.803953585925321, ki: 0.0, kd: 3.3909705926495133, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 8.490699366486025, ki: 0.6185220755340964, kd: 4.079432651523077, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
