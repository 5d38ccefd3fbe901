# Closed-loop requirements for the control design (racemj design), one block per loop group.
# Ranges are [min, max]; null means no bound on that side. Times in s, overshoot in % of the step,
# margins in dB / deg, the bandwidth separation as a ratio of closed-loop -3 dB bandwidths.
#
# position: the paper's Table 3 (x-y position loop): rise 0.12-0.35 s, settling 0.42-0.62 s,
#   overshoot 2-34 %, gain margin >= 14.5 dB (its phase-margin row is not meaningful: >= 30 deg).
# rate, attitude, altitude: our defaults. Racing quads run body-rate loops with closed-loop
#   bandwidths of tens of rad/s limited by the motor lag (tau ~ 40 ms here); the attitude loop must be
#   3x slower than the rate loop and 3x faster than the position loop it serves, so the Table 3 rise
#   time of the position loop fixes the attitude loop at rise <~ 0.1 s and the rate loop at <~ 0.03 s.
#   Margins 6 dB / 45 deg are the classic robust-design floor; overshoot kept small so the inner
#   loops look like clean first-order lags to the outer loops.
separation_min: 3.0   # closed-loop bandwidth: inner >= separation_min x outer (rate/attitude, attitude/position)
loops:
  rate:
    rise_time_s: [0.005, 0.04]
    settling_time_s: [null, 0.15]
    overshoot_pct: [0.0, 20.0]
    gain_margin_db_min: 6.0
    phase_margin_deg_min: 45.0
  attitude:
    rise_time_s: [0.02, 0.12]
    settling_time_s: [null, 0.3]
    overshoot_pct: [0.0, 15.0]
    gain_margin_db_min: 6.0
    phase_margin_deg_min: 45.0
  position:
    rise_time_s: [0.12, 0.35]
    settling_time_s: [0.42, 0.62]
    overshoot_pct: [2.0, 34.0]
    gain_margin_db_min: 14.5
    phase_margin_deg_min: 30.0
  altitude:
    rise_time_s: [0.15, 0.8]
    settling_time_s: [null, 2.0]
    overshoot_pct: [0.0, 20.0]
    gain_margin_db_min: 6.0
    phase_margin_deg_min: 45.0
