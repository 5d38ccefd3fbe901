"""Oracles for the compiled fast path: plain-Python references of the propulsion step and the cascade tick.

As MuJoCo's ``rollout_test.py`` checks ``rollout`` against a Python loop, these tests check the compiled
step against references written here from the closed forms (scipy root finders instead of the kernel's
closed forms and Newton iterations, numpy rotations instead of scalar entries), over many random states.
They also hold the battery-loop requirements: an implicit, non-ringing pack voltage for any internal
resistance from 0.01 to 0.3 Ω, and the ESC current limit.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from scipy.optimize import brentq

from racemj.control import cascade
from racemj.control.allocation import mix
from racemj.control.attitude import attitude_error_rates, thrust_vector_to_attitude
from racemj.control.gains import ALT, ATT_ROLL, POS_X, POS_Y, RATE_PITCH, RATE_ROLL, RATE_YAW
from racemj.control.pid import pid_step
from racemj.sim import kernel
from racemj.sim.simulator import Simulator
from racemj.sim.state import STATE, Mode
from racemj.vehicle import load_vehicle

RNG_SEED = 20261215


@pytest.fixture(scope="module")
def sim():
    return Simulator(load_vehicle("HS230"))  # an asymmetric frame: unequal arms, COM off the motor centroid


def _with(vehicle, r_int=None, i_limit=None):
    prop = vehicle.propulsion
    if r_int is not None:
        prop = replace(prop, battery=replace(prop.battery, internal_resistance=r_int))
    if i_limit is not None:
        prop = replace(prop, esc=replace(prop.esc, current_limit=i_limit))
    return replace(vehicle, propulsion=prop)


# ------------------------------------------------------------------ plain-Python propulsion reference
def _rot(q):
    w, x, y, z = np.asarray(q) / np.linalg.norm(q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def _ocv(p, soc, sim):
    return p["cells"] * float(np.interp(soc, sim.soc_tab, sim.volt_tab))


def _inflow_thrust(omega, va, vp, p):
    """Momentum ⇄ blade-element thrust by Brent's method on the docstring's brackets."""
    if omega <= 0:
        return 0.0
    rho, area, k_t, a2 = p["rho"], p["disc_area"], p["k_t"], p["bem_slope"]
    a1 = k_t + a2 * math.sqrt(k_t / (2 * rho * area))
    c0, c1, k = a1 * omega**2, a2 * omega, 2 * rho * area
    if va >= 0 and c1 * va >= c0:
        return 0.0
    f = lambda v: k * v * math.hypot(vp, va + v) + c1 * (va + v) - c0  # noqa: E731
    lo = max(0.0, -va)
    if va < 0 and k * lo * vp > c0:
        lo, hi = 0.0, lo
    else:
        hi = lo + math.sqrt(c0 / k)
    v = brentq(f, lo, hi, xtol=1e-15, rtol=1e-15) if f(lo) < 0 < f(hi) else (lo if abs(f(lo)) < abs(f(hi)) else hi)
    return max(c0 - c1 * (va + v), 0.0)


def reference_propulsion(sim, s0, qpos, qvel):
    """Everything :func:`racemj.sim.kernel.propulsion_step` computes, from the closed forms, in numpy."""
    p = sim.P[0]
    dt, R, L, ke, i0 = p["dt"], p["r_motor"], p["l_motor"], p["k_e"], p["i_no_load"]
    h = dt * R / L
    g = (1 - math.exp(-h)) / h
    duty = p["idle_duty"] + (1 - p["idle_duty"]) * np.clip(s0["throttle"], 0, 1)
    w = qvel[6:10]
    ic = s0["current"]
    v_lim = R * (p["i_limit"] - g * ic) / (1 - g) + ke * w  # motor voltage that draws exactly the limit

    def motors(vb):
        v = np.minimum(duty * vb, v_lim)
        return v, (1 - g) * (v - ke * w) / R + g * ic

    v_oc = _ocv(p, s0["soc"], sim)

    def balance(vb):  # V_b − V_oc + R_int Σ (v_j / V_b) i_j
        v, i = motors(vb)
        return vb - v_oc + p["r_int"] * float(np.sum(v / vb * i))

    # the largest root, scanning down from twice the open-circuit voltage (a regenerating motor charges the pack)
    grid = np.linspace(2 * v_oc, 1e-6, 801)
    vals = np.array([balance(x) for x in grid])
    k = int(np.argmax(vals < 0))
    assert k > 0 and vals[k] < 0
    vb = brentq(balance, grid[k], grid[k - 1], xtol=1e-15, rtol=1e-15)
    v, i_mean = motors(vb)
    i_ss = (v - ke * w) / R
    i_end = i_ss + (ic - i_ss) * math.exp(-h)
    ibatt = float(np.sum(v / vb * i_mean))
    torque = ke * (i_mean - i0 * np.clip(w / 1.0, -1, 1))

    Rm = _rot(qpos[3:7])
    z = Rm[:, 2]
    xfrc = np.zeros((sim.model.nbody, 6))
    thrust = np.zeros(4)
    for j in range(4):
        v_hub = qvel[0:3] + Rm @ np.cross(qvel[3:6], p["rotor_B"][j])
        va = float(v_hub @ z)
        vp = float(np.linalg.norm(v_hub - va * z))
        thrust[j] = _inflow_thrust(w[j], va, vp, p)
        b = p["rotor_body"] + j
        xfrc[b, :3] = thrust[j] * z
        xfrc[b, 3:] = -p["spin"][j] * p["k_q"] * w[j] * abs(w[j]) * z
    v_B = Rm.T @ qvel[0:3]
    f_B = -0.5 * p["rho"] * np.linalg.norm(v_B) * p["cda_B"] * v_B
    xfrc[p["frame_body"], :3] = Rm @ f_B
    return dict(vbatt=vb, ibatt=ibatt, current=i_end, current_mean=i_mean, vmotor=v, torque=torque, thrust=thrust,
                soc=s0["soc"] - ibatt * dt / p["capacity"], limited=(duty * vb > v_lim).astype(float), xfrc=xfrc)


def _random_state(rng, sim):
    q = rng.normal(size=4)
    qpos = np.concatenate([rng.uniform(-5, 5, 3) + [0, 0, 10], q / np.linalg.norm(q), np.zeros(4)])
    qvel = np.concatenate([rng.uniform(-25, 25, 3), rng.uniform(-8, 8, 3), rng.uniform(300, 3200, 4)])
    S = STATE.zeros()
    s = S[0]
    s["throttle"] = rng.uniform(-0.1, 1.1, 4)
    s["current"] = rng.uniform(-2, 45, 4)
    s["soc"] = rng.uniform(0.05, 1.0)
    return qpos, qvel, S


def _compiled_propulsion(sim, qpos, qvel, S):
    xfrc = np.zeros((sim.model.nbody, 6))
    qfrc = np.zeros(sim.model.nv)
    ctrl = np.zeros(4)
    kernel.propulsion_step(sim.P[0], S[0], qpos, qvel, xfrc, qfrc, ctrl, sim.soc_tab, sim.volt_tab)
    return xfrc, qfrc, ctrl


def generalized_forces(sim, qpos, xfrc, qfrc=None):
    """``qfrc + Σ_b J_bᵀ xfrc_b`` at ``qpos``, by MuJoCo's own ``mj_applyFT`` at each body's centre of mass (what
    ``mj_step`` does with ``xfrc_applied``): the independent check that the kernel's reduction of the rotor
    wrenches to one frame wrench and hinge forces applies the same forces as a wrench on each rotor body."""
    import mujoco

    m = sim.model
    d = mujoco.MjData(m)
    d.qpos[:] = qpos
    mujoco.mj_kinematics(m, d)
    mujoco.mj_comPos(m, d)
    out = np.zeros(m.nv) if qfrc is None else qfrc.copy()
    for b in range(m.nbody):
        if np.any(xfrc[b]):
            mujoco.mj_applyFT(m, d, xfrc[b, :3].copy(), xfrc[b, 3:].copy(), d.xipos[b].copy(), b, out)
    return out


@pytest.mark.parametrize("r_int, i_limit", [(0.0, 45.0), (0.03, 45.0), (0.12, 30.0), (0.3, 60.0), (0.05, 12.0)])
def test_compiled_propulsion_step_equals_the_plain_python_reference(r_int, i_limit):
    sim = Simulator(_with(load_vehicle("HS230"), r_int, i_limit))
    rng = np.random.default_rng(RNG_SEED)
    for _ in range(60):
        qpos, qvel, S = _random_state(rng, sim)
        s0 = S[0].copy()
        ref = reference_propulsion(sim, s0, qpos, qvel)
        xfrc, qfrc, ctrl = _compiled_propulsion(sim, qpos, qvel, S)
        s = S[0]
        for key in ("vbatt", "ibatt", "soc"):
            assert s[key] == pytest.approx(ref[key], rel=1e-12, abs=1e-12), key
        for key in ("current", "current_mean", "vmotor", "thrust"):
            np.testing.assert_allclose(s[key], ref[key], rtol=1e-12, atol=1e-11, err_msg=key)
        np.testing.assert_array_equal(s["esc_limited"], ref["limited"])
        np.testing.assert_allclose(ctrl, ref["torque"], rtol=1e-12, atol=1e-14)
        rotors = slice(sim.P[0]["rotor_body"], sim.P[0]["rotor_body"] + 4)
        assert not np.any(xfrc[rotors]), "the rotor wrenches travel as the frame's wrench and the hinges' forces"
        q_ref = generalized_forces(sim, qpos, ref["xfrc"])
        q_new = generalized_forces(sim, qpos, xfrc, qfrc)
        np.testing.assert_allclose(q_new, q_ref, rtol=1e-11, atol=1e-11 * np.max(np.abs(q_ref)))


# ------------------------------------------------------------------ plain-Python cascade reference
def reference_cascade(k, sim, s, cmd, mode, qpos, qvel, pid):
    """The cascade's wiring in Python: dividers, references, limits and the throttle inversion written out."""
    p = sim.P[0]
    gains = sim.gain_rows
    dt = p["dt"]
    out = {}
    if mode == Mode.THROTTLE:
        out["throttle"] = np.clip(cmd, 0, 1)
        return out
    acc = s["acc_des"].copy()
    att = s["att_ref"].copy()
    rate = s["rate_ref"].copy()
    wrench = s["wrench"].copy()
    z_ref, yaw_ref = cmd[2], cmd[3]
    if mode in (Mode.VELOCITY, Mode.POSITION):
        if k % p["n_pos"] == 0:
            if mode == Mode.POSITION:
                com = qpos[0:3] + _rot(qpos[3:7]) @ p["com_B"]
                acc[0] = pid_step.py_func(gains[POS_X], pid[POS_X], cmd[0], com[0], p["n_pos"] * dt)
                acc[1] = pid_step.py_func(gains[POS_Y], pid[POS_Y], cmd[1], com[1], p["n_pos"] * dt)
            else:
                acc[0:2] = p["velocity_gain"] * (cmd[0:2] - qvel[0:2])
            att[2] = yaw_ref
        if k % p["n_alt"] == 0:
            acc[2] = pid_step.py_func(gains[ALT], pid[ALT], z_ref, qpos[2], p["n_alt"] * dt)
    if k % p["n_att"] == 0:
        if mode >= Mode.VELOCITY:
            att[0], att[1], f = thrust_vector_to_attitude.py_func(acc, att[2], p["max_tilt"])
            wrench[0] = p["mass"] * f
        elif mode == Mode.ATTITUDE:
            att[:] = cmd[0:3]
            wrench[0] = cmd[3]
        if mode >= Mode.ATTITUDE:
            attitude_error_rates.py_func(qpos[3:7], att[0], att[1], att[2], gains[ATT_ROLL:ATT_ROLL + 3],
                                         pid[ATT_ROLL:ATT_ROLL + 3], p["n_att"] * dt, rate)
    tcmd = s["thrust_cmd"].copy()
    thr = s["throttle"].copy()
    if k % p["n_rate"] == 0:
        if mode == Mode.RATE:
            rate[:] = cmd[0:3]
            wrench[0] = cmd[3]
        for axis, row in enumerate((RATE_ROLL, RATE_PITCH, RATE_YAW)):
            wrench[1 + axis] = pid_step.py_func(gains[row], pid[row], rate[axis], qvel[3 + axis], p["n_rate"] * dt)
        # per-rotor inflow effectiveness, thrust limits from the steady motor model with the current limit
        w = qvel[6:10]
        eff = np.where(w < 100, 1.0, np.clip(s["thrust"] / (p["k_t"] * np.maximum(w, 1e-9) ** 2), 0.2, 2.0))
        vb = max(s["vbatt"], 1e-3)
        ke, R, i0, kq = p["k_e"], p["r_motor"], p["i_no_load"], p["k_q"]

        def speed(v):  # k_Q Ω² + (K_t K_e/R) Ω − K_t (V/R − i0) = 0, capped where the ESC limits the current
            c = ke * (v / R - i0)
            unlimited = 0.0 if c <= 0 else (-ke * ke / R + math.sqrt((ke * ke / R) ** 2 + 4 * kq * c)) / (2 * kq)
            return min(unlimited, math.sqrt(max(ke * (p["i_limit"] - i0) / kq, 0.0)))

        weakest = min(1.0, eff.min())  # the weakest rotor's effectiveness; inflow never raises the limits
        t_max = p["k_t"] * weakest * speed(vb) ** 2
        t_min = p["k_t"] * weakest * speed(p["idle_duty"] * vb) ** 2
        out["saturated"] = float(mix.py_func(wrench, sim.mixer, t_min, t_max, tcmd))
        omega_cmd = np.sqrt(np.maximum(tcmd / eff, 0) / p["k_t"])
        v_cmd = ke * omega_cmd + R * (kq * omega_cmd**2 / ke + i0)
        u = np.where(tcmd / eff > 0, (v_cmd / vb - p["idle_duty"]) / (1 - p["idle_duty"]),
                     -p["idle_duty"] / (1 - p["idle_duty"]))
        thr = np.clip(u, 0, 1)
    out.update(acc_des=acc, att_ref=att, rate_ref=rate, wrench=wrench, thrust_cmd=tcmd, throttle=thr)
    return out


@pytest.mark.parametrize("mode", [Mode.THROTTLE, Mode.RATE, Mode.ATTITUDE, Mode.VELOCITY, Mode.POSITION])
def test_compiled_cascade_tick_equals_the_plain_python_reference(sim, mode):
    rng = np.random.default_rng(RNG_SEED + int(mode))
    for trial in range(40):
        qpos, qvel, S = _random_state(rng, sim)
        qpos[3:7] = [1, 0, 0, 0] + rng.normal(scale=0.2, size=4)
        qpos[3:7] /= np.linalg.norm(qpos[3:7])
        s = S[0]
        s["vbatt"] = rng.uniform(12, 16.8)
        s["thrust"] = rng.uniform(0.5, 8, 4)
        s["acc_des"] = rng.normal(scale=3, size=3)
        s["att_ref"] = rng.normal(scale=0.3, size=3)
        s["rate_ref"] = rng.normal(scale=2, size=3)
        cmd = {Mode.THROTTLE: rng.uniform(-0.2, 1.2, 4), Mode.RATE: [*rng.normal(scale=3, size=3), 8.0],
               Mode.ATTITUDE: [*rng.normal(scale=0.4, size=3), 7.0],
               Mode.VELOCITY: [*rng.normal(scale=8, size=2), 10.5, 0.3],
               Mode.POSITION: [*rng.normal(scale=2, size=2), 10.5, -0.4]}[mode]
        cmd = np.array(cmd, dtype=float)
        pid = rng.normal(scale=0.01, size=sim.pid.shape)
        pid[:, 3] = 1.0  # initialised PID states (their derivative memory is used)
        k = int(rng.choice([0, 1, 2, 5, 10, 20, 40, 100]))
        s0 = S[0].copy()
        pid_ref = pid.copy()
        ref = reference_cascade(k, sim, s0, cmd, mode, qpos, qvel, pid_ref)
        cascade.cascade_tick(k, sim.P[0], S[0], cmd, int(mode), qpos, qvel, sim.gain_rows, pid, sim.mixer)
        for key, value in ref.items():
            np.testing.assert_allclose(S[0][key], value, rtol=1e-12, atol=1e-12, err_msg=f"{mode.name} {key} k={k}")
        np.testing.assert_allclose(pid, pid_ref, rtol=1e-12, atol=1e-14)


# ------------------------------------------------------------------ battery loop and current limit in flight
@pytest.mark.parametrize("r_int", [0.01, 0.03, 0.05, 0.1, 0.2, 0.3])
def test_full_throttle_step_pack_voltage_is_implicit_and_does_not_ring(r_int):
    sim = Simulator(_with(load_vehicle("SY250"), r_int=r_int))
    sim.reset((0, 0, 20))
    sim.set_command(Mode.THROTTLE, (1, 1, 1, 1))
    d = sim.data
    volts, amps = [sim.S[0]["vbatt"]], [sim.S[0]["ibatt"]]
    for _ in range(60):
        s0 = sim.S[0].copy()
        s0["throttle"] = 1.0  # what the step's cascade tick writes in throttle mode before the power train
        ref = reference_propulsion(sim, s0, d.qpos.copy(), d.qvel.copy())
        assert sim.step(1) == 0
        assert sim.S[0]["vbatt"] == pytest.approx(ref["vbatt"], abs=1e-6)  # the implicit solution of the loop
        volts.append(sim.S[0]["vbatt"])
        amps.append(sim.S[0]["ibatt"])
    dv, di = np.diff(volts), np.diff(amps)
    assert not np.any((dv > 1e-9) & (di > 1e-9))  # the voltage never rises while the current rises
    # no ringing: after the first two steps (the current's inductive transient) the voltage turns at most once,
    # from sagging under the rising current to recovering as the spun-up rotors draw less
    assert np.sum(np.diff(np.sign(dv[2:][np.abs(dv[2:]) > 1e-9])) != 0) <= 1
    assert min(volts) > 0.0  # the coupled loop never collapses the pack (0.3 Ω sags to ~4.9 V at full throttle)


def test_esc_current_limit_holds_at_full_throttle():
    sim = Simulator(_with(load_vehicle("SY250"), i_limit=25.0))
    sim.reset((0, 0, 20))
    sim.set_command(Mode.THROTTLE, (1, 1, 1, 1))
    assert sim.step(300) == 0
    assert np.all(sim.M[0]["peak_current"] <= 25.0 * (1 + 1e-12))
    assert np.all(sim.M[0]["limit_steps"] > 250)  # at full throttle the limit holds the motors all along
    np.testing.assert_allclose(sim.S[0]["current_mean"], 25.0, rtol=1e-9)
