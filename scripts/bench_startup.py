"""Quick-start benchmark (issue 12): wall time of the commands a new user runs first, as subprocesses.

    python scripts/bench_startup.py            # help, fly, no-op sweep re-run, design
    python scripts/bench_startup.py --quick    # help and fly only

Targets on the 2-core reference machine, warm numba cache: ``racemj --help`` and ``racemj fly --help``
< 0.5 s; ``racemj fly SY250 square`` < 1.5 s; a no-op re-run of the full 75-run sweep < 3 s;
``design SY250`` < 10 s, with ``--plots`` < 20 s. Best of N runs (other work on the machine adds noise).
A benchmark, not a test: it prints numbers and never fails.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def wall(argv: list[str], cwd: Path, repeat: int) -> float:
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        subprocess.run([sys.executable, "-m", "racemj", *argv], cwd=cwd, env=env, check=False,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        best = min(best, time.perf_counter() - t0)
    return best


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="only --help and fly")
    ap.add_argument("--repeat", type=int, default=3, help="runs per command, best kept (default 3)")
    ap.add_argument("--json", action="store_true", help="print the results as JSON")
    args = ap.parse_args()
    res = {}
    with tempfile.TemporaryDirectory() as tmp:
        cwd = Path(tmp)
        wall(["fly", "-q", "--out", "warm"], cwd, 1)  # warm the numba cache and the OS file cache
        res["help_s"] = wall(["--help"], cwd, args.repeat)
        res["fly_help_s"] = wall(["fly", "--help"], cwd, args.repeat)
        res["fly_SY250_square_s"] = wall(["fly", "SY250", "square", "-q", "--out", "run"], cwd, args.repeat)
        if not args.quick:
            wall(["sweep", "-q", "--out", "sw"], cwd, 1)  # the full 75-run sweep, once
            res["sweep_noop_rerun_s"] = wall(["sweep", "-q", "--out", "sw"], cwd, args.repeat)
            res["design_SY250_s"] = wall(["design", "SY250", "-q"], cwd, 1)
            res["design_SY250_plots_s"] = wall(["design", "SY250", "-q", "--plots", "plots"], cwd, 1)
    targets = {"help_s": 0.5, "fly_help_s": 0.5, "fly_SY250_square_s": 1.5, "sweep_noop_rerun_s": 3.0,
               "design_SY250_s": 10.0, "design_SY250_plots_s": 20.0}
    if args.json:
        print(json.dumps(res, indent=2))
    else:
        for k, v in res.items():
            print(f"{k:<22} {v:7.2f} s   (target < {targets[k]:g} s{'' if v < targets[k] else ', MISSED'})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
