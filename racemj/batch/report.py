"""The sweep report (SPEC §8): paper Tables 12–14 analogues, figures, and the paper's claims checked.

:func:`build_report` reads a sweep folder (``results.parquet`` + ``runs/<id>/summary.json`` and the
traces of ``square``) and writes ``report.md``, ``tables/*.csv`` and PNG figures next to them.
Where a sweep holds several seeds of one airframe × track, every table and figure shows their mean (the lap
table adds ± the standard deviation and n); other configurations (laps, gain sets) use the first one of the
table (lowest laps, first gain set).
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

from ..errors import RacemjError
from .sweep import read_table

SHAPE_ORDER = ("SY", "NSY", "HS")
PAPER_TURN_THRUST_N = (7.5, 9.3)  # the paper's per-motor thrust peaks in the turns
FIG17_TRACK = "square"


# ---- data ----------------------------------------------------------------------------------------------------------

def _primary_rows(rows: list[dict]) -> list[dict]:
    """First row per (airframe, track), airframes ordered by shape then wheelbase."""
    seen, out = set(), []
    for r in rows:
        key = (r["airframe"], r["track"])
        if key not in seen:
            seen.add(key)
            out.append(r)
    return out


def _airframe_order(rows: list[dict]) -> list[str]:
    info = {}
    for r in rows:
        info.setdefault(r["airframe"], (SHAPE_ORDER.index(r["shape"]) if r["shape"] in SHAPE_ORDER else 9,
                                        r["wheelbase_front_mm"] or 0.0, r["airframe"]))
    return sorted(info, key=info.get)


def _track_order(rows: list[dict]) -> list[str]:
    out = []
    for r in rows:
        if r["track"] not in out:
            out.append(r["track"])
    return out


def _summary(sweep: Path, run_id: str) -> dict:
    try:
        return json.loads((sweep / "runs" / run_id / "summary.json").read_text())
    except (OSError, ValueError):
        return {}


def _trace(sweep: Path, run_id: str) -> dict[str, np.ndarray] | None:
    from ..results import read_trace

    path = sweep / "runs" / run_id / "trace.parquet"
    try:
        return read_trace(path) if path.is_file() else None
    except RacemjError:  # a broken trace is left out of the figures; the next sweep recomputes it
        return None


def _ok(r: dict) -> bool:
    return r["status"] == "completed" and r["lap_time_s"] is not None


def _lap_cell(r: dict) -> str:
    """A lap-time cell: the mean, and with several seeds ± their standard deviation and n (completed/flown)."""
    text = _f(r["lap_time_s"])
    n = r.get("n_seeds") or 1
    if n > 1:
        std = r.get("lap_time_std_s")
        text += (f" ± {_f(std)}" if std is not None else "") + f" (n {r.get('n_completed', n)}/{n})"
    return text


def _mean(values) -> float | None:
    vals = [float(v) for v in values if v is not None and math.isfinite(float(v))]
    return float(np.mean(vals)) if vals else None


def _seed_groups(rows: list[dict]) -> dict:
    """Rows of one configuration (airframe, track, laps, gains) that differ only by their seed."""
    groups: dict = {}
    for r in rows:
        groups.setdefault((r["airframe"], r["track"], r.get("laps"), r.get("gains") or ""), []).append(r)
    return groups


def aggregate_seeds(rows: list[dict], summaries: dict) -> tuple[list[dict], dict]:
    """Rows and summaries with the seeds of each configuration folded into their means.

    The first row of a group stands for it, with ``lap_time_s`` (and every numeric column) the mean over
    its completed seeds, ``lap_time_std_s`` their standard deviation, ``n_seeds`` and ``n_completed``;
    its summary's per-leg splits, efforts and thrust extremes become the means of the seeds' (the mean
    of each seed's extreme). A group with one seed is left as it is (``n_seeds`` 1).
    """
    out_rows, out_sum = [], dict(summaries)
    for group in _seed_groups(rows).values():
        first = dict(group[0])
        done = [r for r in group if _ok(r)]
        first["n_seeds"], first["n_completed"] = len(group), len(done)
        if len(group) == 1:
            first["lap_time_std_s"] = None
            out_rows.append(first)
            continue
        for key, value in group[0].items():
            if isinstance(value, (int, float)) and not isinstance(value, bool) and key not in ("laps", "seed"):
                first[key] = _mean(r[key] for r in (done or group))
        laps = [float(r["lap_time_s"]) for r in done]
        first["lap_time_s"] = float(np.mean(laps)) if laps else None
        first["lap_time_std_s"] = float(np.std(laps, ddof=1)) if len(laps) > 1 else None
        if len(done) < len(group):
            first["status"] = "completed" if done else group[0]["status"]
        seg_lists = [summaries.get(r["run_id"], {}).get("segments") or [] for r in (done or group)]
        if seg_lists and seg_lists[0] and all(len(x) == len(seg_lists[0]) for x in seg_lists):
            merged = []
            for legs in zip(*seg_lists):
                leg = dict(legs[0])
                for k in ("split_s", "effort_v_min", "effort_v_max"):
                    leg[k] = _mean(x.get(k) for x in legs)
                for k in ("thrust_dev_n_max", "thrust_dev_n_min"):
                    cols = [x.get(k) or [] for x in legs]
                    if cols[0] and all(len(c) == len(cols[0]) for c in cols):
                        leg[k] = [_mean(c[j] for c in cols) for j in range(len(cols[0]))]
                merged.append(leg)
            summary = dict(summaries.get(first["run_id"], {}))
            summary["segments"], summary["lap_time_s"] = merged, first["lap_time_s"]
            out_sum[first["run_id"]] = summary
        out_rows.append(first)
    return out_rows, out_sum


def _spearman(x, y) -> float:
    """Rank correlation of x and y (no tie correction; nan with fewer than 3 points)."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    if len(x) < 3 or np.ptp(x) == 0 or np.ptp(y) == 0:
        return math.nan
    rx, ry = np.argsort(np.argsort(x)), np.argsort(np.argsort(y))
    return float(np.corrcoef(rx, ry)[0, 1])


# ---- formatting ------------------------------------------------------------------------------------------------------

def _md_table(header: list[str], rows: list[list]) -> str:
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(lines)


def _f(x, fmt: str = ".2f") -> str:
    return "—" if x is None or (isinstance(x, float) and not math.isfinite(x)) else format(x, fmt)


def _write_text(path: Path, text: str) -> None:
    from ..io import write_text

    write_text(path, text)


def _write_csv(path: Path, header: list[str], rows: list[list]) -> None:
    import csv
    import io

    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(header)
    w.writerows(rows)
    _write_text(path, buf.getvalue())


def _save(fig, path: Path) -> None:
    from ..io import save_figure

    save_figure(fig, path, dpi=110, bbox_inches="tight")


# ---- figures ---------------------------------------------------------------------------------------------------------

def _fig_heatmap(cell, frames, tracks, path: Path, laps_label: str = "one lap") -> None:
    """Lap time per airframe × track; each track (column) has its own colour scale, since tracks differ
    in length, and each cell's text colour is chosen against the colour drawn under it."""
    import matplotlib.pyplot as plt
    from matplotlib import colormaps

    data = np.array([[cell[(a, t)]["lap_time_s"] if (a, t) in cell and _ok(cell[(a, t)]) else np.nan
                      for t in tracks] for a in frames], dtype=float)
    cmap = colormaps["viridis_r"]
    fig, ax = plt.subplots(figsize=(1.5 * len(tracks) + 2.5, 0.38 * len(frames) + 1.8))
    rgba = np.ones(data.shape + (4,))
    rgba[..., :3] = 0.92  # no result: light grey
    for j in range(len(tracks)):
        col = data[:, j]
        if np.isfinite(col).any():
            lo, hi = np.nanmin(col), np.nanmax(col)
            norm = (col - lo) / (hi - lo) if hi > lo else np.full_like(col, 0.5)
            for i in np.flatnonzero(np.isfinite(col)):
                rgba[i, j] = cmap(norm[i])
    ax.imshow(rgba, aspect="auto")
    for i in range(len(frames)):
        for j in range(len(tracks)):
            if np.isfinite(data[i, j]):
                txt = _f(data[i, j], ".2f")
            else:
                txt = cell.get((frames[i], tracks[j]), {}).get("status", "")
            r, g, b = rgba[i, j, :3]
            luminance = 0.2126 * r + 0.7152 * g + 0.0722 * b
            ax.text(j, i, txt, ha="center", va="center", fontsize=8, color="black" if luminance > 0.45 else "white")
    labels = []
    for j, t in enumerate(tracks):
        col = data[:, j]
        labels.append(f"{t}\n{np.nanmin(col):.2f}–{np.nanmax(col):.2f} s" if np.isfinite(col).any() else t)
    ax.set_xticks(range(len(tracks)), labels, fontsize=8)
    ax.set_yticks(range(len(frames)), frames)
    ax.set_title(f"Lap time, s ({laps_label}, FPV pilot); colour per track: dark = fastest of the column")
    _save(fig, path)
    plt.close(fig)


def _fig_shape_wheelbase(per_frame: dict, path: Path) -> None:
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for shape in SHAPE_ORDER:
        pts = sorted((v["wheelbase_mm"], v["lap_time_s"], v["effort_v_max"]) for v in per_frame.values()
                     if v["shape"] == shape and v["lap_time_s"] is not None)
        if not pts:
            continue
        wb, lap, eff = zip(*pts)
        axes[0].plot(wb, lap, "o-", label=shape)
        axes[1].plot(wb, eff, "o-", label=shape)
    axes[0].set(xlabel="wheelbase W_a, mm", ylabel="mean lap time over tracks, s", title="Lap time")
    axes[1].set(xlabel="wheelbase W_a, mm", ylabel="mean peak effort over tracks, V", title="Peak controller effort")
    for ax in axes:
        ax.grid(alpha=0.3)
        ax.legend(title="shape")
    _save(fig, path)
    plt.close(fig)


def _fig17(traces: dict, frames: list[str], kind: str, path: Path) -> None:
    """Effort (commanded voltage − hover voltage) or thrust against time, one panel per model, 4 motors."""
    import matplotlib.pyplot as plt

    ncol = min(5, max(1, len(frames)))
    nrow = max(1, math.ceil(len(frames) / ncol))
    fig, axes = plt.subplots(nrow, ncol, figsize=(3.2 * ncol, 2.3 * nrow), sharex=True, sharey=True, squeeze=False)
    for ax in axes.flat[len(frames):]:
        ax.set_visible(False)
    for ax, name in zip(axes.flat, frames):
        tr, summ = traces.get(name, (None, None))
        ax.set_title(name, fontsize=9)
        if tr is None:
            continue
        for j in range(4):
            y = tr[f"voltage{j + 1}"] - summ["hover_voltage_v"][j] if kind == "effort" else tr[f"thrust{j + 1}"]
            ax.plot(tr["t"], y, lw=0.7, label=f"m{j + 1}")
        for tp in summ.get("pass_times_s") or []:
            ax.axvline(tp, color="grey", lw=0.5, ls=":")
        ax.grid(alpha=0.3)
    axes.flat[0].legend(fontsize=7, ncol=2)
    label = "effort (V − V_hover), V" if kind == "effort" else "thrust, N"
    for ax in axes[:, 0]:
        ax.set_ylabel(label, fontsize=8)
    for ax in axes[-1, :]:
        ax.set_xlabel("time, s", fontsize=8)
    fig.suptitle(f"{'Controller effort' if kind == 'effort' else 'Rotor thrust'} per motor on {FIG17_TRACK} "
                 "(dotted: waypoint passes)")
    _save(fig, path)
    plt.close(fig)


# ---- claims -----------------------------------------------------------------------------------------------------------

def _claims(cell, frames, tracks, per_frame, traces, track_obj) -> list[str]:
    out = []
    # 1. smaller / lighter frames lap faster with less effort
    lines, verdicts = [], []
    for shape in SHAPE_ORDER:
        pts = [v for v in per_frame.values() if v["shape"] == shape and v["lap_time_s"] is not None]
        if len(pts) < 3:
            continue
        wb = [v["wheelbase_mm"] for v in pts]
        rl, re_ = _spearman(wb, [v["lap_time_s"] for v in pts]), _spearman(wb, [v["effort_v_max"] for v in pts])
        lo, hi = min(pts, key=lambda v: v["wheelbase_mm"]), max(pts, key=lambda v: v["wheelbase_mm"])
        verdicts += [rl > 0.5, re_ > 0.5]
        lines.append(f"  - {shape}: ρ(wheelbase, lap time) = {rl:+.2f} ({lo['name']} {lo['lap_time_s']:.2f} s → "
                     f"{hi['name']} {hi['lap_time_s']:.2f} s); ρ(wheelbase, peak effort) = {re_:+.2f} "
                     f"({lo['effort_v_max']:.2f} V → {hi['effort_v_max']:.2f} V)")
    full = [v for v in per_frame.values() if v["lap_time_s"] is not None and v["mass_g"] is not None]
    if len(full) >= 3:
        rm = _spearman([v["mass_g"] for v in full], [v["lap_time_s"] for v in full])
        rme = _spearman([v["mass_g"] for v in full], [v["effort_v_max"] for v in full])
        lines.append(f"  - all frames: ρ(mass, lap time) = {rm:+.2f}, ρ(mass, peak effort) = {rme:+.2f}")
    if verdicts:
        word = "**holds**" if all(verdicts) else "**partly holds**" if any(verdicts) else "**does not hold**"
        out.append(f"1. *Smaller/lighter frames lap faster with less effort* — {word} (criterion: Spearman ρ > 0.5 "
                   "between wheelbase and mean lap time, and between wheelbase and mean peak effort, for every "
                   "shape; lap time and effort averaged over the tracks every frame completed):")
        out += lines
    # 2. SY frames lap fastest
    wins, lines = 0, []
    for t in tracks:
        by_shape = {}
        for a in frames:
            r = cell.get((a, t))
            if r and _ok(r):
                by_shape.setdefault(r["shape"], []).append(r["lap_time_s"])
        if not by_shape:
            continue
        means = {s: float(np.mean(v)) for s, v in by_shape.items()}
        best = min((r for a in frames if (r := cell.get((a, t))) and _ok(r)), key=lambda r: r["lap_time_s"])
        fastest_shape = min(means, key=means.get)
        wins += fastest_shape == "SY"
        lines.append(f"  - {t}: mean lap by shape " + ", ".join(f"{s} {m:.2f} s" for s, m in
                                                                 sorted(means.items(), key=lambda kv: kv[1]))
                     + f"; fastest frame {best['airframe']} ({best['lap_time_s']:.2f} s)")
    if lines:
        n = len(lines)
        word = "**holds**" if wins == n else "**partly holds**" if wins else "**does not hold**"
        out.append(f"2. *SY frames lap fastest* — {word}: SY has the lowest mean lap time on {wins} of {n} tracks.")
        out += lines
    # 3 and 4 need the square traces and segment lengths
    if track_obj is not None and traces:
        lengths = track_obj.segment_lengths
        short = [k for k in range(len(lengths)) if lengths[k] < 0.25 * lengths.max()]
        long_ = [k for k in range(len(lengths)) if k not in short]
        sp_short, sp_long, std_mid, std_short, peak_in_turn, turn_peaks = [], [], [], [], 0, []
        for name in frames:
            tr, summ = traces.get(name, (None, None))
            if tr is None or summ.get("status") != "completed" or len(summ.get("segments") or []) != len(lengths):
                continue
            segs = summ["segments"]
            sp_short += [segs[k]["effort_v_max"] - segs[k]["effort_v_min"] for k in short]
            sp_long += [segs[k]["effort_v_max"] - segs[k]["effort_v_min"] for k in long_]
            effort = np.array([tr[f"voltage{j + 1}"] - summ["hover_voltage_v"][j] for j in range(4)])  # (4, K)
            passes = summ["pass_times_s"]
            t = tr["t"]
            for k in long_:
                t0, t1 = passes[k], passes[k + 1]
                mid = (t > t0 + 0.25 * (t1 - t0)) & (t < t1 - 0.25 * (t1 - t0))
                std_mid.append(float(np.mean(np.std(effort[:, mid], axis=1))))
            for k in short:
                sel = (t >= passes[k]) & (t <= passes[k + 1])
                std_short.append(float(np.mean(np.std(effort[:, sel], axis=1))))
            # where is the lap's largest |effort|: in a short (turn) leg, or within 0.5 s of a waypoint?
            lap = (t >= passes[0]) & (t <= passes[len(lengths)])
            i = int(np.argmax(np.where(lap, np.abs(effort).max(axis=0), -1.0)))
            near = min(abs(t[i] - p) for p in passes) < 0.5
            peak_in_turn += bool(near or any(passes[k] <= t[i] <= passes[k + 1] for k in short))
            turn_peaks.append((name, max(summ["hover_thrust_n"][j] + max(segs[k]["thrust_dev_n_max"][j] for k in short)
                                         for j in range(4))))
        n = len(turn_peaks)
        if n:
            holds_a = peak_in_turn >= 0.8 * n  # the peaks sit in the turns
            holds_b = np.mean(std_mid) < 0.25 * np.mean(std_short)  # the straights are flat
            word = "**holds**" if holds_a and holds_b else "**partly holds**" if holds_a or holds_b else "**does not hold**"
            out.append(
                f"3. *Effort peaks in the tight turns and is flat on straights* — {word} (peaks: "
                f"{'yes' if holds_a else 'no'}, flat straights: {'yes' if holds_b else 'no'}; on {FIG17_TRACK}, {n} "
                f"frames; short legs {', '.join(f'{k + 1}→{(k + 1) % len(lengths) + 1}' for k in short)} "
                f"({lengths[short[0]]:.1f} m) hold the turns, long legs are {lengths[long_[0]]:.0f} m straights):")
            out.append(f"  - effort spread (max − min) per leg, mean over frames: short legs {np.mean(sp_short):.2f} V, "
                       f"long legs {np.mean(sp_long):.2f} V (the long legs include the acceleration out of and the "
                       "braking into the turns)")
            out.append(f"  - largest motor |effort| of the lap in a turn leg or within 0.5 s of a waypoint: {peak_in_turn} of {n} frames")
            out.append(f"  - std of each motor's effort (mean over motors) on the middle half of the straights {np.mean(std_mid):.2f} V vs "
                       f"{np.mean(std_short):.2f} V on the turn legs (criterion for flat: < 25 %)")
            vals = np.array([p for _, p in turn_peaks])
            lo_p, hi_p = PAPER_TURN_THRUST_N
            inside = int(np.sum((vals >= lo_p) & (vals <= hi_p)))
            word = "**holds**" if inside >= 0.8 * n else "**partly holds**" if inside else "**does not hold**"
            lo_n, hi_n = min(turn_peaks, key=lambda x: x[1]), max(turn_peaks, key=lambda x: x[1])
            out.append(f"4. *Turn thrust peaks near {lo_p}–{hi_p} N* — {word}: our peak per-motor thrust on the "
                       f"turn legs of {FIG17_TRACK} is {vals.min():.2f}–{vals.max():.2f} N ({lo_n[0]} … {hi_n[0]}; "
                       f"median {np.median(vals):.2f} N), {inside} of {n} frames inside {lo_p}–{hi_p} N. "
                       f"Hover thrust per motor is {min(v['hover_thrust_n'] for v in per_frame.values() if v['hover_thrust_n']):.2f}–"
                       f"{max(v['hover_thrust_n'] for v in per_frame.values() if v['hover_thrust_n']):.2f} N.")
    if not out:
        out.append("Not enough completed runs to check the paper's claims.")
    return out


def report_is_current(sweep_dir: str | Path) -> bool:
    """True if ``report.md`` exists and is newer than ``results.parquet`` (nothing to rebuild)."""
    sweep = Path(sweep_dir)
    try:
        return (sweep / "report.md").stat().st_mtime_ns >= (sweep / "results.parquet").stat().st_mtime_ns
    except OSError:
        return False


# ---- the report --------------------------------------------------------------------------------------------------------

def per_frame_means(cell: dict, frames: list, tracks: list, rows: list) -> tuple[list, dict]:
    """Per-frame aggregates over the tracks every frame completed (so means compare like with like).

    Args:
        cell: ``{(airframe, track): row}``.  frames, tracks: the orders.  rows: any rows of each frame (shape, mass).

    Returns:
        (common tracks, ``{airframe: {name, shape, wheelbase_mm, mass_g, hover_thrust_n, lap_time_s, effort_v_max}}``).
    """
    common = [t for t in tracks if all((a, t) in cell and _ok(cell[(a, t)]) for a in frames)]
    per_frame = {}
    for a in frames:
        rs = [cell[(a, t)] for t in common]
        any_r = next(r for r in rows if r["airframe"] == a)
        per_frame[a] = {"name": a, "shape": any_r["shape"], "wheelbase_mm": any_r["wheelbase_front_mm"],
                        "mass_g": any_r["mass_g"], "hover_thrust_n": any_r["hover_thrust_n"],
                        "lap_time_s": float(np.mean([r["lap_time_s"] for r in rs])) if rs else None,
                        "effort_v_max": float(np.mean([r["effort_v_max"] for r in rs])) if rs else None}
    return common, per_frame


def build_report(sweep_dir: str | Path) -> Path:
    """Write ``report.md``, ``tables/*.csv`` and the PNG figures into ``sweep_dir``; returns the report path.

    Raises:
        RacemjError: the folder holds no sweep table.
    """
    import matplotlib

    matplotlib.use("Agg")
    from ..tracks import load_track, plot_track

    sweep = Path(sweep_dir)
    all_rows = read_table(sweep)
    if not all_rows:
        raise RacemjError(f"{sweep}: the sweep table is empty")
    # the Tables 12–14 analogues are the paper pilot's (or, without it, the first pilot's); the pilots compared below
    pilots = [r.get("pilot") or "paper" for r in all_rows]
    first_pilot = "paper" if "paper" in pilots else pilots[0]
    rows = [r for r, p in zip(all_rows, pilots) if p == first_pilot]
    summaries = {r["run_id"]: _summary(sweep, r["run_id"]) for r in rows}
    folded, summaries = aggregate_seeds(rows, summaries)
    prim = _primary_rows(folded)
    frames, tracks = _airframe_order(prim), _track_order(prim)
    cell = {(r["airframe"], r["track"]): r for r in prim}
    seeds = max((r.get("n_seeds") or 1) for r in prim)
    from ..io import make_dirs

    make_dirs(sweep / "tables")

    common, per_frame = per_frame_means(cell, frames, tracks, prim)

    md = ["# Sweep report", ""]
    status_counts = {}
    for r in rows:
        status_counts[r["status"]] = status_counts.get(r["status"], 0) + 1
    md.append(f"{len(rows)} runs ({len(frames)} airframes × {len(tracks)} tracks"
              f"{f'; {seeds} seeds each, shown as their mean' if seeds > 1 else ''}"
              f"{'; the tables use the first configuration of each pair' if len(folded) > len(prim) else ''}): "
              + ", ".join(f"{n} {s}" for s, n in sorted(status_counts.items())) + ".")
    bad = [r for r in rows if r["status"] != "completed"]
    if bad:
        md += ["", "Runs that did not complete:", ""]
        md += [f"- `{r['run_id']}`: {r['status']}{' — ' + r['error'] if r['error'] else ''}" for r in bad]

    md += ["", "## Lap time, s", "", "![lap time heatmap](lap_time_heatmap.png)", ""]
    head_rows = []
    for a in frames:
        r0 = per_frame[a]
        head_rows.append([a, _f(r0["mass_g"], ".0f")] + [
            _lap_cell(cell[(a, t)]) if (a, t) in cell and _ok(cell[(a, t)]) else cell.get((a, t), {}).get("status", "—")
            for t in tracks] + [_f(r0["lap_time_s"]), _f(r0["effort_v_max"])])
    md.append(_md_table(["airframe", "mass g", *tracks, "mean lap s", "mean peak effort V"], head_rows))
    _write_csv(sweep / "tables" / "lap_times.csv", ["airframe", "mass_g", *tracks, "mean_lap_s", "mean_peak_effort_v"],
               head_rows)
    laps = sorted({r["laps"] for r in prim if r.get("laps")})
    laps_label = ("one lap" if laps == [1] else f"mean of {laps[0]} laps" if len(laps) == 1
                  else "mean lap of " + "/".join(map(str, laps)) + " laps")
    if seeds > 1:
        laps_label += f", mean of {seeds} seeds"
    _fig_heatmap(cell, frames, tracks, sweep / "lap_time_heatmap.png", laps_label)
    _fig_shape_wheelbase(per_frame, sweep / "shape_wheelbase.png")
    md += ["", f"Mean over the tracks every frame completed ({', '.join(common) or 'none'}).", "",
           "## Lap time and peak effort by shape and wheelbase", "", "![shape and wheelbase](shape_wheelbase.png)"]

    # Tables 12–14 analogues
    for title, key in (("Table 12 analogue — split times, s", 12), ("Table 13 analogue — controller effort "
                       "(commanded motor voltage − hover voltage), min / max per segment, V", 13)):
        md += ["", f"## {title}"]
        for t in tracks:
            segs0 = next((summaries[cell[(a, t)]["run_id"]].get("segments") for a in frames if (a, t) in cell
                          and summaries[cell[(a, t)]["run_id"]].get("segments")), None) or []
            legs = [f"{s['from']}→{s['to']}" for s in segs0]
            table = []
            for a in frames:
                s = summaries.get(cell[(a, t)]["run_id"], {}) if (a, t) in cell else {}
                segs = s.get("segments") or []
                if key == 12:
                    table.append([a] + [_f(x.get("split_s")) for x in segs] + [_f(s.get("lap_time_s"))])
                else:
                    table.append([a] + [f"{_f(x.get('effort_v_min'), '+.2f')} / {_f(x.get('effort_v_max'), '+.2f')}"
                                        for x in segs])
            header = ["airframe", *legs] + (["lap"] if key == 12 else [])
            md += ["", f"### {t}", "", _md_table(header, table)]
            _write_csv(sweep / "tables" / f"table{key}_{t}.csv", header, table)
    md += ["", "## Table 14 analogue — thrust − hover thrust per segment and motor, max / min, N", "",
           "Each cell lists motors 1–4 (1 RR, 2 FR, 3 RL, 4 FL). All tracks: `tables/table14_<track>.csv`."]
    for t in tracks:
        csv_rows, md_rows = [], []
        for a in frames:
            s = summaries.get(cell[(a, t)]["run_id"], {}) if (a, t) in cell else {}
            cells = []
            for x in s.get("segments") or []:
                mx, mn = x.get("thrust_dev_n_max") or [], x.get("thrust_dev_n_min") or []
                for j in range(len(mx)):
                    csv_rows.append([a, f"{x['from']}→{x['to']}", j + 1, _f(mx[j], ".3f"), _f(mn[j], ".3f")])
                cells.append(" ".join(_f(v, "+.2f") for v in mx) + " / " + " ".join(_f(v, "+.2f") for v in mn))
            md_rows.append([a, *cells])
        _write_csv(sweep / "tables" / f"table14_{t}.csv", ["airframe", "segment", "motor", "max_n", "min_n"], csv_rows)
        if t == FIG17_TRACK or (FIG17_TRACK not in tracks and t == tracks[0]):
            segs0 = next((summaries[cell[(a, t)]["run_id"]].get("segments") for a in frames if (a, t) in cell
                          and summaries[cell[(a, t)]["run_id"]].get("segments")), None) or []
            md += ["", f"### {t} (max m1 m2 m3 m4 / min m1 m2 m3 m4)", "",
                   _md_table(["airframe", *[f"{s['from']}→{s['to']}" for s in segs0]], md_rows)]

    # Fig 17 and top views
    traces, track_obj = {}, None
    if FIG17_TRACK in tracks:
        for a in frames:
            r = cell.get((a, FIG17_TRACK))
            if r is not None:
                tr = _trace(sweep, r["run_id"])
                if tr is not None:
                    traces[a] = (tr, summaries[r["run_id"]])
        try:
            track_obj = load_track(FIG17_TRACK)
        except RacemjError:
            track_obj = None
        if traces:
            _fig17(traces, frames, "effort", sweep / "fig17_effort_square.png")
            _fig17(traces, frames, "thrust", sweep / "fig17_thrust_square.png")
            md += ["", f"## Fig 17 analogue — effort and thrust against time on {FIG17_TRACK}", "",
                   "![effort](fig17_effort_square.png)", "", "![thrust](fig17_thrust_square.png)"]
    md += ["", "## Top views of the fastest frame per track (red: nose direction, Figs 15/16)", ""]
    for t in tracks:
        done = [cell[(a, t)] for a in frames if (a, t) in cell and _ok(cell[(a, t)])]
        if not done:
            continue
        best = min(done, key=lambda r: r["lap_time_s"])
        tr = _trace(sweep, best["run_id"])
        try:
            track = load_track(summaries[best["run_id"]].get("run", {}).get("track_source", t))
        except RacemjError:
            continue
        if tr is None:
            continue
        xyz = np.column_stack([tr["x"], tr["y"], tr["z"]])
        every = max(1, len(xyz) // 40)
        plot_track(track, sweep / f"topview_{t}.png", trajectory=xyz, nose=(xyz[::every], tr["yaw"][::every]),
                   title=f"{t}: {best['airframe']} {best['lap_time_s']:.2f} s")
        md.append(f"![{t}](topview_{t}.png)")

    md += ["", f"## The paper's claims, with our numbers ({first_pilot} pilot)", ""]
    md += _claims(cell, frames, tracks, per_frame, traces, track_obj)
    from .pilots_report import pilot_sections

    all_tracks = tracks + [t for t in _track_order(all_rows) if t not in tracks]
    md += pilot_sections(sweep, all_rows, frames, all_tracks)
    md += ["", "Per-run results: `results.csv` / `results.parquet`; per-run summaries and traces: `runs/<run_id>/`.", ""]
    path = sweep / "report.md"
    _write_text(path, "\n".join(md))
    return path
