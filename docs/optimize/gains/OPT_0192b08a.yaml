# Gains racemj optimize flew OPT_0192b08a with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.25423403210073703, ki: 0.496322993999267, kd: 0.004846228797779122, n: 500.0, out_min: -0.3275525821355384,
  out_max: 0.3275525821355384, i_limit: 0.06551051642710769, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.30099360382187196, ki: 0.5876083755942902, kd: 0.00573756337314782, n: 500.0, out_min: -0.3275525821355385,
  out_max: 0.3275525821355385, i_limit: 0.0655105164271077, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.12449875063841526, ki: 0.5654781065731307, kd: 0.0, n: 500.0, out_min: -0.04898390476318273, out_max: 0.04898390476318273,
  i_limit: 0.009796780952636546, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 12.87044591287603, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 12.87044591287603, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 27.625595041039077, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 6.905526614125327, ki: 0.0, kd: 3.4161879307016765, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 6.905526614125327, ki: 0.0, kd: 3.4161879307016765, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 8.61745303041076, ki: 0.6324240777542272, kd: 4.109769815890554, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
