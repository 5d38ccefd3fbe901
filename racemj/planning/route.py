"""The route a planned run flies: legs from the start pose through every waypoint, lap after lap.

Two segments (:data:`SEGMENTS`), both from rest at the track's start pose:

- ``"flying"``: leg 0 runs from the start pose to waypoint 1 (the start gate); then legs ``k → k+1``
  follow for every lap, the last of each lap closing back to waypoint 1. With ``laps`` laps and N
  waypoints there are ``1 + laps·N`` legs, and lap ``l`` (0-based) is legs ``1 + l·N … (l+1)·N``:
  timed, as the simulator times a lap, from a pass of waypoint 1 to the next pass of waypoint 1 after
  all others (with ``laps = 1`` that lap is entered at the speed the start leg builds up).
- ``"standing"``: the published benchmark's segment (uzh-rpg/rpg_time_optimal): from the start pose
  through waypoints 1 … N once, ending at the last one; N legs, timed from the standing start.

At the end node of every leg the position must lie in the target's opening: for a gate, in the
gate's plane, within ``±(width/2 − margin)`` sideways and ``±(height/2 − margin)`` vertically;
for a waypoint without a gate, within ``waypoint_radius`` of it; with ``gate_spheres`` (the
published benchmark's gates), within that radius of every waypoint, gate or not.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import RacemjError

SEGMENTS = ("flying", "standing")
"""The routes :func:`route_targets` makes (module docstring)."""


@dataclass(frozen=True)
class Target:
    """Where one leg ends.

    Attributes:
        waypoint: 0-based waypoint index.
        center_W: waypoint / gate centre, m, (3,).
        normal_W: gate normal (flight direction), unit (3,), or None for a gateless waypoint.
        left_W: unit vector along the opening, (3,), or None.
        half_width: allowed lateral offset, m (gates), or the waypoint radius, m.
        half_height: allowed vertical offset, m (gates only; 0 otherwise).
    """

    waypoint: int
    center_W: np.ndarray
    normal_W: np.ndarray | None
    left_W: np.ndarray | None
    half_width: float
    half_height: float


def route_targets(track, laps: int, *, gate_margin: float, waypoint_radius: float, segment: str = "flying",
                  gate_spheres: float | None = None) -> list[Target]:
    """The end targets of the legs of ``segment`` (``1 + laps·N`` legs flying, N standing) of ``track``.

    Args:
        track: a :class:`racemj.tracks.Track`.
        laps: laps, ≥ 1 (the standing segment passes every waypoint once, whatever ``laps``).
        gate_margin: clearance kept from each edge of a gate opening, m.
        waypoint_radius: radius around a gateless waypoint the path must pass within, m.
        segment: one of :data:`SEGMENTS`.
        gate_spheres: if given, every target is a sphere of this radius (m) about its waypoint.

    Raises:
        RacemjError: laps < 1, an unknown segment, or a margin that closes an opening.
    """
    if isinstance(laps, bool) or not isinstance(laps, (int, np.integer)) or laps < 1:
        raise RacemjError(f"laps = {laps!r}: an integer >= 1")
    if segment not in SEGMENTS:
        raise RacemjError(f"segment = {segment!r}: one of {', '.join(SEGMENTS)}")
    if gate_spheres is not None and not gate_spheres > 0:
        raise RacemjError(f"gate spheres = {gate_spheres!r}: a radius > 0 m")
    per_wp = []
    for i in range(track.n_waypoints):
        gate = track.gate_at(i)
        c = np.array(track.waypoints_W[i], dtype=float)
        if gate_spheres is not None:
            per_wp.append(Target(i, c, None, None, float(gate_spheres), 0.0))
            continue
        if gate is None:
            per_wp.append(Target(i, c, None, None, waypoint_radius, 0.0))
            continue
        hw, hh = 0.5 * gate.width - gate_margin, 0.5 * gate.height - gate_margin
        if hw <= 0 or hh <= 0:
            raise RacemjError(f"gate margin {gate_margin} m closes the {gate.width} x {gate.height} m gate at "
                              f"waypoint {i + 1}: use a margin below half the opening")
        per_wp.append(Target(i, c, gate.normal_W, gate.left_W, hw, hh))
    n = track.n_waypoints
    if segment == "standing":
        return per_wp
    return [per_wp[0]] + [per_wp[(k + 1) % n] for l in range(laps) for k in range(n)]


def lap_legs(n_waypoints: int, lap: int) -> range:
    """Leg indices of lap ``lap`` (0-based): from a pass of waypoint 1 to the next one."""
    return range(1 + lap * n_waypoints, 1 + (lap + 1) * n_waypoints)


def target_constraints(target: Target, p):
    """CasADi ``(g, lbg, ubg)`` keeping position ``p`` (3, CasADi) inside ``target``'s opening."""
    import casadi as ca

    d = p - ca.DM(target.center_W)
    if target.normal_W is None:
        return [ca.dot(d, d)], [0.0], [target.half_width ** 2]
    g = [ca.dot(ca.DM(target.normal_W), d), ca.dot(ca.DM(target.left_W), d), d[2]]
    return g, [0.0, -target.half_width, -target.half_height], [0.0, target.half_width, target.half_height]


def target_violation(target: Target, p: np.ndarray) -> float:
    """How far ``p`` (m, (3,)) lies outside ``target``'s opening, m (≤ 0 inside; the plane offset counts)."""
    d = np.asarray(p, dtype=float) - target.center_W
    if target.normal_W is None:
        return float(np.linalg.norm(d) - target.half_width)
    return float(max(abs(d @ target.normal_W), abs(d @ target.left_W) - target.half_width,
                     abs(d[2]) - target.half_height))
