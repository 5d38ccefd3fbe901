# Gains racemj optimize flew OPT_d566ceba with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.20135044497205382, ki: 0.37289159496450175, kd: 0.00404597814269089, n: 500.0, out_min: -0.2886548862093799,
  out_max: 0.2886548862093799, i_limit: 0.05773097724187598, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.243500086777315, ki: 0.4509507577447368, kd: 0.004892941900282815, n: 500.0, out_min: -0.2886548862093799,
  out_max: 0.2886548862093799, i_limit: 0.05773097724187598, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.07733557183855665, ki: 0.3332187210329828, kd: 0.0, n: 500.0, out_min: -0.3, out_max: 0.3, i_limit: 0.1,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 12.209359566302583, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 12.209359566302583, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 26.2066151687623, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 6.214345334057123, ki: 0.0, kd: 3.2407165279543566, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 6.214345334057123, ki: 0.0, kd: 3.2407165279543566, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 7.754923269928277, ki: 0.5398912218949047, kd: 3.8986728009746363, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
