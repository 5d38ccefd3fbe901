"""``racemj optimal``: plan the time-optimal laps of an airframe on a track (CasADi/IPOPT)."""

from __future__ import annotations

import json
import math

from ..errors import RacemjError


def _metres(value: str, flag: str, *, lo: float = 0.0, allow_none: bool = False) -> float:
    if allow_none and value.lower() == "none":
        return -math.inf
    try:
        x = float(value)
    except ValueError:
        x = math.nan
    if not (math.isfinite(x) and x >= lo):
        raise RacemjError(f"{flag} = {value!r}: a distance >= {lo:g} m" + (" (or none)" if allow_none else ""))
    return x


def _check_line(s: dict) -> str:
    """One line of the independent check's worst values."""
    c = s["check"]
    parts = []
    if c["floor_m"] is not None:
        parts.append(f"min z {c['min_z_m']:.2f} m (floor {c['floor_m']:.2f})")
    if c["closest_obstacle"] is not None:
        parts.append(f"closest pole {c['closest_pole_m']:.3f} m, bar {c['closest_bar_m']:.3f} m "
                     f"(need {c['need_clearance_m']:.3f})")
    rates = "/".join(f"{r:.2f}" for r in c["max_rate_rad_s"])
    limits = "/".join(f"{r:.2f}" for r in c["rate_max_rad_s"])
    parts.append(f"rates {rates} of {limits} rad/s (worst excess {c['rate_violation_rad_s']:+.3f} rad/s, "
                 f"{100 * c['rate_violation']:+.2f} % of its limit)")
    parts.append(f"thrust {c['max_thrust_n']:.2f} of {s['model']['thrust_max']:.2f} N (worst excess over the limit "
                 f"at the airspeed {c['thrust_violation_n']:+.3f} N)")
    parts.append(f"gate passage {c['max_gate_violation_m']:+.3f} m outside")
    parts.append(f"node defect {c['node_defect_m'] * 1e3:.1f} mm")
    return (f"  check ({'respected' if c['ok'] else 'EXCEEDED'}, re-integrated apart from the solver in "
            f"{c['step_s'] * 1e3:.2f} ms steps): " + "; ".join(parts))


def _convergence_line(conv: dict | None) -> str:
    if conv is None:
        return "  convergence: not checked (--no-convergence)"
    if conv["converged"]:
        head = f"converged ({conv['change_pct']:+.2f} %, under {conv['threshold_pct']:g} %)"
    else:
        head = f"NOT converged: the time moves by {conv['change_pct']:+.2f} %, more than {conv['threshold_pct']:g} %"
    return (f"  convergence: {conv['doubled_nodes_per_leg']} nodes per leg give {conv['doubled_time_s']:.3f} s: {head}"
            + ("" if conv["doubled_check_ok"] else "; the doubled plan's check is EXCEEDED"))


def _print_segment(title: str, s: dict, from_cache: bool, conv: dict | None) -> None:
    legs = (s["nodes"] - 1) // s["nodes_per_leg"]
    points = f", {s['constraint_points']} constraint points between them" if s["constraint_points"] else ""
    print(f"{title}: {s['time_s']:.3f} s, {s['nodes_per_leg']} nodes per leg ({s['nodes']} nodes over the run's "
          f"{legs} legs{points}), top speed {s['max_speed_m_s']:.1f} m/s")
    print(_convergence_line(conv))
    print("  legs: " + ", ".join(f"{l} {t:.3f} s" for l, t in zip(s["leg_labels"], s["leg_times_s"])))
    print(f"  solved in {s['solve_time_s']:.1f} s ({len(s['refinement'])} full-model solves)"
          + (" (earlier; this result is from the cache)" if from_cache else ""))
    print(_check_line(s))


def cmd_optimal(args) -> int:
    from ..planning.model import load_planner_model
    from ..planning.obstacles import CLEARANCE_M, FLOOR_M
    from ..planning.plan import node_convergence, plan_lap, plan_standing_start
    from ..planning.solve import PlannerSettings
    from ..results import check_output_dir
    from ..tracks import load_track
    from ..yamlio import check_name
    from .common import BOUNDS, bounds_text

    laps, nodes = args.laps, args.nodes
    floor = _metres(args.floor, "--floor", allow_none=True) if args.floor is not None else FLOOR_M
    clearance = _metres(args.clearance, "--clearance") if args.clearance is not None else CLEARANCE_M
    spheres = _metres(args.gate_spheres, "--gate-spheres", lo=1e-3) if args.gate_spheres is not None else None
    track = load_track(args.track)
    if laps is None and track.laps > BOUNDS["optimal --laps"].hi:  # the track file's laps, bounded as --laps is
        raise RacemjError(f"{track.source or args.track}: laps = {track.laps}: too many to plan; give --laps N, "
                          f"{bounds_text('optimal --laps')}")
    out = check_output_dir(args.out) if args.out else None
    model = load_planner_model(args.airframe)
    check_name(model.name, args.airframe)  # it names the output files (issue 22; to move where
    # racemj.planning.model reads a planner-model YAML's name)
    settings = PlannerSettings(nodes=nodes, min_altitude=floor, clearance=clearance, gate_spheres=spheres,
                               obstacles=spheres is None)
    cache = not args.no_cache
    if cache:  # the solve takes minutes: an unwritable cache is said now, not after it
        from ..cache import cache_flag
        from ..io import preflight
        from ..planning.cache import cache_dir

        preflight(dirs=[(cache_dir(), cache_flag())])
    if out is not None:
        from ..io import begin_run

        begin_run(out, "--out")  # the folder holds this plan's files alone
    segments = ("flying", "standing") if args.segment == "both" else (args.segment,)
    results, parts = {}, {}
    for name in segments:
        r = (plan_lap(model, track, laps=laps, settings=settings, use_cache=cache) if name == "flying"
             else plan_standing_start(model, track, settings=settings, use_cache=cache))
        part = dict(r.summary)
        part["from_cache"] = r.from_cache
        part["convergence"] = (None if args.no_convergence
                               else node_convergence(model, track, r, settings, use_cache=cache))
        results[name], parts[name] = r, part
    # the flying lap's summary at the top (as before), the standing start under "standing_start"
    s = dict(parts[segments[0]])
    if "standing" in parts and segments[0] != "standing":
        s["standing_start"] = parts["standing"]
    ok = all(p["ok"] for p in parts.values())
    s["all_ok"] = ok
    if out is not None:
        from ..planning.plot import plot_plan_top_view
        from ..planning.trajectory import write_summary, write_trajectory

        stem = f"{model.name}-{track.name}-optimal"
        s["files"] = {}
        for name, r in results.items():
            tail = "" if name == "flying" else "-standing"
            prefix = "" if name == "flying" else "standing_"
            s["files"][prefix + "trajectory"] = str(write_trajectory(out / f"{stem}{tail}.npz", r.trajectory))
            s["files"][prefix + "top_view"] = str(plot_plan_top_view(track, r.trajectory, out / f"{stem}{tail}.png"))
        s["files"]["summary"] = str(out / f"{stem}.json")
        write_summary(out / f"{stem}.json", s)
    if args.json:
        print(json.dumps(s, indent=2))
    else:
        floor_txt = f"floor {s['floor_m']:.2f} m" if s["floor_m"] is not None else "no floor"
        if s["gate_spheres_m"] is not None:
            where = f"within {s['gate_spheres_m']:g} m of every gate centre (no poles or bars)"
        else:
            where = (f"through the gate openings, {s['clearance_m']:.2f} m beyond the drone's {s['radius_m']:.3f} m "
                     f"radius from {s['obstacles']} poles and bars")
        print(f"{s['airframe']} on {s['track']}: {floor_txt}, {where}")
        n = track.n_waypoints
        for name, part in parts.items():
            title = (f"flying lap (gate 1 -> gate 1, lap {part['laps']} of {part['laps']})" if name == "flying"
                     else f"standing start to the last gate (start -> gate {n})")
            _print_segment(title, part, part["from_cache"], part["convergence"])
        if out is not None:
            print("wrote " + ", ".join(s["files"].values()))
    return 0 if ok else 1


def register(subparsers) -> None:
    from .common import bounded, bounds_text

    p = subparsers.add_parser("optimal", help="time-optimal reference laps (CasADi/IPOPT) of an airframe on a track",
                              description="Plan the time-optimal runs of TRACK by AIRFRAME: a point-mass warm start, "
                              "then the full rigid body with rotor lag, thrust and body-rate limits, a floor and "
                              "clearance from every gate pole and bar, checked between nodes by a fine "
                              "re-integration (constraint points added where a limit is exceeded). Two segments: "
                              "the flying lap (the last lap, timed from a pass of the start gate to the next) and the "
                              "standing start to the last gate, each solved again with twice the nodes to show "
                              "whether the time has converged.")
    p.add_argument("airframe", metavar="AIRFRAME", help="seed airframe (SY250), vehicle YAML, or CPC_QUAD")
    p.add_argument("track", metavar="TRACK", help="track name (square, split_s, ...) or YAML path")
    p.add_argument("--laps", type=bounded("optimal --laps"), default=None, metavar="N",
                   help=f"laps of the flying segment, {bounds_text('optimal --laps')} (default: the track's); "
                   "2 gives a lap entered at racing speed")
    p.add_argument("--nodes", type=bounded("optimal --nodes"), default=16, metavar="N",
                   help=f"shooting intervals per leg, {bounds_text('optimal --nodes')} (default 16)")
    p.add_argument("--floor", default=None, metavar="M", help="lowest height of the drone's centre, >= 0 m, or none: "
                   "no floor (default 0.5)")
    p.add_argument("--clearance", default=None, metavar="M", help="clearance beyond the drone's radius from every "
                   "gate pole and bar, >= 0 m (default 0.1)")
    p.add_argument("--gate-spheres", default=None, metavar="R", help="pass within R m of every gate centre, "
                   "R >= 0.001 m, instead of through the openings, with no poles or bars (the published Split-S "
                   "benchmark: 0.3; default: through the openings)")
    p.add_argument("--segment", choices=("both", "flying", "standing"), default="both",
                   help="which runs to plan: the flying lap, the standing start to the last gate, or both (default)")
    p.add_argument("--no-convergence", action="store_true", help="skip the re-solves with twice the nodes")
    p.add_argument("--out", default=None, metavar="DIR", help="write the trajectories (.npz), summary (.json), top "
                   "views (.png)")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.add_argument("--no-cache", action="store_true", help="solve even if a cached result exists (and store nothing)")
    p.set_defaults(func=cmd_optimal)
