"""``racemj bench``: step rates, observer cost per lap, sweep wall time on this machine (:mod:`racemj.bench`)."""

from __future__ import annotations

import json


def cmd_bench(args) -> int:
    from ..bench import bench_step, format_bench

    if args.batch and args.batch_only:
        res = {"airframe": args.airframe, "track": args.track}
    else:
        res = bench_step(args.airframe, args.track, steps=args.steps)
    if args.batch:
        from ..bench import bench_batch

        res.update(bench_batch(args.batch, args.airframe, args.track))
    if not args.no_observers and not (args.batch and args.batch_only):
        from ..bench import bench_observers

        res.update(bench_observers(args.airframe, args.track))
    if args.sweep:
        from ..batch.bench import bench_sweep

        res.update({f"sweep_{k}": v for k, v in bench_sweep().items()})
    print(json.dumps(res, indent=2) if args.json else format_bench(res))
    return 0


def register(sub) -> None:
    p = sub.add_parser("bench", help="benchmark the compiled step against bare mj_step",
                       description="Steps per second of bare mj_step, the open-loop propulsion step and the full stack "
                                   "(physics + controller + pilot + metrics), their ratio and the real-time factor; "
                                   "the wall time of one lap with no observer, a no-op observer and a rerun "
                                   "recording (what logging costs, and that it costs nothing when off); "
                                   "--sweep adds the wall time of the full 15 × 5 sweep.")
    from .common import bounded, bounds_text

    p.add_argument("--airframe", default="SY250", metavar="AIRFRAME", help="airframe to step and fly (default SY250)")
    p.add_argument("--track", default="square", metavar="TRACK", help="track of the one-lap timings (default square)")
    p.add_argument("--steps", type=bounded("bench --steps"), default=200_000, metavar="N",
                   help=f"physics steps per step-rate measurement, {bounds_text('bench --steps')} (default 200000)")
    p.add_argument("--sweep", action="store_true", help="also time the full 15 airframes × 5 tracks sweep")
    p.add_argument("--no-observers", action="store_true", help="skip the one-lap observer-cost measurement")
    p.add_argument("--batch", type=bounded("bench --batch"), metavar="N",
                   help=f"also time N drones ({bounds_text('bench --batch')}) stepped together on threads against "
                        "one alone (batch_speedup) and the Gymnasium env and vector env (env-steps/s) (default: no "
                        "batch measurement)")
    p.add_argument("--batch-only", action="store_true", help="with --batch: only the batch and env measurements")
    p.add_argument("--json", action="store_true", help="print the results as JSON")
    p.set_defaults(func=cmd_bench)
