"""Strict, safe YAML reading: unknown keys, wrong types and bad numbers name file and key."""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

import yaml

from .errors import RacemjError, config_error


def load_yaml(path: str | Path) -> dict:
    """Load a YAML mapping with ``yaml.safe_load``; malformed files raise :class:`RacemjError`."""
    path = Path(path)
    if path.is_dir():
        raise RacemjError(f"{path}: is a folder, not a YAML file")
    try:
        text = path.read_bytes().decode("utf-8")
    except OSError as exc:
        raise RacemjError(f"{path}: cannot read file ({exc.strerror})") from None
    except UnicodeDecodeError as exc:
        raise RacemjError(f"{path}: not a text (UTF-8) YAML file: undecodable byte at offset {exc.start}") from None
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        problem = getattr(exc, "problem", None) or str(exc)
        raise RacemjError(f"{path}: malformed YAML{where}: {problem}") from None
    if data is None:
        data = {}
    if not isinstance(data, dict):
        raise RacemjError(f"{path}: expected a mapping of keys at the top level, got {type(data).__name__}")
    return data


def check_keys(mapping: Mapping, allowed: Iterable[str], source: Any, prefix: str = "") -> None:
    """Reject keys not in ``allowed``, naming the file and the dotted key."""
    allowed = list(allowed)
    for key in mapping:
        if key not in allowed:
            raise config_error(source, f"{prefix}{key}", mapping[key], "unknown key; allowed keys: " + ", ".join(allowed))


def number(value: Any, source: Any, key: str, *, positive: bool = False, nonneg: bool = False,
           lo: float | None = None, hi: float | None = None) -> float:
    """Return ``value`` as a finite float, checking sign and range; errors name file and key."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise config_error(source, key, value, "a number")
    x = float(value)
    if not math.isfinite(x):
        raise config_error(source, key, value, "a finite number")
    if positive and x <= 0:
        raise config_error(source, key, value, "a number > 0")
    if nonneg and x < 0:
        raise config_error(source, key, value, "a number >= 0")
    if lo is not None and x < lo:
        raise config_error(source, key, value, f"a number >= {lo}")
    if hi is not None and x > hi:
        raise config_error(source, key, value, f"a number <= {hi}")
    return x


def vector(value: Any, n: int, source: Any, key: str) -> tuple[float, ...]:
    """Return ``value`` as a tuple of ``n`` finite floats."""
    if not isinstance(value, (list, tuple)) or len(value) != n:
        raise config_error(source, key, value, f"a list of {n} numbers")
    return tuple(number(v, source, f"{key}[{i}]") for i, v in enumerate(value))
