"""What every subcommand shares: value parsers that name the flag, the value and what is allowed,
the run flags (``--laps``, ``--gains``, ``--pilot``, ``--timeout``), ``--quiet``, and the table printer.

Parsers are argparse ``type=`` functions: a bad value ends as ``racemj: error: argument --flag:
'value': what is allowed`` on one line, exit status 2 (see :class:`racemj.cli._Parser`).
Every count, rate, size and time a user types is checked against :data:`BOUNDS` by :func:`bounded`, before
anything is loaded or allocated, and each flag's ``--help`` shows its range (:func:`bounds_text`).
Nothing here imports more than the standard library, so ``racemj --help`` stays fast.
"""

from __future__ import annotations

import argparse
import math
import os
import sys
from dataclasses import dataclass

from ..errors import excerpt


@dataclass(frozen=True)
class Bound:
    """The range a number given on the command line must lie in (``lo``..``hi`` in ``unit``) and why."""

    lo: float
    hi: float
    unit: str
    why: str
    integer: bool = True
    lo_open: bool = False  # lo itself refused (a time > 0)
    hi_open: bool = False


BOUNDS: dict[str, Bound] = {
    "--laps": Bound(1, 1000, "laps", "more than any pack flies: a 1800 mAh 4S pack flies ~40 laps of square"),
    "--timeout": Bound(0, 24 * 3600, "s", "simulated time; a day of flight is more than any battery holds",
                       integer=False, lo_open=True),
    "fly --stick-rate": Bound(10, 1000, "Hz", "at most one stick sample per 1 ms physics step; RC links send "
                              "25 Hz or more", integer=False),
    "fly --angle-limit": Bound(0, 90, "deg", "roll/pitch at full stick in angle mode", integer=False,
                               lo_open=True, hi_open=True),
    "--jobs": Bound(1, 1024, "workers", "processes or Ray tasks at once"),
    "sweep --seeds": Bound(1, 1000, "seeds", "each seed flies every airframe x track once more"),
    "optimal --laps": Bound(1, 5, "laps", "the flying lap is the last one, entered at racing speed from lap 2 on; "
                            "each lap adds to the solve: 2 laps of split_s take ~7 min"),
    "optimal --nodes": Bound(2, 64, "nodes per leg", "16 converge within 0.3 %; the convergence check solves again "
                             "with twice as many"),
    "optimize --seed": Bound(0, 2**32 - 1, "", "numpy's seed range"),
    "optimize --pop": Bound(4, 10000, "candidates", "the problem file's optimizer.pop range"),
    "optimize --gen": Bound(1, 10000, "generations", "the problem file's optimizer.gen range"),
    "render --fps": Bound(1, 240, "fps", "frames of simulated time per second of video", integer=False),
    "render --duration": Bound(0, 24 * 3600, "s", "simulated time, as --timeout", integer=False, lo_open=True),
    "render --still-time": Bound(0, 24 * 3600, "s", "simulated time, as --timeout", integer=False),
    "bench --steps": Bound(1, 10_000_000, "steps", "10 M steps take ~40 s per measurement at 240 000 steps/s"),
    "bench --batch": Bound(1, 1024, "drones", "one MjData each, stepped on the machine's threads"),
}
"""Every bounded number of the command line: key ``--flag`` (the same on every command) or
``command --flag``. The one owner of these ranges; :func:`bounded` checks them, :func:`bounds_text` shows them."""


def _fmt(x: float) -> str:
    return str(int(x)) if float(x).is_integer() else f"{x:g}"


def bounds_text(key: str) -> str:
    """The range of ``BOUNDS[key]`` as shown in ``--help`` and errors, e.g. ``1-1000 laps``, ``> 0 and <= 86400 s``."""
    b = BOUNDS[key]
    unit = f" {b.unit}" if b.unit else ""
    if not (b.lo_open or b.hi_open):
        return f"{_fmt(b.lo)}-{_fmt(b.hi)}{unit}"
    return f"{'>' if b.lo_open else '>='} {_fmt(b.lo)} and {'<' if b.hi_open else '<='} {_fmt(b.hi)}{unit}"


def bounded(key: str):
    """The argparse ``type=`` function of ``BOUNDS[key]``: text → int or float inside the range, else one line
    ``'text': an integer 1-1000 laps (why)``."""
    b = BOUNDS[key]

    def parse(text: str) -> int | float:
        try:
            x = int(str(text).strip()) if b.integer else float(text)
        except (ValueError, OverflowError):
            x = math.nan
        ok = (math.isfinite(x) and (x > b.lo if b.lo_open else x >= b.lo)
              and (x < b.hi if b.hi_open else x <= b.hi))
        if not ok:
            kind = "an integer" if b.integer else "a number"
            raise argparse.ArgumentTypeError(f"{excerpt(text)}: {kind} {bounds_text(key)} ({b.why})")
        return x

    parse.__name__ = key.split()[-1].lstrip("-").replace("-", "_")
    parse.bound_key = key  # which range its --help must show (tests/test_cli_help.py)
    return parse


laps = bounded("--laps")
time_s = bounded("--timeout")


def number(text: str, what: str = "a number > 0") -> float:
    try:
        x = float(text)
    except ValueError:
        x = math.nan
    if not (math.isfinite(x) and x > 0):
        raise argparse.ArgumentTypeError(f"{excerpt(text)}: {what}")
    return x


def has_display() -> bool:
    """False on Linux with neither DISPLAY nor WAYLAND_DISPLAY set: no window (the rerun viewer) can open."""
    return not sys.platform.startswith("linux") or bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


def add_run_flags(p: argparse.ArgumentParser, *, laps_default: str = "the track file's",
                  many_gains: bool = False) -> None:
    """The flags of a flown run, the same on ``fly``, ``render`` and ``sweep`` (``many_gains``: a list)."""
    p.add_argument("--laps", type=laps, metavar="N",
                   help=f"laps to fly, {bounds_text('--laps')} (default: {laps_default})")
    if many_gains:
        p.add_argument("--gains", nargs="+", default=[], metavar="FILE",
                       help="controller gains YAML files, one gain set each (default: the model's tuned gains)")
    else:
        p.add_argument("--gains", metavar="FILE", help="controller gains YAML (default: the model's tuned gains)")
    if many_gains:
        p.add_argument("--pilot", metavar="PILOTS", help="comma list of pilots: paper, limit, optimal, envelope or "
                                                          "pilot parameter YAML files (default: paper)")
    else:
        p.add_argument("--pilot", metavar="PILOT", help="paper (default: racemj/guidance/default_pilot.yaml), limit "
                                                        "(its racing line at the airframe's limits, a few seconds of "
                                                        "search), optimal (tracks the time-optimal plan), envelope "
                                                        "(the reactive pilot at the airframe's envelope) or a pilot "
                                                        "parameter file .yaml/.yml")
    p.add_argument("--timeout", type=time_s, metavar="S",
                   help=f"simulated-time limit, {bounds_text('--timeout')} (default: 20 s + the laps at 3 m/s)")


def add_quiet(p: argparse.ArgumentParser) -> None:
    p.add_argument("-q", "--quiet", action="store_true", help="no progress bars or notices on stderr")


def table(rows: list[list], header: list[str], *, max_width: int = 100, left_last: bool = False) -> str:
    """A right-aligned text table (``left_last``: the last column left-aligned, for text); the last
    column is cut with "…" so that lines fit ``max_width`` characters."""
    cells = [header] + [[str(c) for c in r] for r in rows]
    widths = [max(len(r[i]) for r in cells) for i in range(len(header))]
    fixed = sum(widths[:-1]) + 2 * (len(widths) - 1)
    last = max(len(header[-1]), min(widths[-1], max_width - fixed))
    widths[-1] = last

    def line(r):
        text = r[-1] if len(r[-1]) <= last else r[-1][:last - 1] + "…"
        return "  ".join([c.rjust(w) for c, w in zip(r[:-1], widths[:-1])] + [text.ljust(last) if left_last else text.rjust(last)]).rstrip()

    lines = [line(r) for r in cells]
    lines.insert(1, "  ".join("-" * w for w in widths))
    return "\n".join(lines)
