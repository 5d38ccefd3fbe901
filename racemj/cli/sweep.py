"""``racemj sweep`` (airframes × tracks × gains × seeds, in parallel, resumable) and ``racemj report DIR``."""

from __future__ import annotations

import sys

from ..errors import RacemjError


def _int(value: str, flag: str) -> int:
    try:
        n = int(value)
    except (TypeError, ValueError):
        n = 0
    if n < 1:
        raise RacemjError(f"{flag} = {value!r}: an integer >= 1")
    return n


def cmd_sweep(args) -> int:
    from ..batch.sweep import expand_runs, run_sweep

    runs = expand_runs(args.airframes, args.tracks, laps=_int(args.laps, "--laps"), gains_files=args.gains or (),
                       seeds=_int(args.seeds, "--seeds"))
    jobs = _int(args.jobs, "--jobs") if args.jobs is not None else None
    res = run_sweep(runs, args.out, jobs=jobs, backend=args.backend, address=args.address,
                    progress=not args.quiet)
    print(f"{len(runs)} runs: {res.computed} flown, {res.skipped} already done, {len(res.failed)} not completed "
          f"({res.wall_s:.1f} s wall) → {res.csv_path}")
    for f in res.failed:
        print(f"  {f['run_id']}: {f['status']}{' — ' + f['error'] if f['error'] else ''}")
    if not args.no_report:
        from ..batch.report import build_report

        print(f"report: {build_report(res.out_dir)}")
    return 1 if any(f["status"] == "error" for f in res.failed) else 0


def cmd_report(args) -> int:
    from ..batch.report import build_report

    print(build_report(args.dir))
    return 0


def register(sub) -> None:
    p = sub.add_parser("sweep", help="fly airframes × tracks (× gains × seeds) in parallel into a results table",
                       description="Fly every airframe on every track, in parallel, resumably; writes "
                                   "OUT/runs/<run_id>/{summary.json,trace.parquet}, OUT/results.csv/.parquet and "
                                   "OUT/report.md. Seed 0 starts at the track's start pose; seed k >= 1 moves the "
                                   "start by up to ±0.1 m per axis.")
    p.add_argument("--airframes", nargs="+", default=["all"], metavar="A",
                   help="'all', seed names (comma-separated) or airframe YAML files (default: all)")
    p.add_argument("--tracks", nargs="+", default=["all"], metavar="T",
                   help="'all' or track names (comma-separated) or track files (default: all)")
    p.add_argument("--laps", default="1", help="laps per run (default 1)")
    p.add_argument("--gains", nargs="+", default=[], metavar="FILE", help="gains YAML files (one gain set each)")
    p.add_argument("--seeds", default="1", help="seeds per configuration, 0..N-1 (default 1: nominal start)")
    p.add_argument("-j", "--jobs", default=None, help="parallel workers (default: all cores; 1 = in process)")
    p.add_argument("--backend", choices=("local", "ray"), default="local",
                   help="local process pool, or Ray tasks (pip install 'racemj[cluster]')")
    p.add_argument("--address", default=None, help="Ray cluster address, e.g. ray://head:10001 (default: local Ray)")
    p.add_argument("--out", default="sweep", help="output folder (default ./sweep); re-running resumes")
    p.add_argument("--no-report", action="store_true", help="skip report.md and the figures")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=cmd_sweep)

    p = sub.add_parser("report", help="(re)build report.md and the figures of a sweep folder")
    p.add_argument("dir", help="sweep folder (with results.parquet)")
    p.set_defaults(func=cmd_report)


if __name__ == "__main__":  # pragma: no cover
    from . import main

    sys.exit(main(["sweep", *sys.argv[1:]]))
