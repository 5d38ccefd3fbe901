# Closed-loop requirements for the control design (racemj design), one block per loop group.
# Ranges are [min, max]; null means no bound on that side. Times in s, overshoot in % of the step,
# margins in dB / deg, the bandwidth separation as a ratio of closed-loop -3 dB bandwidths.
#
# position: the paper's Table 3 (x-y position loop): rise 0.12-0.35 s, settling 0.42-0.62 s,
#   overshoot 2-34 %, gain margin >= 14.5 dB (its phase-margin row is not meaningful: >= 30 deg).
# rate, attitude, altitude: our defaults. Racing quads run body-rate loops with closed-loop
#   bandwidths of ~100 rad/s; the attitude loop must be separation_min (3x) slower than the rate loop
#   and 3x faster than the position loop it serves, so Table 3's position rise time asks for an attitude
#   rise <~ 0.1 s and a rate rise <~ 0.04 s. The rotors follow a thrust command with a 30-45 ms time
#   constant at hover (racemj.analysis.linearize), so the rate loop gets there by feedback alone: its
#   derivative stays on the measurement (a derivative on the error would kick the output past the
#   torque limit on a 1 rad/s step, which the design's peak_effort check reports) and is kept light
#   (Kd ~ 0.2-0.3 Kp tau), which leaves the reference response well damped instead of overdamped.
#   Margins 6 dB / 45 deg are the classic robust-design floor; overshoot kept small so the inner
#   loops look like clean first-order lags to the outer loops.
# design_step: the reference step (rad/s, rad, m, m) for which the loop must stay linear: the peak of
#   the linear controller output for that step must lie within the loop's output limits (and, for x-y
#   position, within g*tan(max_tilt)); otherwise the response the margins promise is not what flies.
#   1 rad/s is a gentle stick input, 0.2 rad an 11 deg attitude change, 1 m the paper's position step.
separation_min: 3.0   # closed-loop bandwidth: inner >= separation_min x outer (rate/attitude, attitude/position)
loops:
  rate:
    design_step: 1.0
    rise_time_s: [0.005, 0.04]
    settling_time_s: [null, 0.15]
    overshoot_pct: [0.0, 20.0]
    gain_margin_db_min: 6.0
    phase_margin_deg_min: 45.0
  attitude:
    design_step: 0.2
    rise_time_s: [0.02, 0.12]
    settling_time_s: [null, 0.3]
    overshoot_pct: [0.0, 15.0]
    gain_margin_db_min: 6.0
    phase_margin_deg_min: 45.0
  position:
    design_step: 1.0
    rise_time_s: [0.12, 0.35]
    settling_time_s: [0.42, 0.62]
    overshoot_pct: [2.0, 34.0]
    gain_margin_db_min: 14.5
    phase_margin_deg_min: 30.0
  altitude:
    design_step: 1.0
    rise_time_s: [0.15, 0.8]
    settling_time_s: [null, 2.0]
    overshoot_pct: [0.0, 20.0]
    gain_margin_db_min: 6.0
    phase_margin_deg_min: 45.0
