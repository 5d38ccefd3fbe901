"""The optimal pilot (issue 13): quaternion attitude control at any tilt, and a planned lap flown within 10 %."""

from __future__ import annotations

import math

import numpy as np
import pytest

from racemj.control.attitude import body_z_W, reduced_attitude_error, rotate_into_body, tilt_corrected_attitude
from racemj.guidance.tracking import REF_QW, REF_QZ, optimal_pilot, pilot_planner_settings, reference_tilt
from racemj.planning.solve import PlannerSettings
from racemj.sim.models import gains_for
from racemj.sim.runner import fly
from racemj.sim.state import ExitStatus
from racemj.tracks import track_from_dict
from racemj.vehicle import load_vehicle

TINY = {"name": "tiny", "start": {"position": [-2.0, 0.0, 1.5], "yaw_deg": 0},
        "waypoints": [[0, 0, 1.5], [6, 3, 1.5], [0, 6, 1.5]],
        "gate_defaults": {"width_m": 2.0, "height_m": 1.8, "pole_radius_m": 0.05}, "gates": "all"}


def _axis_angle(axis, angle):
    axis = np.asarray(axis, float) / np.linalg.norm(axis)
    return np.concatenate([[math.cos(angle / 2)], math.sin(angle / 2) * axis])


def _qmul(a, b):
    w1, v1, w2, v2 = a[0], a[1:], b[0], b[1:]
    return np.concatenate([[w1 * w2 - v1 @ v2], w1 * v2 + w2 * v1 + np.cross(v1, v2)])


def _R(q):
    w, x, y, z = q / np.linalg.norm(q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


@pytest.mark.parametrize("tilt_deg", [10.0, 60.0, 92.0, 135.0])
def test_reduced_attitude_error_splits_tilt_and_yaw(tilt_deg):
    # q_des = q ⊗ tilt(about body axis a ⊥ z) ⊗ yaw(ψ about z): the error returns exactly those, at any tilt
    rng = np.random.default_rng(int(tilt_deg))
    q = _axis_angle(rng.normal(size=3), 1.3)
    a = np.array([0.6, -0.8, 0.0])
    psi = 0.7
    q_des = _qmul(_qmul(q, _axis_angle(a, math.radians(tilt_deg))), _axis_angle([0, 0, 1], psi))
    ex, ey, ez, tilt = reduced_attitude_error(q, q_des)
    assert tilt == pytest.approx(math.radians(tilt_deg), abs=1e-9)
    assert [ex, ey] == pytest.approx(list(math.radians(tilt_deg) * a[:2]), abs=1e-9)
    assert ez == pytest.approx(psi, abs=1e-9)
    # the desired body z axis: the tilt part alone carries z onto it
    z_des_B = _R(q).T @ _R(q_des)[:, 2]
    z_tilt_B = _R(_axis_angle(a, math.radians(tilt_deg)))[:, 2]
    assert z_des_B == pytest.approx(z_tilt_B, abs=1e-9)


def test_tilt_corrected_attitude_keeps_the_plan_heading_past_90_deg():
    q_ref = _axis_angle([0.3, 1.0, 0.1], math.radians(95.0))  # a planned attitude beyond 90° of tilt
    z_des = _R(_axis_angle([1.0, 0.2, 0.0], 0.2)) @ _R(q_ref)[:, 2]  # 0.2 rad of feedback correction
    out = np.zeros(4)
    tilt_corrected_attitude(q_ref, *z_des, out)
    assert _R(out)[:, 2] == pytest.approx(z_des, abs=1e-12)  # thrust along z_des
    assert np.linalg.norm(out) == pytest.approx(1.0, abs=1e-12)
    # the smallest rotation: it turns by the angle between the planned and the desired z, nothing more (no yaw)
    turn = 2 * math.acos(min(1.0, abs(float(out @ q_ref))))
    assert turn == pytest.approx(math.acos(float(_R(q_ref)[:, 2] @ z_des)), abs=1e-7)
    assert body_z_W(out) == pytest.approx(tuple(z_des), abs=1e-12)
    # the planned rates in the desired axes, seen from the present body axes (here: the desired attitude itself)
    assert rotate_into_body(out, out, 1.0, 2.0, 3.0) == pytest.approx((1.0, 2.0, 3.0), abs=1e-12)


def test_planner_settings_keep_the_drone_off_the_poles():
    v = load_vehicle("SY250")
    s = pilot_planner_settings(v, track_from_dict(TINY))
    assert s.gate_margin > PlannerSettings().gate_margin  # the default 0.25 m lets the plan graze a pole
    assert s.min_altitude > 0.0
    assert "min_altitude" not in PlannerSettings().as_dict()  # default plans keep their cache keys


@pytest.fixture(scope="module")
def tiny_optimal(tmp_path_factory):
    v = load_vehicle("SY250")
    track = track_from_dict(TINY)
    g = gains_for(v)
    settings = PlannerSettings(nodes=10, gate_margin=pilot_planner_settings(v, track).gate_margin, min_altitude=0.5)
    pilot = optimal_pilot(v, g, track, settings=settings, cache_folder=tmp_path_factory.mktemp("plan"))
    return v, track, pilot, fly(v, track, pilot=pilot).result


def test_optimal_pilot_flies_the_plan_within_10_percent(tiny_optimal):
    v, track, pilot, r = tiny_optimal
    # the plan flips past the Euler path's old 85° cap, and its attitude rows are unit, sign-continuous quaternions
    q = pilot.reference[:, REF_QW:REF_QZ + 1]
    assert np.allclose(np.linalg.norm(q, axis=1), 1.0) and np.all(np.sum(q[1:] * q[:-1], axis=1) > 0.0)
    assert r.status == ExitStatus.COMPLETED and r.gate_misses == 0
    ratio = r.extra["lap_over_optimal"]
    assert 0.9 < ratio < 1.10  # issue 13: within 10 % of the optimal lap
    # tracking error (measured 2-core box: RMS ~0.05 m, max ~0.15 m): well inside the gate margin it was planned with
    assert r.extra["tracking_rms_m"] < 0.15 and r.extra["tracking_max_m"] < 0.3
    assert math.degrees(reference_tilt(pilot.reference)) > 45.0
