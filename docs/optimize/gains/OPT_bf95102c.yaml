# Gains racemj optimize flew OPT_bf95102c with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.2837818942941579, ki: 0.5813266759357846, kd: 0.005155253831386277, n: 500.0, out_min: -0.3330592024046523,
  out_max: 0.3330592024046523, i_limit: 0.06661184048093047, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.33017209928089775, ki: 0.6763569234714757, kd: 0.005997990055244124, n: 500.0, out_min: -0.3330592024046523,
  out_max: 0.3330592024046523, i_limit: 0.06661184048093047, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.13602302214892575, ki: 0.6482881451164922, kd: 0.0, n: 500.0, out_min: -0.04680006335494768, out_max: 0.04680006335494768,
  i_limit: 0.009360012670989536, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 13.505120146414, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 13.505120146414, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 28.987882989521193, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 7.603376917975166, ki: 0.0, kd: 3.584648796099561, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 7.603376917975166, ki: 0.0, kd: 3.584648796099561, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 9.488305110450938, ki: 0.730672851304134, kd: 4.31243295791179, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
