"""The compiled hot path: one physics step and the loop that runs many of them without Python.

Per step (``dt`` = 1 ms by default)::

    controller ticks (rate 1 kHz, attitude 500 Hz, position/altitude/pilot 100 Hz) → thrust commands
    → throttle (steady motor model inverted at the present battery voltage)
    → ESC duty → motor voltage → exact motor current over the step → shaft torque on each hinge
    → thrust (momentum/blade-element inflow) at each rotor, drag torque on each rotor, body drag
    → ``mj_step`` (MuJoCo integrates the rigid body and the spinning rotors)
    → battery, metrics, trace, exit checks.

``mj_step`` is called through ctypes from numba (:func:`racemj.sim.mjlib.mj_step_ptr`), so a whole
chunk of steps runs in machine code; Python sees the simulation only between chunks (observers).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ..control.allocation import mix
from ..control.attitude import attitude_error_rates, quat_to_rpy, thrust_vector_to_attitude
from ..control.gains import ALT, ATT_ROLL, POS_X, POS_Y, RATE_PITCH, RATE_ROLL, RATE_YAW
from ..control.pid import pid_reset, pid_step
from ..guidance.params import P_VELOCITY_GAIN
from ..guidance.pilot import EVENT_GATE, EVENT_MISS, EVENT_REACHED, OUT_SPEED, OUT_VX, OUT_VY, OUT_Z_REF, \
    OUT_PSI_REF, pilot_update
from ..physics.battery import battery_ocv, soc_after
from ..physics.esc import esc_duty, throttle_for_voltage
from ..physics.motor import motor_current_step, motor_torque
from ..physics.propeller import in_vortex_ring, rotor_thrust
from .layout import *  # noqa: F403 - the slot constants are the vocabulary of this module
from .mjlib import mj_step_c


@njit(cache=True)
def steady_speed(v_motor: float, P: np.ndarray) -> float:
    """Static steady rotor speed at motor voltage ``v_motor`` (V), rad/s.

    Solves ``K_t((V − K_e Ω)/R − i₀) = k_Q Ω²`` (eq 4 at rest with the aerodynamic load) for Ω > 0.
    """
    a = P[P_KQ]
    b = P[P_KE] * P[P_KE] / P[P_R]
    c = P[P_KE] * (v_motor / P[P_R] - P[P_I0])
    if c <= 0.0:
        return 0.0
    return 2.0 * c / (b + math.sqrt(b * b + 4.0 * a * c))


@njit(cache=True)
def steady_voltage(thrust: float, P: np.ndarray) -> float:
    """Motor voltage (V) that holds static thrust ``thrust`` (N) in steady state (inverse of the above)."""
    omega = math.sqrt(max(thrust, 0.0) / P[P_KT])
    current = P[P_KQ] * omega * omega / P[P_KE] + P[P_I0]
    return P[P_KE] * omega + P[P_R] * current


@njit(cache=True)
def _rotmat(qpos):
    """Entries r00 … r22 of the body → world rotation of the quaternion ``qpos[3:7]`` (w, x, y, z),
    normalised here; nine scalars rather than a (3, 3) array, so nothing is allocated per step."""
    n = math.sqrt(qpos[3] * qpos[3] + qpos[4] * qpos[4] + qpos[5] * qpos[5] + qpos[6] * qpos[6])
    w = qpos[3] / n
    x = qpos[4] / n
    y = qpos[5] / n
    z = qpos[6] / n
    return (1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - w * z), 2.0 * (x * z + w * y),
            2.0 * (x * y + w * z), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - w * x),
            2.0 * (x * z - w * y), 2.0 * (y * z + w * x), 1.0 - 2.0 * (x * x + y * y))


@njit(cache=True)
def propulsion_step(P, spin, r_rotor_B, qpos, qvel, xfrc, ctrl, S, soc_tab, volt_tab) -> None:
    """Motors, battery, rotor aerodynamics and body drag for one step; writes ``ctrl`` and ``xfrc``.

    Reads the throttles from ``S[S_THROTTLE:+4]`` and the rotor speeds from the hinge velocities.
    """
    dt = P[P_DT]
    r00, r01, r02, r10, r11, r12, r20, r21, r22 = _rotmat(qpos)
    vbatt = S[S_VBATT]
    i_total = 0.0
    for j in range(4):
        duty = esc_duty(S[S_THROTTLE + j], P[P_IDLE])
        v = duty * vbatt
        omega = qvel[6 + j]
        i_end, i_mean = motor_current_step(S[S_CURRENT + j], v, omega, dt, P[P_KE], P[P_R], P[P_L])
        S[S_CURRENT + j] = i_end
        S[S_CURRENT_MEAN + j] = i_mean
        S[S_VMOTOR + j] = v
        tau = motor_torque(i_mean, omega, P[P_KE], P[P_I0])
        S[S_TORQUE + j] = tau
        ctrl[j] = tau
        i_total += duty * i_mean
    # battery: the terminal voltage for the next step follows the current drawn in this one
    soc = soc_after(S[S_SOC], i_total, dt, P[P_CAPACITY])
    S[S_SOC] = soc
    S[S_ITOTAL] = i_total
    S[S_CHARGE] += i_total * dt
    S[S_ENERGY] += vbatt * i_total * dt
    S[S_VBATT] = battery_ocv(soc, soc_tab, volt_tab, int(P[P_CELLS])) - P[P_RINT] * i_total

    # rotor aerodynamics: velocity of each hub relative to still air, v = v_origin + R (ω_B × r_B)
    wx = qvel[3]
    wy = qvel[4]
    wz = qvel[5]
    zx = r02
    zy = r12
    zz = r22
    body = int(P[P_ROTOR_BODY])
    for j in range(4):
        rx = r_rotor_B[j, 0]
        ry = r_rotor_B[j, 1]
        rz = r_rotor_B[j, 2]
        cx = wy * rz - wz * ry
        cy = wz * rx - wx * rz
        cz = wx * ry - wy * rx
        vx = qvel[0] + r00 * cx + r01 * cy + r02 * cz
        vy = qvel[1] + r10 * cx + r11 * cy + r12 * cz
        vz = qvel[2] + r20 * cx + r21 * cy + r22 * cz
        v_ax = vx * zx + vy * zy + vz * zz
        px = vx - v_ax * zx
        py = vy - v_ax * zy
        pz = vz - v_ax * zz
        v_in = math.sqrt(px * px + py * py + pz * pz)
        omega = qvel[6 + j]
        thrust, v_i = rotor_thrust(omega, v_ax, v_in, P[P_KT], P[P_BEM], P[P_RHO], P[P_AREA])
        if in_vortex_ring(v_ax, v_in, P[P_V_HOVER_INFLOW], 1.0):
            S[S_VRS_STEPS] += 1.0
        S[S_THRUST + j] = thrust
        q_drag = P[P_KQ] * omega * abs(omega)
        b = body + j
        xfrc[b, 0] = thrust * zx
        xfrc[b, 1] = thrust * zy
        xfrc[b, 2] = thrust * zz
        xfrc[b, 3] = -spin[j] * q_drag * zx
        xfrc[b, 4] = -spin[j] * q_drag * zy
        xfrc[b, 5] = -spin[j] * q_drag * zz

    # body drag F_B,i = −½ ρ CdA_i |v| v_B,i, applied at the frame's centre of mass
    vbx = r00 * qvel[0] + r10 * qvel[1] + r20 * qvel[2]
    vby = r01 * qvel[0] + r11 * qvel[1] + r21 * qvel[2]
    vbz = r02 * qvel[0] + r12 * qvel[1] + r22 * qvel[2]
    speed = math.sqrt(vbx * vbx + vby * vby + vbz * vbz)
    k = -0.5 * P[P_RHO] * speed
    fbx = k * P[P_CDA_X] * vbx
    fby = k * P[P_CDA_Y] * vby
    fbz = k * P[P_CDA_Z] * vbz
    f = int(P[P_FRAME_BODY])
    xfrc[f, 0] = r00 * fbx + r01 * fby + r02 * fbz
    xfrc[f, 1] = r10 * fbx + r11 * fby + r12 * fbz
    xfrc[f, 2] = r20 * fbx + r21 * fby + r22 * fbz


@njit(cache=True)
def thrust_effectiveness(P, S, qvel, j) -> float:
    """Thrust of rotor ``j`` in the last step over its static thrust ``k_T Ω²`` at the same speed, –.

    Axial inflow in fast forward flight costs thrust at a given speed (1 in hover); the
    thrust → throttle inversion divides by it so the commanded thrust is what the rotor delivers.
    """
    omega = qvel[6 + j]
    if omega < 100.0:
        return 1.0
    eff = S[S_THRUST + j] / (P[P_KT] * omega * omega)
    return min(max(eff, 0.2), 2.0)


@njit(cache=True)
def _thrusts_to_throttles(P, S, qvel) -> None:
    """Throttle per motor from its thrust command: rotor speed through the present inflow
    effectiveness, then the steady motor model at today's battery voltage."""
    vbatt = max(S[S_VBATT], 1e-3)
    for j in range(4):
        static = S[S_TCMD + j] / thrust_effectiveness(P, S, qvel, j)
        u = throttle_for_voltage(steady_voltage(static, P), vbatt, P[P_IDLE])
        S[S_THROTTLE + j] = min(max(u, 0.0), 1.0)


@njit(cache=True)
def _com_xy(qpos, P) -> tuple[float, float]:
    """World x, y of the centre of mass, m: frame origin + R(q)·com_B (first two rows of R)."""
    r00, r01, r02, r10, r11, r12, _, _, _ = _rotmat(qpos)
    cx = P[P_COM_X]
    cy = P[P_COM_Y]
    cz = P[P_COM_Z]
    return qpos[0] + r00 * cx + r01 * cy + r02 * cz, qpos[1] + r10 * cx + r11 * cy + r12 * cz


@njit(cache=True)
def controller_tick(k, P, S, C, mode, qpos, qvel, gains, pid, mixer, pilot_p, pilot_out, waypoints, gates,
                    v_turn, splits, seg, hover_v, hover_t) -> None:
    """The cascade at physics step ``k``: each loop runs when its divider divides ``k``."""
    dt = P[P_DT]
    if mode == MODE_THROTTLE:
        for j in range(4):
            S[S_THROTTLE + j] = min(max(C[j], 0.0), 1.0)
        return
    n_pos = int(P[P_N_POS])
    n_att = int(P[P_N_ATT])
    n_rate = int(P[P_N_RATE])
    x = qpos[0]
    y = qpos[1]
    z = qpos[2]
    if mode >= MODE_VELOCITY and k % n_pos == 0:
        dt_pos = n_pos * dt
        if mode == MODE_PILOT:
            target = int(S[S_TARGET])
            new_target = pilot_update(x, y, z, S[S_PREV], S[S_PREV + 1], S[S_PREV + 2], target, waypoints, gates,
                                      v_turn, pilot_p, dt_pos, pilot_out)
            event = int(pilot_out[6])
            if event == EVENT_MISS:
                S[S_MISSES] += 1.0
            if event == EVENT_REACHED or event == EVENT_GATE:
                passed = int(S[S_PASSED])
                if passed < splits.shape[0]:
                    splits[passed] = k * dt
                S[S_PASSED] = passed + 1
            S[S_TARGET] = new_target
            S[S_PREV] = x
            S[S_PREV + 1] = y
            S[S_PREV + 2] = z
            vx_cmd = pilot_out[OUT_VX]
            vy_cmd = pilot_out[OUT_VY]
            z_ref = pilot_out[OUT_Z_REF]
            yaw_ref = pilot_out[OUT_PSI_REF]
        else:
            z_ref = C[2]
            yaw_ref = C[3]
            vx_cmd = C[0]
            vy_cmd = C[1]
        if mode == MODE_POSITION:
            # the x–y loops act on the centre of mass (the frame origin sits h ≈ 25 mm below it, and a
            # tilt θ would move a measured origin back by h·θ: a right-half-plane zero at √(g/h)); the
            # estimator's lever-arm compensation, as flight stacks do for an offset IMU
            x_com, y_com = _com_xy(qpos, P)
            ax = pid_step(gains[POS_X], pid[POS_X], C[0], x_com, dt_pos)
            ay = pid_step(gains[POS_Y], pid[POS_Y], C[1], y_com, dt_pos)
        else:
            # velocity tracking: a = k_v (v_cmd − v), the pilot's (or the velocity mode's) gain
            ax = pilot_p[P_VELOCITY_GAIN] * (vx_cmd - qvel[0])
            ay = pilot_p[P_VELOCITY_GAIN] * (vy_cmd - qvel[1])
        S[S_ACC_DES] = ax
        S[S_ACC_DES + 1] = ay
        S[S_ATT_REF + 2] = yaw_ref
    if mode >= MODE_VELOCITY and k % int(P[P_N_ALT]) == 0:
        z_ref = pilot_out[OUT_Z_REF] if mode == MODE_PILOT else C[2]
        S[S_ACC_DES + 2] = pid_step(gains[ALT], pid[ALT], z_ref, z, int(P[P_N_ALT]) * dt)
    if k % n_att == 0:
        if mode >= MODE_VELOCITY:
            roll_ref, pitch_ref, f = thrust_vector_to_attitude(S[S_ACC_DES:S_ACC_DES + 3], S[S_ATT_REF + 2],
                                                               P[P_MAX_TILT])
            S[S_ATT_REF] = roll_ref
            S[S_ATT_REF + 1] = pitch_ref
            S[S_COLLECTIVE] = P[P_MASS] * f
        elif mode == MODE_ATTITUDE:
            S[S_ATT_REF] = C[0]
            S[S_ATT_REF + 1] = C[1]
            S[S_ATT_REF + 2] = C[2]
            S[S_COLLECTIVE] = C[3]
        if mode >= MODE_ATTITUDE:
            attitude_error_rates(qpos[3:7], S[S_ATT_REF], S[S_ATT_REF + 1], S[S_ATT_REF + 2],
                                 gains[ATT_ROLL:ATT_ROLL + 3], pid[ATT_ROLL:ATT_ROLL + 3], n_att * dt,
                                 S[S_RATE_REF:S_RATE_REF + 3])
    if k % n_rate == 0:
        if mode == MODE_RATE:
            S[S_RATE_REF] = C[0]
            S[S_RATE_REF + 1] = C[1]
            S[S_RATE_REF + 2] = C[2]
            S[S_COLLECTIVE] = C[3]
        dt_rate = n_rate * dt
        S[S_TAU] = pid_step(gains[RATE_ROLL], pid[RATE_ROLL], S[S_RATE_REF], qvel[3], dt_rate)
        S[S_TAU + 1] = pid_step(gains[RATE_PITCH], pid[RATE_PITCH], S[S_RATE_REF + 1], qvel[4], dt_rate)
        S[S_TAU + 2] = pid_step(gains[RATE_YAW], pid[RATE_YAW], S[S_RATE_REF + 2], qvel[5], dt_rate)
        wrench = S[S_COLLECTIVE:S_COLLECTIVE + 4]  # [T, τx, τy, τz]: contiguous slots, a view (no allocation)
        vbatt = max(S[S_VBATT], 1e-3)
        eff = 1.0
        for j in range(4):
            eff = min(eff, thrust_effectiveness(P, S, qvel, j))
        w_max = steady_speed(vbatt, P)
        t_max = P[P_KT] * eff * w_max * w_max
        w_min = steady_speed(P[P_IDLE] * vbatt, P)
        t_min = P[P_KT] * eff * w_min * w_min
        saturated = mix(wrench, mixer, t_min, t_max, S[S_TCMD:S_TCMD + 4])
        S[S_SATURATED] = 1.0 if saturated else 0.0
        _thrusts_to_throttles(P, S, qvel)


@njit(cache=True)
def _record_metrics(P, S, qpos, qvel, seg, hover_v, hover_t, mode) -> None:
    vx = qvel[0]
    vy = qvel[1]
    vz = qvel[2]
    speed = math.sqrt(vx * vx + vy * vy + vz * vz)
    S[S_MAX_SPEED] = max(S[S_MAX_SPEED], speed)
    S[S_SPEED_SUM] += speed
    qw = qpos[3]
    qx = qpos[4]
    qy = qpos[5]
    qz = qpos[6]
    cos_tilt = (qw * qw - qx * qx - qy * qy + qz * qz) / (qw * qw + qx * qx + qy * qy + qz * qz)
    tilt = math.acos(min(max(cos_tilt, -1.0), 1.0))
    S[S_MAX_TILT] = max(S[S_MAX_TILT], tilt)
    rate = math.sqrt(qvel[3] * qvel[3] + qvel[4] * qvel[4] + qvel[5] * qvel[5])
    S[S_MAX_RATE] = max(S[S_MAX_RATE], rate)
    S[S_MIN_VBATT] = min(S[S_MIN_VBATT], S[S_VBATT])
    for j in range(4):
        S[S_PEAK_CURRENT] = max(S[S_PEAK_CURRENT], S[S_CURRENT_MEAN + j])
    S[S_SAT_STEPS] += S[S_SATURATED]
    if mode == MODE_PILOT and S[S_PASSED] >= 1.0:  # legs are timed from the start gate (waypoint 1) on
        row = int(S[S_TARGET])  # the leg flown now ends at the target waypoint
        for j in range(4):
            effort = S[S_VMOTOR + j] - hover_v[j]
            seg[row, SEG_EFFORT_MIN] = min(seg[row, SEG_EFFORT_MIN], effort)
            seg[row, SEG_EFFORT_MAX] = max(seg[row, SEG_EFFORT_MAX], effort)
            dev = S[S_THRUST + j] - hover_t[j]
            seg[row, SEG_THRUST_MAX + j] = max(seg[row, SEG_THRUST_MAX + j], dev)
            seg[row, SEG_THRUST_MIN + j] = min(seg[row, SEG_THRUST_MIN + j], dev)
    return


@njit(cache=True)
def _write_trace(k, P, S, qpos, qvel, trace, pilot_out) -> None:
    row = int(S[S_TRACE_ROWS])
    if row >= trace.shape[0]:
        return
    t = trace[row]
    t[T_T] = k * P[P_DT]
    for i in range(3):
        t[T_X + i] = qpos[i]
        t[T_VX + i] = qvel[i]
        t[T_P + i] = qvel[3 + i]
        t[T_ROLL_REF + i] = S[S_ATT_REF + i]
        t[T_P_REF + i] = S[S_RATE_REF + i]
    for i in range(4):
        t[T_QW + i] = qpos[3 + i]
        t[T_THRUST + i] = S[S_THRUST + i]
        t[T_TCMD + i] = S[S_TCMD + i]
        t[T_THROTTLE + i] = S[S_THROTTLE + i]
        t[T_VOLTAGE + i] = S[S_VMOTOR + i]
        t[T_CURRENT + i] = S[S_CURRENT_MEAN + i]
        t[T_OMEGA + i] = qvel[6 + i]
    roll, pitch, yaw = quat_to_rpy(qpos[3:7])
    t[T_ROLL] = roll
    t[T_PITCH] = pitch
    t[T_YAW] = yaw
    t[T_VBATT] = S[S_VBATT]
    t[T_IBATT] = S[S_ITOTAL]
    t[T_TARGET] = S[S_TARGET]
    t[T_SPEED] = math.sqrt(qvel[0] ** 2 + qvel[1] ** 2 + qvel[2] ** 2)
    t[T_SPEED_CMD] = pilot_out[OUT_SPEED]
    t[T_COLLECTIVE] = S[S_COLLECTIVE]
    t[T_SATURATED] = S[S_SATURATED]
    S[S_TRACE_ROWS] = row + 1


@njit(cache=True)
def _check_exit(P, S, qpos, qvel, poles, mode) -> int:
    for i in range(qpos.shape[0]):
        if not math.isfinite(qpos[i]):
            return NUMERICAL
    for i in range(qvel.shape[0]):
        if not math.isfinite(qvel[i]):
            return NUMERICAL
    speed = math.sqrt(qvel[0] ** 2 + qvel[1] ** 2 + qvel[2] ** 2)
    if speed > P[P_SPEED_LIMIT]:
        return NUMERICAL
    if qpos[2] < P[P_GROUND_Z]:
        return CRASH_GROUND
    for i in range(poles.shape[0]):
        dx = qpos[0] - poles[i, 0]
        dy = qpos[1] - poles[i, 1]
        if qpos[2] < poles[i, 3] and dx * dx + dy * dy < (poles[i, 2] + P[P_DRONE_RADIUS]) ** 2:
            return CRASH_POLE
    qw = qpos[3]
    qx = qpos[4]
    qy = qpos[5]
    qz = qpos[6]
    cos_tilt = (qw * qw - qx * qx - qy * qy + qz * qz) / (qw * qw + qx * qx + qy * qy + qz * qz)
    if cos_tilt < math.cos(P[P_TILT_CRASH]):
        return CRASH_TILT
    if qvel[3] ** 2 + qvel[4] ** 2 + qvel[5] ** 2 > P[P_RATE_CRASH] ** 2:
        return CRASH_RATE
    if mode == MODE_PILOT and S[S_PASSED] >= P[P_PASSES]:
        return COMPLETED
    if S[S_STEP] >= P[P_TIMEOUT_STEPS]:
        return TIMEOUT
    return RUNNING


@njit(cache=True)
def run_steps(n_steps, m_ptr, d_ptr, qpos, qvel, ctrl, xfrc, P, S, C, mode, spin, r_rotor_B, mixer, soc_tab,
              volt_tab, gains, pid, pilot_p, pilot_out, waypoints, gates, v_turn, poles, splits, seg, hover_v,
              hover_t, trace, check_exit) -> int:
    """Run up to ``n_steps`` physics steps; returns the exit status (RUNNING if none occurred)."""
    trace_every = int(P[P_TRACE_EVERY])
    for _ in range(n_steps):
        k = int(S[S_STEP])
        controller_tick(k, P, S, C, mode, qpos, qvel, gains, pid, mixer, pilot_p, pilot_out, waypoints, gates,
                        v_turn, splits, seg, hover_v, hover_t)
        propulsion_step(P, spin, r_rotor_B, qpos, qvel, xfrc, ctrl, S, soc_tab, volt_tab)
        if trace_every > 0 and k % trace_every == 0:
            _write_trace(k, P, S, qpos, qvel, trace, pilot_out)
        mj_step_c(m_ptr, d_ptr)
        S[S_STEP] = k + 1
        _record_metrics(P, S, qpos, qvel, seg, hover_v, hover_t, mode)
        if check_exit:
            status = _check_exit(P, S, qpos, qvel, poles, mode)
            if status != RUNNING:
                S[S_STATUS] = status
                return status
    return RUNNING


@njit(cache=True)
def reset_pids(pid) -> None:
    """Zero every PID state row."""
    for i in range(pid.shape[0]):
        pid_reset(pid[i])
