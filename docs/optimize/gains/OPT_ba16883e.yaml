# Gains racemj optimize flew OPT_ba16883e with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.15565592880772636, ki: 0.22556866870511436, kd: 0.0033976013702253704, n: 500.0, out_min: -0.2892295492624917,
  out_max: 0.2892295492624917, i_limit: 0.05784590985249835, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.18884203241283373, ki: 0.2736602850479831, kd: 0.004121975648447899, n: 500.0, out_min: -0.2892295492624917,
  out_max: 0.2892295492624917, i_limit: 0.05784590985249835, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.06018917830552673, ki: 0.20293250429418472, kd: 0.0, n: 500.0, out_min: -0.3, out_max: 0.3, i_limit: 0.1,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 9.553796630854675, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 9.553796630854675, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 20.50661792256871, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 3.8050607976637183, ki: 0.0, kd: 2.5358534555552863, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 3.8050607976637183, ki: 0.0, kd: 2.5358534555552863, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 4.748360919303713, ki: 0.2586756753214466, kd: 3.050702771794603, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
