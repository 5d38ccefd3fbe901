"""One error type for everything a user can get wrong.

A :class:`RacemjError` carries a message that names the file, the key, the value and what is
allowed. The CLI prints it on one line and exits non-zero, without a traceback.
"""

from __future__ import annotations

import reprlib
from pathlib import Path
from typing import Any

EXCERPT_CHARS = 60
"""At most this many characters of a value are quoted in a message: a huge value (a long string, a
deeply nested list) is cut with "…" instead of filling the terminal (issue 22)."""

_REPR = reprlib.Repr()
_REPR.maxlevel, _REPR.maxlist, _REPR.maxtuple, _REPR.maxdict = 3, 8, 8, 6
_REPR.maxstring = _REPR.maxother = _REPR.maxlong = EXCERPT_CHARS


def excerpt(value: Any, limit: int = EXCERPT_CHARS) -> str:
    """``repr(value)`` cut to ``limit`` characters with "…"; bounded in time and memory however large
    ``value`` is (reprlib stops at a few levels and items, so a nested list is never expanded in full)."""
    text = _REPR.repr(value)
    return text if len(text) <= limit else text[:limit - 1] + "…"


class RacemjError(Exception):
    """A user error: bad file, bad key, bad value, impossible configuration."""


def config_error(source: str | Path | None, key: str, value: Any, allowed: str) -> RacemjError:
    """Build the standard message ``<source>: <key> = <value>: <allowed>``.

    Args:
        source: the file (or other origin, e.g. "--laps") the value came from; None for code.
        key: the dotted key path, e.g. ``components.battery.mass_g``.
        value: the offending value as given (quoted as a short :func:`excerpt`).
        allowed: what would have been accepted, e.g. "a number > 0".
    """
    where = f"{source}: " if source is not None else ""
    key = str(key) if len(str(key)) <= 2 * EXCERPT_CHARS else str(key)[:2 * EXCERPT_CHARS - 1] + "…"
    return RacemjError(f"{where}{key} = {excerpt(value)}: {allowed}")
