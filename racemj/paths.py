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
INSTALLED = MODELS_DIR == _DATA / "models"
"""True when racemj runs from an installed wheel: then nothing is ever written inside the package."""


def seed_models_dir(what: str) -> Path:
    """Where ``what`` (``build``, ``design --save``) writes a seed airframe's model: racemj's own
    ``models/`` in a source checkout (the committed files); an installed package is read-only, so
    there it is ``./models`` of the working directory."""
    return Path("models") if INSTALLED else MODELS_DIR


def user_models_dir(out: str | Path | None, flag: str = "--out") -> Path:
    """The folder for models of user airframe files: ``out``, else ``./models`` of the working directory,
    unless that is racemj's own ``models/`` (the shipped models are read-only)."""
    from .errors import RacemjError

    root = Path(out) if out else Path("models")
    try:
        own = root.resolve() == MODELS_DIR.resolve()
    except OSError:
        own = False
    if own:
        where = f"{flag} {root}" if out else "./models (the default)"
        raise RacemjError(f"{where}: is racemj's own models folder, which holds only the seed airframes; "
                          "give --out DIR for your airframes")
    return root
