"""Top view of a track, optionally with a flown trajectory and nose arrows (the paper's Figs 15/16).

Uses matplotlib's object API with the Agg canvas (no pyplot, no global backend switch), and
writes the PNG atomically (a temporary file renamed into place).
"""

from __future__ import annotations

import math
import os
import tempfile
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure

from .track import Track

_GATE_COLOUR = "tab:orange"
_POLE_COLOUR = "black"
_TRAJ_COLOUR = "tab:blue"
_NOSE_COLOUR = "tab:red"  # the paper's red nose arrows


def plot_track(track: Track, path: str | Path, *, trajectory: np.ndarray | None = None,
               nose: tuple[np.ndarray, np.ndarray] | None = None, title: str | None = None,
               dpi: int = 120) -> None:
    """Draw ``track`` from above and save it as a PNG at ``path``.

    Waypoints are numbered from 1 (as in the paper), gates are drawn as bars between their
    poles, the start pose as a triangle with a heading arrow.

    Args:
        track: the track.
        path: output PNG file; its folder is created if missing.
        trajectory: flown positions in W, m, shape (K, 3) (or (K, 2)), drawn as a line.
        nose: ``(positions (M, 3), yaw (M,))`` in W (m, rad): red arrows along the nose.
        title: figure title (default: name, length, waypoints, gates, laps).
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
    if nose is not None:
        nose_p = np.asarray(nose[0], dtype=float)
        nose_yaw = np.asarray(nose[1], dtype=float)
        if nose_p.ndim != 2 or nose_p.shape[1] not in (2, 3) or nose_yaw.shape != (nose_p.shape[0],):
            raise ValueError(f"nose must be (positions (M, 3), yaw (M,)), got {nose_p.shape} and {nose_yaw.shape}")
    allpts = np.concatenate(pts)
    lo, hi = allpts.min(axis=0), allpts.max(axis=0)
    span = max(float(np.max(hi - lo)), 1.0)
    arrow = 0.04 * span  # arrow length scaled to the drawing, m

    aspect = (hi[1] - lo[1] + 0.2 * span) / (hi[0] - lo[0] + 0.2 * span)
    fig = Figure(figsize=(9.0, float(np.clip(9.0 * aspect, 3.0, 10.0))), dpi=dpi)
    ax = fig.subplots()

    loop = np.vstack([wps, wps[:1]])
    ax.plot(loop[:, 0], loop[:, 1], ls="--", lw=1.0, color="0.6", label="flight line", zorder=1)
    ax.plot(wps[:, 0], wps[:, 1], "o", ms=4, color="0.3", zorder=3)
    centre = wps[:, :2].mean(axis=0)
    for i, p in enumerate(wps):
        out = p[:2] - centre
        out = out / (np.linalg.norm(out) or 1.0)
        ax.annotate(str(i + 1), p[:2], xytext=tuple(12 * out), textcoords="offset points",
                    ha="center", va="center", fontsize=9, fontweight="bold")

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

    if trajectory is not None:
        ax.plot(trajectory[:, 0], trajectory[:, 1], "-", lw=1.2, color=_TRAJ_COLOUR, label="flown", zorder=2)
    if nose is not None and len(nose_yaw):
        ax.quiver(nose_p[:, 0], nose_p[:, 1], np.cos(nose_yaw), np.sin(nose_yaw), color=_NOSE_COLOUR,
                  angles="xy", scale_units="xy", scale=1.0 / arrow, width=0.003, label="nose", zorder=6)

    ax.set_aspect("equal", adjustable="box")
    ax.set_xlim(lo[0] - 0.1 * span, hi[0] + 0.1 * span)
    ax.set_ylim(lo[1] - 0.1 * span, hi[1] + 0.1 * span)
    ax.set_xlabel("x (m, east)")
    ax.set_ylabel("y (m, north)")
    ax.grid(True, lw=0.3)
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, borderaxespad=0.0)
    ax.set_title(title if title is not None else
                 f"{track.name}: {track.length:.1f} m, {track.n_waypoints} waypoints, "
                 f"{len(track.gates)} gates, {track.laps} lap{'s' if track.laps > 1 else ''}")
    fig.tight_layout()
    _save_atomic(fig, Path(path))


def _save_atomic(fig: Figure, path: Path) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.stem}.", suffix=".png", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as fh:
            fig.savefig(fh, format="png")
        os.chmod(tmp, 0o644)  # mkstemp makes it private; a plot is an ordinary file
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
