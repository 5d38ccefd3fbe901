"""The registry of compiled models and gains: where a vehicle's MuJoCo model and tuned gains come from.

* Seed airframes: the committed ``models/<NAME>/scene.xml`` and ``gains.yaml``.
* User airframes: the model is generated in memory from the same builder; designed gains live in a
  per-user cache (:func:`user_cache_dir`), keyed by the content of the vehicle (never inside the package),
  one entry in :mod:`racemj.cache`'s format (provenance and checksum; a damaged entry is redesigned, never
  half-read). :func:`racemj.analysis.autogains.ensure_gains` designs them on first use.
"""

from __future__ import annotations

import hashlib
import json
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
    from ..cache import cache_root

    return cache_root()


def vehicle_digest(vehicle: Vehicle) -> str:
    """SHA-256 (hex) of a vehicle's content (airframe + propulsion as loaded, all SI values)."""
    text = json.dumps([asdict(vehicle.airframe), asdict(vehicle.propulsion)], sort_keys=True, default=repr)
    return hashlib.sha256(text.encode()).hexdigest()


def vehicle_key(vehicle: Vehicle) -> str:
    """Content hash of a vehicle (:func:`vehicle_digest`), 16 hex digits: the gains cache entry's name."""
    return vehicle_digest(vehicle)[:16]


def user_gains_dir() -> Path:
    """The folder of the designed-gains cache entries (:mod:`racemj.cache`)."""
    return user_cache_dir() / "gains"


def user_gains_path(vehicle: Vehicle) -> Path:
    """Where the designed gains of a user airframe are cached (the entry's YAML payload)."""
    return user_gains_dir() / f"{vehicle.name}-{vehicle_key(vehicle)}.yaml"


def _gains_code() -> str:
    # the design's version owns the cache's validity: a new design redoes the old entries
    from ..analysis.design import DESIGN_VERSION

    return DESIGN_VERSION


def _gains_inputs(vehicle: Vehicle) -> dict:
    return {"vehicle": vehicle_digest(vehicle)}


def read_cached_gains(vehicle: Vehicle, *, report: bool = True) -> CascadeGains | None:
    """A user airframe's cached gains if its entry is whole and current, else None (one warning line on stderr,
    unless not ``report``, for an entry that is there but not usable: it is then designed again and overwritten)."""
    import yaml

    from ..cache import read_entry, warn
    from ..control.gains import gains_from_dict
    from ..errors import RacemjError

    path = user_gains_path(vehicle)
    got = read_entry(path.parent, path.stem, kind="gains", inputs=_gains_inputs(vehicle), code=_gains_code(),
                     payload=(path.name,), report=report)
    if got is None:
        return None
    try:  # the checksum matched: only a file written wrong (not damaged later) can fail here
        return gains_from_dict(yaml.safe_load(got[path.name].read_text(encoding="utf-8")), source=path)
    except (OSError, UnicodeError, yaml.YAMLError, RacemjError) as exc:
        if report:
            warn(path, f"corrupt cache entry ({str(exc).splitlines()[0] if str(exc) else type(exc).__name__})")
        return None


def write_cached_gains(vehicle: Vehicle, gains: CascadeGains, header: str, made_by: str) -> Path:
    """Write a user airframe's gains into the cache (payload YAML with ``header`` comments, then its record)."""
    import yaml

    from ..cache import write_entry
    from ..control.gains import gains_to_dict

    path = user_gains_path(vehicle)
    text = "".join(f"# {line}".rstrip() + "\n" for line in header.splitlines())
    text += yaml.safe_dump(gains_to_dict(gains), sort_keys=False, default_flow_style=None, width=120)
    write_entry(path.parent, path.stem, kind="gains", inputs=_gains_inputs(vehicle), code=_gains_code(),
                files={path.name: text.encode()}, made_by=made_by)
    return path


def saved_gains(vehicle: Vehicle) -> CascadeGains | None:
    """The vehicle's designed gains (committed for a seed airframe, cached for a user one), or None."""
    if not vehicle.is_seed:
        return read_cached_gains(vehicle)
    path = model_dir(vehicle.name) / "gains.yaml"
    return load_gains(path) if path.is_file() else None


def gains_for(vehicle: Vehicle) -> CascadeGains:
    """Designed gains if there are any, else :data:`DEFAULT_GAINS` (tuned for SY250; see ``ensure_gains``)."""
    gains = saved_gains(vehicle)
    return gains if gains is not None else DEFAULT_GAINS
