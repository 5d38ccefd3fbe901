"""``racemj fly``, ``tracks``, ``track``: fly a lap with the FPV pilot and look at the tracks."""

from __future__ import annotations

import json
from pathlib import Path

from ..errors import RacemjError

DEFAULT_AIRFRAME = "SY250"
DEFAULT_TRACK = "square"


def _laps(value: str) -> int:
    try:
        n = int(value)
    except ValueError:
        n = 0
    if n < 1:
        raise RacemjError(f"--laps = {value!r}: an integer >= 1")
    return n


def format_result(result) -> str:
    """The lap/split table and the effort and thrust tables (the paper's Tables 12–14) as text."""
    from .airframes import _table

    r = result
    lines = [f"{r.airframe} on {r.track}: {r.status.name.lower()} after {r.sim_time_s:.2f} s simulated"]
    if r.lap_times_s:
        lines.append("lap times: " + ", ".join(f"{t:.3f} s" for t in r.lap_times_s))
    rows = [[f"{s.from_wp}→{s.to_wp}", f"{s.split_s:.3f}", f"{s.effort_v_min:+.2f}", f"{s.effort_v_max:+.2f}",
             " ".join(f"{x:+.2f}" for x in s.thrust_dev_n_max), " ".join(f"{x:+.2f}" for x in s.thrust_dev_n_min)]
            for s in r.segments]
    lines.append(_table(rows, ["segment", "split s", "effort min V", "effort max V",
                               "thrust−hover max N (m1 m2 m3 m4)", "thrust−hover min N (m1 m2 m3 m4)"]))
    lines.append(f"top speed {r.max_speed_m_s:.1f} m/s, mean {r.mean_speed_m_s:.1f} m/s, max tilt {r.max_tilt_deg:.0f}°, "
                 f"max rate {r.max_rate_deg_s:.0f}°/s")
    lines.append(f"energy {r.energy_wh:.2f} Wh, charge {r.charge_mah:.0f} mAh, min battery {r.min_battery_v:.2f} V, "
                 f"peak motor current {r.peak_current_a:.1f} A, saturated {r.saturation_time_s:.2f} s, "
                 f"gate misses {r.gate_misses}")
    return "\n".join(lines)


def cmd_fly(args) -> int:
    from ..control.gains import load_gains
    from ..guidance.params import load_pilot
    from ..results import check_output_dir, save_episode
    from ..sim.runner import ExitStatus, fly
    from ..tracks import load_track
    from ..vehicle import load_vehicle

    vehicle = load_vehicle(args.airframe)
    track = load_track(args.track)
    if args.laps is not None:
        track = track.with_laps(_laps(args.laps))
    gains = load_gains(args.gains) if args.gains else None
    pilot = load_pilot(args.pilot) if args.pilot else None
    out = check_output_dir(args.out or Path("runs") / f"{vehicle.name}-{track.name}")
    observers = []
    if args.rerun or args.save or args.connect:
        from ..viz.rerun_log import RerunObserver

        if args.save:
            check_output_dir(Path(args.save).parent or ".", "--save")
        observers.append(RerunObserver(save=Path(args.save) if args.save else None, spawn=args.rerun and not args.connect,
                                       connect=args.connect))
    episode = fly(vehicle, track, gains=gains, pilot=pilot, timeout_s=args.timeout, observers=tuple(observers))
    paths = save_episode(episode, out)
    if args.plot:
        from ..viz.plots import plot_effort_thrust, plot_lap_top_view

        paths["top_view"] = plot_lap_top_view(episode, track, out / "top_view.png")
        paths["effort_thrust"] = plot_effort_thrust(episode, out / "effort_thrust.png")
    if args.json:
        print(json.dumps(episode.result.as_dict(), indent=2))
    else:
        print(format_result(episode.result))
        print("wrote " + ", ".join(str(p) for p in paths.values()) + (f", {args.save}" if args.save else ""))
    return 0 if episode.result.status == ExitStatus.COMPLETED else 1


def cmd_tracks(args) -> int:
    from ..tracks import load_track, track_names
    from .airframes import _table

    rows = []
    for name in track_names():
        t = load_track(name)
        rows.append([t.name, f"{t.length:.1f}", str(len(t.waypoints_W)), str(len(t.gates)), str(t.laps), t.description])
    print(_table(rows, ["track", "length m", "waypoints", "gates", "laps", "description"]))
    return 0


def cmd_track(args) -> int:
    from ..tracks import load_track, plot_track

    t = load_track(args.name)
    print(f"{t.name}: {t.description}")
    for k, (p, seg) in enumerate(zip(t.waypoints_W, t.segment_lengths)):
        print(f"  waypoint {k + 1}: ({p[0]:.2f}, {p[1]:.2f}, {p[2]:.2f}) m, leg to next {seg:.2f} m")
    print(f"  length {t.length:.1f} m, {len(t.gates)} gates, {t.laps} lap(s)")
    if args.plot:
        plot_track(t, args.plot)
        print(f"wrote {args.plot}")
    return 0


def register(sub) -> None:
    p = sub.add_parser("fly", help="fly laps of a track with the FPV pilot (the main job)",
                       description="Fly AIRFRAME around TRACK with the FPV pilot; print the lap and split times and the "
                                   "effort and thrust tables; save the trace (Parquet) and summary (JSON).")
    p.add_argument("airframe", nargs="?", default=DEFAULT_AIRFRAME, metavar="AIRFRAME",
                   help=f"seed airframe name or YAML file (default {DEFAULT_AIRFRAME})")
    p.add_argument("track", nargs="?", default=DEFAULT_TRACK, metavar="TRACK",
                   help=f"track name or YAML file (default {DEFAULT_TRACK})")
    p.add_argument("--laps", metavar="N", help="laps to fly (default: the track file's)")
    p.add_argument("--out", metavar="DIR", help="output folder (default runs/<AIRFRAME>-<TRACK>)")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.add_argument("--plot", action="store_true", help="write top_view.png and effort_thrust.png")
    p.add_argument("--gains", metavar="F.yaml", help="controller gains (default: the model's tuned gains)")
    p.add_argument("--pilot", metavar="F.yaml", help="pilot parameters (default: racemj/guidance/default_pilot.yaml)")
    p.add_argument("--timeout", type=float, metavar="S", help="simulated-time limit, s")
    p.add_argument("--rerun", action="store_true", help="stream to a rerun viewer (spawned)")
    p.add_argument("--connect", metavar="ADDR", help="stream to a running rerun viewer at ADDR")
    p.add_argument("--save", metavar="F.rrd", help="write a rerun recording for replay")
    p.set_defaults(func=cmd_fly)

    p = sub.add_parser("tracks", help="list the shipped tracks", description="List the tracks in tracks/.")
    p.set_defaults(func=cmd_tracks)

    p = sub.add_parser("track", help="describe a track and draw its top view",
                       description="Print a track's waypoints and leg lengths; --plot draws the top view.")
    p.add_argument("name", metavar="NAME|FILE")
    p.add_argument("--plot", metavar="F.png", help="write the top view")
    p.set_defaults(func=cmd_track)
