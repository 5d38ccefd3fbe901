"""Planned runs cached by content: the airframe model, the track, the laps, the segment and the solver settings.

The folder is ``$RACEMJ_CACHE_DIR`` if set, else ``$XDG_CACHE_HOME/racemj/planning``, else
``~/.cache/racemj/planning`` — never inside the package. An entry is ``<key>.npz`` (the
trajectory) and ``<key>.json`` (the summary), each written atomically, and their provenance record written
last (:mod:`racemj.cache`: the key, the planner version, each file's checksum); an entry that is damaged,
cut short or made by another planner version is reported in one warning line and solved again.
"""

from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path

from .trajectory import Trajectory, read_trajectory, write_summary, write_trajectory

CACHE_VERSION = 3
"""Bump when the formulation changes, so old entries are not reused (2: floor, pole and bar clearance,
limits between nodes, the independent check in the summary; 3: entries carry a provenance record)."""
CODE = f"planner v{CACHE_VERSION}"
"""The code version an entry's record names (:mod:`racemj.cache`)."""


def cache_dir() -> Path:
    """The planner's cache folder (see the module docstring); not created here."""
    from ..cache import ENV, cache_root

    # $RACEMJ_CACHE_DIR holds plans at its top (as it always has); the default cache keeps them in planning/
    return cache_root() if os.environ.get(ENV) else cache_root() / "planning"


def track_data(track) -> dict:
    """What of a track the planner uses, JSON-ready (the cache key's track part)."""
    return {"waypoints_W": track.waypoints_W.tolist(), "start_W": track.start_position_W.tolist(),
            "start_yaw": float(track.start_yaw),
            "gates": [[g.waypoint, g.center_W.tolist(), g.yaw, g.width, g.height, g.pole_radius, g.pole_height]
                      for g in track.gates]}


def cache_key(model, track, laps: int, settings, segment: str = "flying") -> str:
    """SHA-256 of the model's physical fields, the track's geometry, the laps, the segment and the settings."""
    blob = json.dumps({"version": CACHE_VERSION, "model": model.content_hash(), "track": track_data(track),
                       "laps": int(laps), "segment": segment, "settings": settings.as_dict()}, sort_keys=True)
    return hashlib.sha256(blob.encode()).hexdigest()


def _payload(key: str) -> tuple[str, str]:
    return f"{key}.npz", f"{key}.json"


def load_cached(key: str, folder: Path | None = None) -> tuple[Trajectory, dict] | None:
    """The cached trajectory and summary for ``key``, or None (a damaged entry: after one warning line)."""
    from ..cache import read_entry, warn
    from ..errors import RacemjError

    folder = folder or cache_dir()
    npz, js = _payload(key)
    got = read_entry(folder, key, kind="plan", inputs=key, code=CODE, payload=(npz, js))
    if got is None:
        return None
    try:  # the checksums matched: only an entry written wrong fails here
        return read_trajectory(got[npz]), json.loads(got[js].read_text())
    except (OSError, ValueError, RacemjError) as exc:
        warn(got[npz], f"corrupt cache entry ({type(exc).__name__})")
        return None


def store(key: str, traj: Trajectory, summary: dict, folder: Path | None = None) -> None:
    """Write an entry: trajectory and summary, then the record that vouches for both."""
    from ..cache import seal_entry, unseal

    folder = folder or cache_dir()
    npz, js = _payload(key)
    unseal(folder, key)
    write_trajectory(folder / npz, traj)
    write_summary(folder / js, summary)
    seal_entry(folder, key, kind="plan", inputs=key, code=CODE, payload=(npz, js), made_by="the planner")
