"""Slots of the flat float64 vectors the compiled step works on (parameters, state, trace, metrics).

Numba treats these module constants as compile-time integers, so ``S[S_SOC]`` costs nothing.
Vectors of four (one per motor, order of :mod:`racemj.conventions`) occupy four consecutive slots.
"""

from __future__ import annotations

# ---- exit status (also :class:`racemj.sim.runner.ExitStatus`) ------------------------------------------------
RUNNING, COMPLETED, TIMEOUT, CRASH_GROUND, CRASH_POLE, CRASH_TILT, CRASH_RATE, NUMERICAL = range(8)

# ---- command modes ----------------------------------------------------------------------------------------------
MODE_THROTTLE = 0  # cmd[0:4] throttles in [0, 1], open loop
MODE_RATE = 1      # cmd = [p, q, r (rad/s), collective thrust (N)]       ("acro")
MODE_ATTITUDE = 2  # cmd = [roll, pitch, yaw (rad), collective thrust (N)] ("angle")
MODE_VELOCITY = 3  # cmd = [vx, vy (m/s, W), z (m), yaw (rad)]
MODE_POSITION = 4  # cmd = [x, y, z (m, W), yaw (rad)]
MODE_PILOT = 5     # the FPV pilot flies the track
CMD_SIZE = 4

# ---- parameters P -----------------------------------------------------------------------------------------------
(P_DT, P_MASS, P_KE, P_R, P_L, P_I0, P_KT, P_KQ, P_BEM, P_RHO, P_AREA, P_IDLE, P_CELLS, P_CAPACITY, P_RINT,
 P_CDA_X, P_CDA_Y, P_CDA_Z, P_FRAME_BODY, P_ROTOR_BODY, P_N_RATE, P_N_ATT, P_N_POS, P_N_ALT, P_MAX_TILT,
 P_TILT_CRASH, P_RATE_CRASH, P_GROUND_Z, P_DRONE_RADIUS, P_TRACE_EVERY, P_TIMEOUT_STEPS, P_PASSES,
 P_V_HOVER_INFLOW, P_SPEED_LIMIT, P_T_MIN, P_COM_X, P_COM_Y, P_COM_Z) = range(38)
P_SIZE = 38

# P_COM_X..Z: centre of mass in the frame body's axes (m); the x–y position loops act on its position.

# P_PASSES: waypoint passes that complete a pilot run (laps × waypoints + 1: the start gate twice).

# ---- state S ----------------------------------------------------------------------------------------------------
S_STEP = 0        # physics steps since reset
S_SOC = 1         # battery state of charge, 0..1
S_CHARGE = 2      # charge drawn, C
S_ENERGY = 3      # energy drawn at the battery terminals, J
S_VBATT = 4       # battery terminal voltage, V
S_ITOTAL = 5      # battery current, A
S_CURRENT = 6     # motor currents (4), A, end of the last step
S_CURRENT_MEAN = 10  # motor currents (4), A, mean over the last step
S_THROTTLE = 14   # throttles (4), 0..1
S_VMOTOR = 18     # commanded motor voltages (4), V
S_THRUST = 22     # rotor thrusts (4), N
S_TCMD = 26       # thrust commands from the mixer (4), N
S_TORQUE = 30     # motor shaft torques (4), N·m
S_ATT_REF = 34    # roll, pitch, yaw references (3), rad
S_RATE_REF = 37   # p, q, r references (3), rad/s
S_COLLECTIVE = 40  # collective thrust command, N
S_TAU = 41        # body torque command (3), N·m (S_COLLECTIVE..S_TAU+2 is the mixer's wrench: keep contiguous)
S_ACC_DES = 44    # desired acceleration (3), m/s², W
S_TARGET = 47     # pilot's target waypoint index
S_PASSED = 48     # waypoints passed so far
S_PREV = 49       # position at the previous pilot tick (3), m
S_MAX_SPEED = 52
S_SPEED_SUM = 53  # Σ speed over steps, for the mean
S_MAX_TILT = 54
S_MAX_RATE = 55
S_MIN_VBATT = 56
S_PEAK_CURRENT = 57
S_SAT_STEPS = 58  # steps with mixer saturation
S_VRS_STEPS = 59  # rotor-steps in the vortex-ring region
S_MISSES = 60     # gate planes crossed outside the opening
S_STATUS = 61
S_TRACE_ROWS = 62  # rows written into the trace buffer since it was last emptied
S_SATURATED = 63  # 1 while the mixer saturates
S_SIZE = 64

# ---- trace columns ---------------------------------------------------------------------------------------------
TRACE_COLUMNS = (
    ["t", "x", "y", "z", "vx", "vy", "vz", "qw", "qx", "qy", "qz", "roll", "pitch", "yaw", "p", "q", "r",
     "roll_ref", "pitch_ref", "yaw_ref", "p_ref", "q_ref", "r_ref"]
    + [f"thrust{j}" for j in range(1, 5)] + [f"thrust_cmd{j}" for j in range(1, 5)]
    + [f"throttle{j}" for j in range(1, 5)] + [f"voltage{j}" for j in range(1, 5)]
    + [f"current{j}" for j in range(1, 5)] + [f"omega{j}" for j in range(1, 5)]
    + ["vbatt", "ibatt", "target", "speed", "speed_cmd", "collective", "saturated"]
)
T_COL = {name: i for i, name in enumerate(TRACE_COLUMNS)}
T_SIZE = len(TRACE_COLUMNS)
(T_T, T_X, T_Y, T_Z, T_VX, T_VY, T_VZ, T_QW, T_QX, T_QY, T_QZ, T_ROLL, T_PITCH, T_YAW, T_P, T_Q, T_R,
 T_ROLL_REF, T_PITCH_REF, T_YAW_REF, T_P_REF, T_Q_REF, T_R_REF) = range(23)
T_THRUST = T_COL["thrust1"]
T_TCMD = T_COL["thrust_cmd1"]
T_THROTTLE = T_COL["throttle1"]
T_VOLTAGE = T_COL["voltage1"]
T_CURRENT = T_COL["current1"]
T_OMEGA = T_COL["omega1"]
T_VBATT = T_COL["vbatt"]
T_IBATT = T_COL["ibatt"]
T_TARGET = T_COL["target"]
T_SPEED = T_COL["speed"]
T_SPEED_CMD = T_COL["speed_cmd"]
T_COLLECTIVE = T_COL["collective"]
T_SATURATED = T_COL["saturated"]

# ---- per-segment metrics (row = segment ending at waypoint k, i.e. leg k-1 → k) -----------------------------------
SEG_EFFORT_MIN = 0  # min over the segment and motors of commanded voltage − hover voltage, V
SEG_EFFORT_MAX = 1
SEG_THRUST_MAX = 2  # per motor (4): max of thrust − hover thrust, N
SEG_THRUST_MIN = 6  # per motor (4): min of thrust − hover thrust, N
SEG_SIZE = 10
