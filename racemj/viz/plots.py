"""Matplotlib figures of a flown lap: top view with nose arrows (paper Figs 15/16) and effort/thrust (Fig 17)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..sim.state import T_COL
from ..sim.runner import Episode
from ..tracks import plot_track
from ..tracks.track import Track


def plot_lap_top_view(episode: Episode, track: Track, path: str | Path, *, arrow_every_s: float = 0.5) -> Path:
    """Top view of the flown trajectory over the track, with the nose direction every ``arrow_every_s``."""
    tr = episode.trace
    xyz = tr[:, [T_COL["x"], T_COL["y"], T_COL["z"]]]
    t = tr[:, T_COL["t"]]
    step = max(1, int(round(arrow_every_s / max(t[1] - t[0], 1e-9)))) if len(t) > 1 else 1
    nose = (xyz[::step], tr[::step, T_COL["yaw"]])
    r = episode.result
    title = f"{r.airframe} on {r.track}: {r.status.name.lower()}" + (
        f", lap {r.lap_time_s:.2f} s" if np.isfinite(r.lap_time_s) else "")
    plot_track(track, path, trajectory=xyz, nose=nose, title=title)
    return Path(path)


def plot_effort_thrust(episode: Episode, path: str | Path) -> Path:
    """Controller effort (motor voltage − hover voltage) and thrust − hover thrust per motor vs time."""
    from matplotlib.figure import Figure

    tr = episode.trace
    t = tr[:, T_COL["t"]]
    hv = np.asarray(episode.result.hover_voltage_v)
    ht = np.asarray(episode.result.hover_thrust_n)
    fig = Figure(figsize=(9, 6), layout="constrained")
    ax1, ax2 = fig.subplots(2, 1, sharex=True)
    for j in range(4):
        ax1.plot(t, tr[:, T_COL[f"voltage{j + 1}"]] - hv[j], lw=0.8, label=f"motor {j + 1}")
        ax2.plot(t, tr[:, T_COL[f"thrust{j + 1}"]] - ht[j], lw=0.8, label=f"motor {j + 1}")
    for pt in episode.result.pass_times_s:
        for ax in (ax1, ax2):
            ax.axvline(pt, color="0.7", lw=0.6, ls="--")
    ax1.set_ylabel("effort: V − V_hover (V)")
    ax2.set_ylabel("thrust − hover thrust (N)")
    ax2.set_xlabel("time (s); dashed: waypoint passes")
    ax1.legend(ncol=4, fontsize=8)
    r = episode.result
    ax1.set_title(f"{r.airframe} on {r.track}: controller effort and thrust (cf. the paper's Fig 17)")
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    return path
