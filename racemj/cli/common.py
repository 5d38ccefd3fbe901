"""What every subcommand shares: value parsers that name the flag, the value and what is allowed,
the run flags (``--laps``, ``--gains``, ``--pilot``, ``--timeout``), ``--quiet``, and the table printer.

Parsers are argparse ``type=`` functions: a bad value ends as ``racemj: error: argument --flag:
'value': what is allowed`` on one line, exit status 2 (see :class:`racemj.cli._Parser`).
Nothing here imports more than the standard library, so ``racemj --help`` stays fast.
"""

from __future__ import annotations

import argparse
import math

MAX_LAPS = 1000
"""More laps than any pack can fly (a 1800 mAh 4S pack flies ~40 laps of ``square``)."""
MAX_TIMEOUT_S = 24 * 3600.0
"""Simulated-time limit, s: a day of flight is more than any battery holds."""


def positive_int(text: str, *, hi: int | None = None) -> int:
    try:
        n = int(str(text).strip())
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r}: an integer >= 1") from None
    if n < 1 or (hi is not None and n > hi):
        raise argparse.ArgumentTypeError(f"{text!r}: an integer from 1 to {hi}" if hi else f"{text!r}: an integer >= 1")
    return n


def laps(text: str) -> int:
    return positive_int(text, hi=MAX_LAPS)


def seconds(text: str, *, allow_zero: bool = False, hi: float | None = MAX_TIMEOUT_S) -> float:
    """A finite time in seconds, > 0 (or >= 0), at most ``hi``."""
    try:
        x = float(text)
    except ValueError:
        x = math.nan
    ok = math.isfinite(x) and (x >= 0 if allow_zero else x > 0) and (hi is None or x <= hi)
    if not ok:
        low = ">= 0" if allow_zero else "> 0"
        raise argparse.ArgumentTypeError(f"{text!r}: a time in seconds {low}" + (f" and <= {hi:g}" if hi else ""))
    return x


def time_s(text: str) -> float:
    return seconds(text)


def time_or_zero_s(text: str) -> float:
    return seconds(text, allow_zero=True)


def number(text: str, what: str = "a number > 0") -> float:
    try:
        x = float(text)
    except ValueError:
        x = math.nan
    if not (math.isfinite(x) and x > 0):
        raise argparse.ArgumentTypeError(f"{text!r}: {what}")
    return x


def add_run_flags(p: argparse.ArgumentParser, *, laps_default: str = "the track file's",
                  many_gains: bool = False) -> None:
    """The flags of a flown run, the same on ``fly``, ``render`` and ``sweep`` (``many_gains``: a list)."""
    p.add_argument("--laps", type=laps, metavar="N", help=f"laps to fly, 1-{MAX_LAPS} (default: {laps_default})")
    if many_gains:
        p.add_argument("--gains", nargs="+", default=[], metavar="FILE",
                       help="controller gains YAML files, one gain set each (default: the model's tuned gains)")
    else:
        p.add_argument("--gains", metavar="FILE", help="controller gains YAML (default: the model's tuned gains)")
    if many_gains:
        p.add_argument("--pilot", metavar="PILOTS", help="comma list of pilots: paper, limit, optimal or pilot "
                                                          "parameter YAML files (default: paper)")
    else:
        p.add_argument("--pilot", metavar="PILOT", help="paper (default: racemj/guidance/default_pilot.yaml), limit "
                                                        "(limits from the airframe), optimal (tracks the time-optimal "
                                                        "plan) or a pilot parameter file .yaml/.yml")
    p.add_argument("--timeout", type=time_s, metavar="S",
                   help="simulated-time limit, s, > 0 (default: 20 s + the laps at 3 m/s)")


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
