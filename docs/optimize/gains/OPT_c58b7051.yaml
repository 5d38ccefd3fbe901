# Gains racemj optimize flew OPT_c58b7051 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.230975093611774, ki: 0.4501752885277941, kd: 0.004410111718129711, n: 500.0, out_min: -0.3196236437155694,
  out_max: 0.3196236437155694, i_limit: 0.06392472874311388, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.35487817478077593, ki: 0.6916649852848423, kd: 0.0067758491733301085, n: 500.0, out_min: -0.37267187487081677,
  out_max: 0.37267187487081677, i_limit: 0.07453437497416336, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.11586712337319179, ki: 0.5254081630612889, kd: 0.0, n: 500.0, out_min: -0.04676293094555304, out_max: 0.04676293094555304,
  i_limit: 0.009352586189110609, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 12.849297457323436, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 12.849297457323436, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 27.580201223855568, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 6.882851216914215, ki: 0.0, kd: 3.4105745200163895, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 6.882851216914215, ki: 0.0, kd: 3.4105745200163895, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 8.58915624997218, ki: 0.629311638424846, kd: 4.103016725525923, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
