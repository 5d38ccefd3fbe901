"""One error type for everything a user can get wrong.

A :class:`RacemjError` carries a message that names the file, the key, the value and what is
allowed. The CLI prints it on one line and exits non-zero, without a traceback.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any


class RacemjError(Exception):
    """A user error: bad file, bad key, bad value, impossible configuration."""


def config_error(source: str | Path | None, key: str, value: Any, allowed: str) -> RacemjError:
    """Build the standard message ``<source>: <key> = <value>: <allowed>``.

    Args:
        source: the file (or other origin, e.g. "--laps") the value came from; None for code.
        key: the dotted key path, e.g. ``components.battery.mass_g``.
        value: the offending value as given.
        allowed: what would have been accepted, e.g. "a number > 0".
    """
    where = f"{source}: " if source is not None else ""
    return RacemjError(f"{where}{key} = {value!r}: {allowed}")
