"""Matplotlib figures of a flown lap: top view with nose arrows (paper Figs 15/16), effort/thrust (Fig 17),
and the static thrust curve. Object API (no pyplot), PNGs written atomically (:mod:`racemj.io`).
Trace data are read by column name (:meth:`Episode.column`), never by index."""

from __future__ import annotations

from pathlib import Path

import numpy as np

MOTOR_STYLES = (("tab:red", "-"), ("tab:green", "--"), ("tab:blue", "-."), ("tab:orange", ":"))
"""Colour and line style of motors 1-4: pairs that overlap (1/4, 2/3 on a symmetric frame) stay distinguishable."""


def plot_lap_top_view(episode, track, path: str | Path, *, arrow_every_s: float = 0.5) -> Path:
    """Top view of the flown trajectory over the track, coloured by speed, with the nose direction
    every ``arrow_every_s`` (and equal-aspect zooms of the turns of a long thin track)."""
    from ..tracks import plot_track

    xyz = np.column_stack([episode.column("x"), episode.column("y"), episode.column("z")])
    t = episode.column("t")
    step = max(1, int(round(arrow_every_s / max(t[1] - t[0], 1e-9)))) if len(t) > 1 else 1
    nose = (xyz[::step], episode.column("yaw")[::step])
    r = episode.result
    title = f"{r.airframe} on {r.track}: {r.status.name.lower()}" + (
        f", best lap {min(r.lap_times_s):.2f} s" if r.lap_times_s else "")
    plot_track(track, path, trajectory=xyz, nose=nose, title=title, speed=episode.column("speed"))
    return Path(path)


def plot_effort_thrust(episode, path: str | Path) -> Path:
    """Controller effort (motor voltage − hover voltage) and thrust − hover thrust per motor vs time:
    one panel per motor pair (front 2/4, rear 1/3), each motor with its own colour and line style."""
    from matplotlib.figure import Figure

    from ..io import save_figure

    t = episode.column("t")
    hv = np.asarray(episode.result.hover_voltage_v)
    ht = np.asarray(episode.result.hover_thrust_n)
    fig = Figure(figsize=(10, 7.5), layout="constrained")
    axes = fig.subplots(2, 2, sharex=True)
    pairs = (("front motors 2 (FR), 4 (FL)", (1, 3)), ("rear motors 1 (RR), 3 (RL)", (0, 2)))
    for col, (label, motors) in enumerate(pairs):
        for j in motors:
            colour, ls = MOTOR_STYLES[j]
            kw = dict(lw=0.9, color=colour, ls=ls, label=f"motor {j + 1}")
            axes[0, col].plot(t, episode.column(f"voltage{j + 1}") - hv[j], **kw)
            axes[1, col].plot(t, episode.column(f"thrust{j + 1}") - ht[j], **kw)
        axes[0, col].set_title(label, fontsize=10)
    for ax in axes.flat:
        for pt in episode.result.pass_times_s:
            ax.axvline(pt, color="0.7", lw=0.6, ls="--")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="upper right")
    for ax in axes[0]:
        ax.set_ylabel("effort: V − V_hover (V)")
    for ax in axes[1]:
        ax.set_ylabel("thrust − hover thrust (N)")
        ax.set_xlabel("time (s); dashed: waypoint passes")
    r = episode.result
    fig.suptitle(f"{r.airframe} on {r.track}: controller effort and thrust per motor (cf. the paper's Fig 17)")
    return save_figure(fig, Path(path), "--plot", dpi=110)


def plot_thrust_curve(throttle: np.ndarray, steady, title: str, path: str | Path) -> Path:
    """Static thrust (N), supply current (A) and rotor speed (krpm) against throttle, each on its own axis."""
    from matplotlib.figure import Figure

    from ..io import save_figure

    u = np.asarray(throttle) * 100
    fig = Figure(figsize=(7, 7.5), layout="constrained")
    axes = fig.subplots(3, 1, sharex=True)
    series = ((steady.thrust, "thrust per motor (N)", "tab:blue"),
              (steady.supply_current, "supply current (A)", "tab:red"),
              (np.asarray(steady.omega) * 60 / (2 * np.pi) / 1000, "rotor speed (krpm)", "tab:green"))
    for ax, (y, label, colour) in zip(axes, series):
        ax.plot(u, y, color=colour)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("throttle (%)")
    axes[0].set_title(title)
    return save_figure(fig, Path(path), "--plot", dpi=110)
