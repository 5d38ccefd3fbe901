"""Top view of a planned run: the path coloured by speed, gates and waypoints, equal aspect (PNG)."""

from __future__ import annotations

from pathlib import Path

import numpy as np


def plot_plan_top_view(track, traj, path: str | Path, *, title: str | None = None, dpi: int = 120) -> Path:
    """Draw ``traj`` (:class:`racemj.planning.trajectory.Trajectory`) over ``track`` from above; save PNG."""
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib.collections import LineCollection
    from matplotlib.figure import Figure

    from ..io import save_figure

    fig = Figure(figsize=(8, 6))
    ax = fig.add_subplot(1, 1, 1)
    xy = traj.p_W[:, :2]
    seg = np.stack([xy[:-1], xy[1:]], axis=1)
    speed = 0.5 * (traj.speed[:-1] + traj.speed[1:])
    lc = LineCollection(seg, cmap="viridis", linewidths=2.0)
    lc.set_array(speed)
    ax.add_collection(lc)
    fig.colorbar(lc, ax=ax, label="speed, m/s")
    for g in track.gates:
        a, b = g.poles_W()
        ax.plot([a[0], b[0]], [a[1], b[1]], color="tab:red", lw=3)
    wps = track.waypoints_W
    ax.plot(wps[:, 0], wps[:, 1], "k+", ms=8)
    for i, p in enumerate(wps):
        ax.annotate(str(i + 1), p[:2], textcoords="offset points", xytext=(5, 5))
    s = track.start_position_W
    ax.plot(s[0], s[1], "k^", ms=8)
    pts = np.vstack([xy, wps[:, :2], track.poles_W()[:, :2] if len(track.gates) else wps[:, :2]])
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    pad = 0.05 * max(hi - lo) + 1.0
    ax.set_xlim(lo[0] - pad, hi[0] + pad)
    ax.set_ylim(lo[1] - pad, hi[1] + pad)
    ax.set_aspect("equal")
    ax.set_xlabel("x (east), m")
    ax.set_ylabel("y (north), m")
    ax.grid(True, alpha=0.3)
    ax.set_title(title or f"{track.name}: time-optimal plan")
    fig.tight_layout()
    path = Path(path)
    save_figure(fig, path)
    return path
