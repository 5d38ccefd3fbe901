# The seed paper's published controller gains, transcribed as a REFERENCE ONLY — not racemj's defaults.
#
# Source: seed/racing-drone-cosimulation-paper.txt, Tables 9 (attitude), 10 (rate), 11 (position)
# "controller default values", columns "P%  I%  D(N)%", and Table 4 (x–y position compensators).
# Units: the paper's controllers ("voltage regulators") output a normalised motor-voltage signal
# (nominal voltage × normalised input, paper eq. 4 and the text after Table 4), so these gains map
# angle / rate / position errors to normalised volts, and the table headers mark them as percent.
# They cannot be used in racemj's cascade, whose loops output body torque (N·m), body rates (rad/s)
# and accelerations (m/s²); see racemj.control.gains.DEFAULT_GAINS.
# The paper: Simulink PID, parallel form u = P e + I ∫e + D N s/(s+N) e, sample time 0.01 s, gains
# assessed with Forward Euler. Rows keep the paper's axis labels (pitch, roll, yaw), including for
# the position controller (Table 11), whose axes the paper names the same way.
# Each entry: p, i, d as printed; n is the derivative filter coefficient printed in parentheses.

sample_time_s: 0.01
units: normalised voltage (percent, as printed)

attitude:        # Table 9
  pitch: {p: 13.77, i: 5.23, d: 0.71, n: 17.37}
  roll:  {p: 19.2,  i: 6.0,  d: 3.3,  n: 124.6}
  yaw:   {p: 3.66,  i: 2.69, d: 0.0,  n: 6.68}

rate:            # Table 10
  pitch: {p: 1.1,  i: 0.95, d: 0.42, n: 170.39}
  roll:  {p: 1.1,  i: 0.96, d: 0.43, n: 170.39}
  yaw:   {p: 0.27, i: 0.28, d: 0.21, n: 180.67}

position:        # Table 11
  pitch: {p: 1.6, i: 2.03, d: 0.2, n: 22.53}
  roll:  {p: 2.0, i: 4.5,  d: 7.5, n: 84.45}
  yaw:   {p: 2.7, i: 12.5, d: 1.0, n: 12.82}

# Table 4: the three candidate x–y position compensators, C(s) = K (s² + 0.04819 s + 0.03879) / (s (s + 100)),
# K = 2.0583, 0.45268, 0.79706. In parallel form with N = 100 this is
# kp = (0.04819 K − ki)/N, ki = 0.03879 K/N, kd = (K − kp)/N  (nearly a pure filtered derivative):
#   K = 2.0583  → kp 9.839e-4, ki 7.984e-4, kd 2.0573e-2
#   K = 0.45268 → kp 2.164e-4, ki 1.756e-4, kd 4.5246e-3
#   K = 0.79706 → kp 3.810e-4, ki 3.092e-4, kd 7.9668e-3
position_compensator:
  numerator: [1.0, 0.04819, 0.03879]   # times K
  denominator: [1.0, 100.0, 0.0]
  k: [2.0583, 0.45268, 0.79706]
