"""Closed-loop requirements per loop group (rate, attitude, position, altitude), strict YAML.

Defaults: :data:`DEFAULT_REQUIREMENTS_FILE` (the position block is the paper's Table 3; the inner
loops' values are justified in that file's comments). Every user error raises
:class:`~racemj.errors.RacemjError` naming the file and the dotted key.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..errors import config_error
from ..yamlio import check_keys, load_yaml, number

DEFAULT_REQUIREMENTS_FILE = Path(__file__).with_name("requirements.yaml")
GROUPS = ("rate", "attitude", "position", "altitude")
"""Loop groups; a cascade loop belongs to one (see :func:`group_of`)."""
_RANGE_KEYS = ("rise_time_s", "settling_time_s", "overshoot_pct")
_LOOP_KEYS = ("design_step",) + _RANGE_KEYS + ("gain_margin_db_min", "phase_margin_deg_min")


def group_of(loop: str) -> str:
    """Requirement group of a cascade loop name (``rate_roll`` → ``rate``, ``pos_x`` → ``position`` ...)."""
    prefix = loop.split("_")[0]
    return {"rate": "rate", "att": "attitude", "pos": "position", "alt": "altitude"}[prefix]


@dataclass(frozen=True)
class LoopRequirements:
    """Requirements of one loop group; ranges are (min, max) with ±inf for no bound.

    Attributes:
        rise_time: 10–90 % rise time range, s.  settling_time: 2 % settling time range, s.
        overshoot: overshoot range, % of the step.  gain_margin_db: minimum gain margin, dB.
        phase_margin_deg: minimum phase margin, deg.
        design_step: reference step (rad/s, rad, m or m by group) for which the controller output must
            stay within its limits, so that the linear design is what flies.
    """

    rise_time: tuple[float, float]
    settling_time: tuple[float, float]
    overshoot: tuple[float, float]
    gain_margin_db: float
    phase_margin_deg: float
    design_step: float = 1.0
    step_unit: str = ""


STEP_UNITS = {"rate": "rad/s", "attitude": "rad", "position": "m", "altitude": "m"}
"""Unit of ``design_step`` per group (the loop's reference)."""


@dataclass(frozen=True)
class Requirements:
    """All loop groups and the bandwidth separation between nested loops (inner/outer ≥ ``separation_min``)."""

    loops: dict
    separation_min: float
    source: str = "defaults"

    def of(self, loop: str) -> LoopRequirements:
        return self.loops[group_of(loop)]


def _range(value: Any, source: Any, key: str) -> tuple[float, float]:
    if not (isinstance(value, (list, tuple)) and len(value) == 2):
        raise config_error(source, key, value, "a range [min, max] (null for no bound)")
    lo = -math.inf if value[0] is None else number(value[0], source, f"{key}[0]", nonneg=True)
    hi = math.inf if value[1] is None else number(value[1], source, f"{key}[1]", positive=True)
    if not lo < hi:
        raise config_error(source, key, list(value), "a range with min < max")
    return (max(lo, 0.0) if math.isfinite(lo) else 0.0, hi)


def requirements_from_dict(d: Any, source: Any = None) -> Requirements:
    """Build :class:`Requirements` from the YAML layout; every group and key must be present."""
    if not isinstance(d, dict):
        raise config_error(source, "requirements", d, "a mapping with separation_min and loops")
    check_keys(d, ("separation_min", "loops"), source)
    for key in ("separation_min", "loops"):
        if key not in d:
            raise config_error(source, key, None, "a required key")
    sep = number(d["separation_min"], source, "separation_min", positive=True)
    if sep < 1.0:
        raise config_error(source, "separation_min", sep, "a bandwidth ratio >= 1 (inner loops faster than outer)")
    loops_d = d["loops"]
    if not isinstance(loops_d, dict):
        raise config_error(source, "loops", loops_d, "a mapping of " + ", ".join(GROUPS))
    check_keys(loops_d, GROUPS, source, prefix="loops.")
    loops = {}
    for group in GROUPS:
        g = loops_d.get(group)
        key = f"loops.{group}"
        if not isinstance(g, dict):
            raise config_error(source, key, g, "a mapping of " + ", ".join(_LOOP_KEYS))
        check_keys(g, _LOOP_KEYS, source, prefix=key + ".")
        for k in _LOOP_KEYS:
            if k not in g:
                raise config_error(source, f"{key}.{k}", None, "a required key")
        rise = _range(g["rise_time_s"], source, f"{key}.rise_time_s")
        settle = _range(g["settling_time_s"], source, f"{key}.settling_time_s")
        over = _range(g["overshoot_pct"], source, f"{key}.overshoot_pct")
        if settle[1] <= rise[0]:
            raise config_error(source, f"{key}.settling_time_s", list(g["settling_time_s"]),
                               f"a maximum above the minimum rise time {rise[0]:g} s (settling comes after rising)")
        loops[group] = LoopRequirements(
            rise_time=rise, settling_time=settle, overshoot=over,
            gain_margin_db=number(g["gain_margin_db_min"], source, f"{key}.gain_margin_db_min", nonneg=True),
            phase_margin_deg=number(g["phase_margin_deg_min"], source, f"{key}.phase_margin_deg_min", nonneg=True),
            design_step=number(g["design_step"], source, f"{key}.design_step", positive=True),
            step_unit=STEP_UNITS[group])
    return Requirements(loops=loops, separation_min=sep, source=str(source) if source is not None else "defaults")


def load_requirements(path: str | Path | None = None) -> Requirements:
    """Load requirements from YAML (default: :data:`DEFAULT_REQUIREMENTS_FILE`)."""
    path = Path(path) if path is not None else DEFAULT_REQUIREMENTS_FILE
    return requirements_from_dict(load_yaml(path), source=path)


__all__ = ["DEFAULT_REQUIREMENTS_FILE", "GROUPS", "STEP_UNITS", "LoopRequirements", "Requirements", "group_of",
           "load_requirements", "requirements_from_dict"]
