"""Top view of a track, optionally with a flown trajectory and nose arrows (the paper's Figs 15/16).

Uses matplotlib's object API with the Agg canvas (no pyplot, no global backend switch), and
writes the PNG atomically (a temporary file renamed into place).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure

from .track import Track

_GATE_COLOUR = "tab:orange"
_POLE_COLOUR = "black"
_TRAJ_COLOUR = "tab:blue"
_NOSE_COLOUR = "tab:red"  # the paper's red nose arrows


ZOOM_ASPECT = 4.0
"""A track more than this many times longer than wide gets equal-aspect zooms of its turns."""
TURN_CLUSTER_M = 10.0
"""Waypoints closer than this (top view) are drawn in one turn zoom."""


def plot_track(track: Track, path: str | Path, *, trajectory: np.ndarray | None = None,
               nose: tuple[np.ndarray, np.ndarray] | None = None, title: str | None = None,
               speed: np.ndarray | None = None, dpi: int = 120) -> None:
    """Draw ``track`` from above and save it as a PNG at ``path``.

    Waypoints are numbered from 1 (as in the paper), gates are drawn as bars between their
    poles, the start pose as a triangle with a heading arrow. Every panel has equal x and y
    scales; a long thin track (aspect beyond :data:`ZOOM_ASPECT`, like ``square``'s 50 m × 2.5 m)
    gets, below the whole view, one equal-aspect zoom per turn (waypoints within
    :data:`TURN_CLUSTER_M` of each other), where the turns can be seen.

    Args:
        track: the track.
        path: output PNG file; its folder is created if missing.
        trajectory: flown positions in W, m, shape (K, 3) (or (K, 2)), drawn as a line.
        nose: ``(positions (M, 3), yaw (M,))`` in W (m, rad): red arrows along the nose.
        title: figure title (default: name, length, waypoints, gates, laps).
        speed: speed along ``trajectory``, m/s, shape (K,): colours the flown line (with a colour bar).
        dpi: resolution.
    """
    wps = track.waypoints_W
    pts = [wps[:, :2], track.start_position_W[None, :2]]
    if len(track.gates):
        pts.append(track.poles_W()[:, :2])
    if trajectory is not None:
        trajectory = np.asarray(trajectory, dtype=float)
        if trajectory.ndim != 2 or trajectory.shape[1] not in (2, 3):
            raise ValueError(f"trajectory must have shape (K, 3), got {trajectory.shape}")
        pts.append(trajectory[np.all(np.isfinite(trajectory[:, :2]), axis=1), :2])
        if speed is not None:
            speed = np.asarray(speed, dtype=float)
            if speed.shape != (trajectory.shape[0],):
                raise ValueError(f"speed must have shape ({trajectory.shape[0]},), got {speed.shape}")
    if nose is not None:
        nose_p = np.asarray(nose[0], dtype=float)
        nose_yaw = np.asarray(nose[1], dtype=float)
        if nose_p.ndim != 2 or nose_p.shape[1] not in (2, 3) or nose_yaw.shape != (nose_p.shape[0],):
            raise ValueError(f"nose must be (positions (M, 3), yaw (M,)), got {nose_p.shape} and {nose_yaw.shape}")
        nose = (nose_p, nose_yaw)
    allpts = np.concatenate(pts)
    lo, hi = allpts.min(axis=0), allpts.max(axis=0)
    span = max(float(np.max(hi - lo)), 1.0)
    ext = np.maximum(hi - lo, 1e-9)
    turns = _turn_clusters(wps) if max(ext) / max(min(ext), 1e-9) > ZOOM_ASPECT else []

    aspect = (hi[1] - lo[1] + 0.2 * span) / (hi[0] - lo[0] + 0.2 * span)
    main_h = float(np.clip(9.0 * aspect, 2.2, 10.0))
    zoom_h = 3.6 if turns else 0.0
    fig = Figure(figsize=(10.5, main_h + zoom_h + 0.8), dpi=dpi, layout="constrained")
    if turns:
        grid = fig.add_gridspec(2, len(turns), height_ratios=[main_h, zoom_h])
        ax = fig.add_subplot(grid[0, :])
        zooms = [fig.add_subplot(grid[1, k]) for k in range(len(turns))]
    else:
        ax, zooms = fig.subplots(), []
    line = _draw(ax, track, trajectory, nose, speed, arrow=0.04 * span, labels=True)
    ax.set_xlim(lo[0] - 0.1 * span, hi[0] + 0.1 * span)
    ax.set_ylim(lo[1] - 0.1 * span, hi[1] + 0.1 * span)
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, borderaxespad=0.0)
    for zax, members in zip(zooms, turns):
        c_lo, c_hi = wps[members, :2].min(axis=0), wps[members, :2].max(axis=0)
        half = 0.5 * max(float(np.max(c_hi - c_lo)), 2.0) + 3.0
        mid = 0.5 * (c_lo + c_hi)
        _draw(zax, track, trajectory, nose, speed, arrow=0.12 * half, labels=False)
        zax.set_xlim(mid[0] - half, mid[0] + half)
        zax.set_ylim(mid[1] - half, mid[1] + half)
        zax.set_title("turn at waypoint" + ("s " if len(members) > 1 else " ")
                      + ", ".join(str(i + 1) for i in members), fontsize=9)
    if line is not None:
        fig.colorbar(line, ax=[ax, *zooms], label="speed (m/s)", shrink=0.8)
    ax.set_title(title if title is not None else
                 f"{track.name}: {track.length:.1f} m, {track.n_waypoints} waypoints, "
                 f"{len(track.gates)} gates, {track.laps} lap{'s' if track.laps > 1 else ''}")
    _save_atomic(fig, Path(path))


def _turn_clusters(wps: np.ndarray) -> list[list[int]]:
    """Groups of waypoint indices within :data:`TURN_CLUSTER_M` of each other (top view), in order."""
    groups: list[list[int]] = []
    for i, p in enumerate(wps[:, :2]):
        for g in groups:
            if min(np.linalg.norm(wps[j, :2] - p) for j in g) < TURN_CLUSTER_M:
                g.append(i)
                break
        else:
            groups.append([i])
    return groups


def _draw(ax, track: Track, trajectory, nose, speed, *, arrow: float, labels: bool):
    """One top-view panel (equal aspect); returns the speed-coloured line, if any."""
    wps = track.waypoints_W
    loop = np.vstack([wps, wps[:1]])
    ax.plot(loop[:, 0], loop[:, 1], ls="--", lw=1.0, color="0.6", label="flight line", zorder=1)
    ax.plot(wps[:, 0], wps[:, 1], "o", ms=4, color="0.3", zorder=3)
    centre = wps[:, :2].mean(axis=0)
    for i, p in enumerate(wps):
        out = p[:2] - centre
        out = out / (np.linalg.norm(out) or 1.0)
        ax.annotate(str(i + 1), p[:2], xytext=tuple(12 * out), textcoords="offset points",
                    ha="center", va="center", fontsize=9, fontweight="bold", annotation_clip=True)
    for k, g in enumerate(track.gates):
        poles = g.poles_W()
        ax.plot(poles[:, 0], poles[:, 1], "-", lw=2.5, color=_GATE_COLOUR, zorder=2,
                label="gate" if k == 0 else None)
        ax.plot(poles[:, 0], poles[:, 1], "o", ms=4, color=_POLE_COLOUR, zorder=4,
                label="pole" if k == 0 else None)
    s = track.start_position_W
    ax.plot([s[0]], [s[1]], marker="^", ms=9, color="tab:green", ls="none", label="start", zorder=5)
    ax.annotate("", xy=(s[0] + arrow * math.cos(track.start_yaw), s[1] + arrow * math.sin(track.start_yaw)),
                xytext=(s[0], s[1]), arrowprops=dict(arrowstyle="->", color="tab:green", lw=1.5))
    line = None
    if trajectory is not None:
        if speed is not None and len(trajectory) > 1:
            from matplotlib.collections import LineCollection

            seg = np.stack([trajectory[:-1, :2], trajectory[1:, :2]], axis=1)
            line = LineCollection(seg, cmap="plasma", lw=1.6, zorder=2, label="flown")
            line.set_array(0.5 * (speed[:-1] + speed[1:]))
            ax.add_collection(line)
        else:
            ax.plot(trajectory[:, 0], trajectory[:, 1], "-", lw=1.2, color=_TRAJ_COLOUR, label="flown", zorder=2)
    if nose is not None and len(nose[1]):
        p, yaw = nose
        ax.quiver(p[:, 0], p[:, 1], np.cos(yaw), np.sin(yaw), color=_NOSE_COLOUR, angles="xy", scale_units="xy",
                  scale=1.0 / arrow, width=0.003, label="nose", zorder=6)
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel("x (m, east)")
    ax.set_ylabel("y (m, north)")
    ax.grid(True, lw=0.3)
    return line


def _save_atomic(fig: Figure, path: Path) -> None:
    from ..io import save_figure

    save_figure(fig, path, "--plot")
