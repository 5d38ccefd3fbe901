"""``racemj optimal``: plan the time-optimal laps of an airframe on a track (CasADi/IPOPT)."""

from __future__ import annotations

import json

from ..errors import RacemjError


def _positive_int(value: str, flag: str, lo: int) -> int:
    try:
        n = int(value)
    except ValueError:
        n = lo - 1
    if n < lo:
        raise RacemjError(f"{flag} = {value!r}: an integer >= {lo}")
    return n


def cmd_optimal(args) -> int:
    from ..planning.model import load_planner_model
    from ..planning.plan import plan_lap
    from ..planning.solve import PlannerSettings
    from ..results import check_output_dir
    from ..tracks import load_track

    laps = _positive_int(args.laps, "--laps", 1) if args.laps is not None else None
    nodes = _positive_int(args.nodes, "--nodes", 2)
    track = load_track(args.track)
    out = check_output_dir(args.out) if args.out else None
    model = load_planner_model(args.airframe)
    result = plan_lap(model, track, laps=laps, settings=PlannerSettings(nodes=nodes), use_cache=not args.no_cache)
    s = dict(result.summary)
    s["from_cache"] = result.from_cache
    if out is not None:
        from ..planning.plot import plot_plan_top_view
        from ..planning.trajectory import write_summary, write_trajectory

        stem = f"{model.name}-{track.name}-optimal"
        s["files"] = {"trajectory": str(write_trajectory(out / f"{stem}.npz", result.trajectory)),
                      "top_view": str(plot_plan_top_view(track, result.trajectory, out / f"{stem}.png")),
                      "summary": str(out / f"{stem}.json")}
        write_summary(out / f"{stem}.json", s)
    if args.json:
        print(json.dumps(s, indent=2))
    else:
        lim = s["limits"]
        print(f"{s['airframe']} on {s['track']}: lap {s['lap_time_s']:.3f} s (lap {s['laps']} of {s['laps']}; "
              f"laps " + ", ".join(f"{t:.3f}" for t in s["lap_times_s"]) + " s), top speed "
              f"{s['max_speed_m_s']:.1f} m/s")
        print("legs: " + ", ".join(f"{l} {t:.3f} s" for l, t in zip(s["leg_labels"], s["leg_times_s"])))
        print(f"solved in {s['solve_time_s']:.1f} s" + (" (earlier; this result is from the cache)" if result.from_cache else "")
              + f"; limits {'respected' if lim['ok'] else 'EXCEEDED'}: thrust {lim['max_thrust_n']:.2f}/"
              f"{lim['thrust_max_n']:.2f} N, rates " + "/".join(f"{r:.1f}" for r in lim["max_rate_rad_s"]) + " rad/s")
        if out is not None:
            print("wrote " + ", ".join(s["files"].values()))
    return 0 if s["limits"]["ok"] else 1


def register(subparsers) -> None:
    p = subparsers.add_parser("optimal", help="time-optimal reference laps (CasADi/IPOPT) of an airframe on a track",
                              description="Plan the time-optimal run of TRACK by AIRFRAME: a point-mass warm start, "
                              "then the full rigid body with rotor lag, thrust and body-rate limits. The reported "
                              "lap is the last one, timed from a pass of the start gate to the next.")
    p.add_argument("airframe", metavar="AIRFRAME", help="seed airframe (SY250), vehicle YAML, or CPC_QUAD")
    p.add_argument("track", metavar="TRACK", help="track name (square, split_s, ...) or YAML path")
    p.add_argument("--laps", default=None, metavar="N", help="laps to plan (default: the track's); 2 gives a flying lap")
    p.add_argument("--nodes", default="16", metavar="N", help="shooting intervals per leg (default 16)")
    p.add_argument("--out", default=None, metavar="DIR", help="write the trajectory (.npz), summary (.json), top view (.png)")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.add_argument("--no-cache", action="store_true", help="solve even if a cached result exists (and store nothing)")
    p.set_defaults(func=cmd_optimal)
