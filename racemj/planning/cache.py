"""Planned runs cached by content: the airframe model, the track, the laps, the segment and the solver settings.

The folder is ``$RACEMJ_CACHE_DIR`` if set, else ``$XDG_CACHE_HOME/racemj/planning``, else
``~/.cache/racemj/planning`` — never inside the package. An entry is ``<key>.npz`` (the
trajectory) and ``<key>.json`` (the summary), each written atomically; the JSON is written last,
so an entry without one is ignored.
"""

from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path

from .trajectory import Trajectory, read_trajectory, write_summary, write_trajectory

CACHE_VERSION = 2
"""Bump when the formulation changes, so old entries are not reused (2: floor, pole and bar clearance,
limits between nodes, the independent check in the summary)."""


def cache_dir() -> Path:
    """The planner's cache folder (see the module docstring); not created here."""
    if os.environ.get("RACEMJ_CACHE_DIR"):
        return Path(os.environ["RACEMJ_CACHE_DIR"])
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "racemj" / "planning"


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


def load_cached(key: str, folder: Path | None = None) -> tuple[Trajectory, dict] | None:
    """The cached trajectory and summary for ``key``, or None."""
    folder = folder or cache_dir()
    js, npz = folder / f"{key}.json", folder / f"{key}.npz"
    if not (js.is_file() and npz.is_file()):
        return None
    try:
        return read_trajectory(npz), json.loads(js.read_text())
    except Exception:  # a damaged entry is a miss, solved again and overwritten
        return None


def store(key: str, traj: Trajectory, summary: dict, folder: Path | None = None) -> None:
    """Write an entry (trajectory first, then the summary that marks it complete)."""
    folder = folder or cache_dir()
    write_trajectory(folder / f"{key}.npz", traj)
    write_summary(folder / f"{key}.json", summary)
