"""Plan a time-optimal run of a track: stages, lap timing, limit checks, cache. The one entry point.

Lap timing follows the simulator (:mod:`racemj.sim.runner`): a lap runs from a pass of waypoint 1
(the start gate) to the next pass of waypoint 1 after all the others, and the split of leg
``k → k+1`` is the time between those passes. The run starts hovering at the track's start pose;
with ``laps = 2`` the reported lap (the last) is a flying lap entered at racing speed.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from . import cache as _cache
from .route import lap_legs, target_violation
from .solve import PlannerSettings, plan_stages
from .trajectory import Trajectory, trajectory_from_nodes

THRUST_TOL_N = 1e-3
"""Tolerance of the thrust-limit check, N (IPOPT's constraint tolerance is ~1e-6 of that scale)."""
RATE_TOL = 1e-3
"""Tolerance of the body-rate check, rad/s."""
GATE_TOL_M = 1e-3
"""Tolerance of the gate-opening check, m."""


@dataclass(frozen=True, eq=False)
class PlanResult:
    """A planned run: node trajectory, JSON-ready summary, and whether it came from the cache."""

    trajectory: Trajectory
    summary: dict
    from_cache: bool


def plan_lap(model, track, *, laps: int | None = None, settings: PlannerSettings | None = None,
             use_cache: bool = True, cache_folder=None) -> PlanResult:
    """Time-optimal run of ``laps`` laps (default ``track.laps``) of ``track`` by ``model``.

    Args:
        model: a :class:`racemj.planning.QuadModel`.
        track: a :class:`racemj.tracks.Track`.
        laps: laps to plan, ≥ 1; the summary's ``lap_time_s`` is the last one.
        settings: solver settings (default :class:`PlannerSettings`).
        use_cache: look up and store the result in the cache (:mod:`racemj.planning.cache`).
        cache_folder: cache folder (default :func:`racemj.planning.cache.cache_dir`).

    Raises:
        RacemjError: bad laps or settings, or a solve that fails.
    """
    settings = settings or PlannerSettings()
    laps = track.laps if laps is None else laps
    key = _cache.cache_key(model, track, laps, settings)
    if use_cache:
        hit = _cache.load_cached(key, cache_folder)
        if hit is not None:
            return PlanResult(hit[0], hit[1], True)
    t0 = time.perf_counter()
    targets, pm, full = plan_stages(model, track, laps, settings)
    wall = time.perf_counter() - t0
    traj = trajectory_from_nodes(full.t_legs, full.X, full.U, settings.nodes)
    summary = summarise(model, track, laps, settings, targets, pm, full, traj, wall)
    summary["cache_key"] = key
    if use_cache:
        _cache.store(key, traj, summary, cache_folder)
    return PlanResult(traj, summary, False)


def interval_defect(model, X: np.ndarray, U: np.ndarray, t_legs: np.ndarray, settings: PlannerSettings) -> float:
    """Largest position gap, m, between each node and the same interval integrated 8× finer:
    how much the transcription's integrator could be exploiting its own error."""
    from . import dynamics as dyn

    n = settings.nodes
    fine = dyn.rigid_body_step(model, substeps=8 * settings.substeps)
    dt = np.repeat(np.asarray(t_legs) / n, n)[None, :]
    x_next = np.asarray(fine.map(U.shape[1])(X[:, :-1], U, dt))
    return float(np.max(np.linalg.norm(x_next[0:3] - X[0:3, 1:], axis=0)))


def summarise(model, track, laps, settings, targets, pm, full, traj: Trajectory, wall_s: float) -> dict:
    """The JSON summary of a planned run (times in s, limits with what was reached)."""
    n_wp = track.n_waypoints
    last = lap_legs(n_wp, laps - 1)
    lap_times = [float(np.sum(full.t_legs[list(lap_legs(n_wp, l))])) for l in range(laps)]
    labels = [f"{k + 1}->{(k + 1) % n_wp + 1}" for k in range(n_wp)]
    X = full.X
    v_axial = np.einsum("ij,ij->i", _rotate_inv(traj.q_WB, traj.v_W), np.tile([0, 0, 1.0], (len(traj.t), 1)))
    inflow_margin = float(np.max(traj.thrust - model.thrust_limit(v_axial)[:, None]))
    max_rate = np.max(np.abs(X[10:13]), axis=1)
    gate_viol = max(target_violation(tg, X[0:3, (j + 1) * settings.nodes]) for j, tg in enumerate(targets))
    limits = {
        "thrust_max_n": model.thrust_max, "max_thrust_n": float(X[13:17].max()),
        "thrust_min_n": model.thrust_min, "min_thrust_n": float(X[13:17].min()),
        "max_thrust_over_airspeed_limit_n": inflow_margin,
        "rate_max_rad_s": model.rate_max_B.tolist(), "max_rate_rad_s": max_rate.tolist(),
        "max_gate_violation_m": gate_viol,
        "interval_defect_m": interval_defect(model, X, full.U, full.t_legs, settings),
    }
    limits["ok"] = bool(limits["max_thrust_n"] <= model.thrust_max + THRUST_TOL_N
                        and limits["min_thrust_n"] >= model.thrust_min - THRUST_TOL_N
                        and inflow_margin <= THRUST_TOL_N
                        and np.all(max_rate <= model.rate_max_B + RATE_TOL) and gate_viol <= GATE_TOL_M)
    stages = {s.name: {"solve_time_s": s.solve_time_s, "status": s.status, "iterations": s.iterations,
                       "total_time_s": float(np.sum(s.t_legs)),
                       "lap_time_s": float(np.sum(s.t_legs[list(last)]))} for s in (pm, full)}
    return {
        "airframe": model.name, "track": track.name, "laps": int(laps),
        "lap_time_s": lap_times[-1], "lap_times_s": lap_times,
        "leg_labels": labels, "leg_times_s": [float(full.t_legs[j]) for j in last],
        "start_to_gate1_s": float(full.t_legs[0]), "total_time_s": float(np.sum(full.t_legs)),
        "solve_time_s": wall_s, "stages": stages,
        "max_speed_m_s": float(traj.speed.max()), "limits": limits,
        "settings": settings.as_dict(), "model": model.as_dict(),
    }


def _rotate_inv(q: np.ndarray, v: np.ndarray) -> np.ndarray:
    """``R(q)ᵀ v`` row by row for unit quaternions q (M, 4) and vectors v (M, 3)."""
    w, u = q[:, :1], -q[:, 1:]
    t = 2.0 * np.cross(u, v)
    return v + w * t + np.cross(u, t)
