"""The registry of compiled models and gains: where a vehicle's MuJoCo model and tuned gains come from.

* Seed airframes: the committed ``models/<NAME>/scene.xml`` and ``gains.yaml``.
* User airframes: the model is generated in memory from the same builder; designed gains live in a
  per-user cache (:func:`user_cache_dir`), keyed by the content of the vehicle (never inside the package).
  :func:`racemj.analysis.autogains.ensure_gains` designs them on first use.
"""

from __future__ import annotations

import hashlib
import json
import os
from dataclasses import asdict
from pathlib import Path

import mujoco

from ..control.gains import DEFAULT_GAINS, CascadeGains, load_gains
from ..paths import MODELS_DIR
from ..vehicle import Vehicle


def model_dir(name: str) -> Path:
    """Folder of a shipped generated model, ``models/<NAME>``."""
    return MODELS_DIR / name


def compile_model(vehicle: Vehicle) -> mujoco.MjModel:
    """The vehicle's MuJoCo model with its scene: the committed files for a seed airframe,
    otherwise generated in memory from the same builder (same result, see tests)."""
    from ..airframe.mass import assembly_mass
    from ..mjcf import build_spec, precise_xml, scene_spec_xml

    scene = model_dir(vehicle.name) / "scene.xml"
    if vehicle.is_seed and scene.is_file():
        return mujoco.MjModel.from_xml_path(str(scene))
    spec = build_spec(vehicle.airframe, assembly_mass(vehicle.airframe))
    drone_xml = precise_xml(spec)
    return mujoco.MjModel.from_xml_string(scene_spec_xml("drone.xml", vehicle.name), {"drone.xml": drone_xml.encode()})


def user_cache_dir() -> Path:
    """Per-user cache folder: ``$RACEMJ_CACHE_DIR``, else ``$XDG_CACHE_HOME/racemj``, else ``~/.cache/racemj``."""
    env = os.environ.get("RACEMJ_CACHE_DIR")
    if env:
        return Path(env)
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "racemj"


def vehicle_key(vehicle: Vehicle) -> str:
    """Content hash of a vehicle (airframe + propulsion as loaded, all SI values), 16 hex digits."""
    text = json.dumps([asdict(vehicle.airframe), asdict(vehicle.propulsion)], sort_keys=True, default=repr)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def user_gains_path(vehicle: Vehicle) -> Path:
    """Where the designed gains of a user airframe are cached."""
    return user_cache_dir() / "gains" / f"{vehicle.name}-{vehicle_key(vehicle)}.yaml"


def saved_gains(vehicle: Vehicle) -> CascadeGains | None:
    """The vehicle's designed gains (committed for a seed airframe, cached for a user one), or None."""
    path = model_dir(vehicle.name) / "gains.yaml" if vehicle.is_seed else user_gains_path(vehicle)
    return load_gains(path) if path.is_file() else None


def gains_for(vehicle: Vehicle) -> CascadeGains:
    """Designed gains if there are any, else :data:`DEFAULT_GAINS` (tuned for SY250; see ``ensure_gains``)."""
    gains = saved_gains(vehicle)
    return gains if gains is not None else DEFAULT_GAINS
