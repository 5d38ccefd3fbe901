"""The simulator against physics: hover trim, free fall, gyroscopic coupling, level-flight speed, speed."""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest

from racemj.conventions import GRAVITY
from racemj.errors import RacemjError
from racemj.sim.state import T_COL, ExitStatus, Mode
from racemj.sim.simulator import Simulator
from racemj.vehicle import load_vehicle, vehicle_from_dict


@pytest.fixture(scope="module")
def sy250():
    return Simulator(load_vehicle("SY250"))


def test_hover_trim_thrust_equals_weight_and_hs_is_unequal():
    for name in ("SY250", "HS200"):
        sim = Simulator(load_vehicle(name))
        sim.reset()
        t = sim.trim
        assert t.thrust.sum() == pytest.approx(sim.geometry.mass * GRAVITY, rel=1e-9)  # ΣT = m g
        assert t.residual < 1e-8
    assert np.ptp(t.throttle) > 0.005  # HS200 hovers with unequal throttles (COM ahead of the motor centroid)


def test_open_loop_hover_drifts_less_than_1_cm_in_2_s(sy250):
    sim = sy250
    sim.reset((0, 0, 1))
    sim.set_command(Mode.THROTTLE, sim.trim.throttle)
    assert sim.step(2000) == ExitStatus.RUNNING
    # the battery sags a little as charge is drawn; the trim throttles stay fixed (open loop)
    assert np.linalg.norm(sim.position_W - [0, 0, 1]) < 0.01


def test_free_fall_with_motors_off():
    from dataclasses import replace

    v = load_vehicle("SY250")
    disarmed = replace(v, propulsion=replace(v.propulsion, esc=replace(v.propulsion.esc, idle_duty=0.0)))
    sim = Simulator(disarmed)  # disarmed: no idle spin
    sim.reset((0, 0, 10), hover=False)
    sim.set_command(Mode.THROTTLE, (0, 0, 0, 0))
    sim.step(500)
    t = 0.5
    # ½ g t² = 1.226 m; body drag at ≤ 4.9 m/s changes it by < 0.5 %
    assert 10 - sim.position_W[2] == pytest.approx(0.5 * GRAVITY * t**2, rel=5e-3)
    assert np.allclose(sim.rotor_speed, 0.0)


def test_gyroscopic_coupling_sign_and_size(sy250):
    # Rotor angular momentum h along +z and a roll rate p: with no external torque the body obeys
    # I ω̇ = −ω × (I ω + h z) = p h y, i.e. a pitch acceleration q̇ = +p h / I_yy.
    sim = sy250
    m, d = sim.model, mujoco.MjData(sim.model)
    d.qpos[2] = 1.0
    d.qpos[3] = 1.0
    p, omega = 1.0, 2000.0
    d.qvel[3] = p
    spin = sim.geometry.spin
    d.qvel[6:10] = np.where(spin > 0, omega, 0.0)  # only the counter-clockwise rotors spin: h > 0
    h = float(np.sum(sim.geometry.rotor_inertia * (spin > 0) * omega))
    mujoco.mj_forward(m, d)
    qdot_pred = p * h / sim.geometry.inertia_B[1, 1]
    assert d.qacc[4] > 0
    assert d.qacc[4] == pytest.approx(qdot_pred, rel=0.05)


def test_yaw_reaction_comes_through_the_joints(sy250):
    # spin up only rotor 2 (CCW) from rest: the motor torque's reaction yaws the frame clockwise
    sim = sy250
    sim.reset((0, 0, 5), hover=False)
    sim.set_command(Mode.THROTTLE, (0, 0.6, 0, 0))
    sim.step(50)
    assert sim.data.qvel[5] < 0 and sim.rotor_speed[1] > 100


def test_level_flight_at_55_deg_settles_near_37_5_m_s():
    # the paper's Table 7 operating point: level flight at 55° tilt, ±15 %
    from dataclasses import replace

    v = load_vehicle("SY250")
    base = Simulator(v).gains
    sim = Simulator(v, gains=replace(base, max_tilt=math.radians(55.0)))
    sim.reset((0, 0, 30))
    sim.set_command(Mode.VELOCITY, (80.0, 0.0, 30.0, 0.0))  # unreachable speed: tilt sits at its 55° limit
    assert sim.step(15000, trace_every=100) == ExitStatus.RUNNING
    tr = sim.trace
    assert math.degrees(tr[-1, T_COL["pitch"]]) == pytest.approx(55.0, abs=1.0)
    assert abs(tr[-1, T_COL["z"]] - 30.0) < 1.0
    assert tr[-1, T_COL["vx"]] == pytest.approx(37.5, rel=0.15)
    assert abs(tr[-1, T_COL["vx"]] - tr[-20, T_COL["vx"]]) < 0.3  # settled


def test_position_hold_and_determinism(sy250):
    sim = sy250
    out = []
    for _ in range(2):
        sim.reset((0, 0, 1))
        sim.set_command(Mode.POSITION, (0.5, -0.3, 1.2, 0.3))
        sim.step(3000)
        out.append((sim.data.qpos.copy(), sim.thrust))
    assert np.array_equal(out[0][0], out[1][0]) and np.array_equal(out[0][1], out[1][1])  # bit-identical
    assert np.linalg.norm(out[0][0][:3] - [0.5, -0.3, 1.2]) < 0.02  # measured 1.6 mm after 3 s


def test_frame_that_cannot_hover_is_rejected(tmp_path):
    data = {"name": "BRICK", "shape": "SY", "wheelbase_front_mm": 250, "wheelbase_rear_mm": 250, "alpha_deg": 90,
            "beta_deg": 90, "components": {"battery": {"mass_g": 6000}},
            "propulsion": {"motor": {"kv_rpm_per_v": 900}}}
    v = vehicle_from_dict(data, tmp_path / "brick.yaml")
    with pytest.raises(RacemjError, match="thrust-to-weight"):
        Simulator(v).reset()
