# Gains racemj optimize flew OPT_03a06b01 with (scaled-slow: racemj.analysis.fastgains)
rate_hz: 1000.0
att_hz: 500.0
pos_hz: 100.0
alt_hz: 100.0
max_tilt_deg: 60.0
rate_roll: {kp: 0.25388053086497364, ki: 0.4891475683640997, kd: 0.004903654191141945, n: 500.0, out_min: -0.3570988076274394,
  out_max: 0.3570988076274394, i_limit: 0.07141976152548789, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_pitch: {kp: 0.37984501509452584, ki: 0.7318413304702359, kd: 0.007336634258273575, n: 500.0, out_min: -0.4153660736946598,
  out_max: 0.4153660736946598, i_limit: 0.08307321473893196, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
rate_yaw: {kp: 0.12045141610814773, ki: 0.5399362708148895, kd: 0.0, n: 500.0, out_min: -0.044176630077332635, out_max: 0.044176630077332635,
  i_limit: 0.008835326015466527, d_on_measurement: true, anti_windup: clamp, kb: 0.0}
att_roll: {kp: 12.702037319207369, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_pitch: {kp: 12.702037319207369, ki: 0.0, kd: 0.0, n: 100.0, out_min: -12.0, out_max: 12.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
att_yaw: {kp: 27.26411668655045, ki: 0.0, kd: 0.0, n: 100.0, out_min: -6.0, out_max: 6.0, i_limit: 1.0, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_x: {kp: 6.725992589163423, ki: 0.0, kd: 3.371487427781125, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
pos_y: {kp: 6.725992589163423, ki: 0.0, kd: 3.371487427781125, n: 60.0, out_min: -20.0, out_max: 20.0, i_limit: 0.5, d_on_measurement: true,
  anti_windup: clamp, kb: 0.0}
alt: {kp: 8.393411315140973, ki: 0.6079218704192068, kd: 4.05599385819016, n: 40.0, out_min: -15.0, out_max: 15.0, i_limit: 3.0,
  d_on_measurement: true, anti_windup: clamp, kb: 0.0}
