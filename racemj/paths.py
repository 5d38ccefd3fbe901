"""Where the shipped models, tracks and airframe files live (source checkout or installed wheel)."""

from __future__ import annotations

from pathlib import Path

PACKAGE_DIR = Path(__file__).resolve().parent
_DATA = PACKAGE_DIR / "_data"  # a wheel carries models/ and tracks/ here (pyproject force-include)
REPO_DIR = PACKAGE_DIR.parent


def _resource(name: str) -> Path:
    installed = _DATA / name
    return installed if installed.is_dir() else REPO_DIR / name


MODELS_DIR = _resource("models")
TRACKS_DIR = _resource("tracks")
AIRFRAMES_DIR = PACKAGE_DIR / "airframe" / "seed"
