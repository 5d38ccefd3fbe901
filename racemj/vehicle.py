"""A vehicle = an airframe (geometry, masses) + its propulsion (motor, propeller, ESC, battery, drag).

Both come from one YAML file: the airframe keys at the top level and a ``propulsion:`` section.
The 15 seed airframes live in ``racemj/airframe/seed/``; any other file path works the same way.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from .airframe.spec import AirframeSpec, airframe_from_dict, seed_airframe_names, seed_airframe_path
from .errors import RacemjError
from .physics.params import PropulsionParams, propulsion_from_dict
from .yamlio import load_yaml


@dataclass(frozen=True)
class Vehicle:
    """An airframe and its propulsion, as loaded from one file (``source``)."""

    airframe: AirframeSpec
    propulsion: PropulsionParams
    source: Path | None = None

    @property
    def name(self) -> str:
        return self.airframe.name

    @property
    def is_seed(self) -> bool:
        """True for the 15 shipped airframes (their models are committed under ``models/``)."""
        return (self.source is not None and self.name in seed_airframe_names()
                and self.source.resolve() == seed_airframe_path(self.name).resolve())


def resolve_airframe(name_or_path: str | Path) -> Path:
    """Path of a seed airframe by name (case-insensitive) or of a user file; unknown → clear error."""
    text = str(name_or_path)
    names = seed_airframe_names()
    for name in names:
        if name.lower() == text.lower():
            return seed_airframe_path(name)
    path = Path(text)
    if path.is_dir():
        raise RacemjError(f"{path}: is a folder, not an airframe file (give a .yaml file or a seed name)")
    if path.suffix in (".yaml", ".yml") or path.exists():
        if not path.is_file():
            raise RacemjError(f"{path}: airframe file not found")
        return path
    raise RacemjError(f"unknown airframe {text!r}: known airframes are {', '.join(names)} (or give a .yaml file)")


def check_user_name(vehicle: Vehicle, flag: str, *, force: bool = False) -> None:
    """A user airframe may not take a seed airframe's name (its model and results would be mistaken for
    the seed's), unless ``force`` (``build --force --out DIR``)."""
    if vehicle.is_seed or force:
        return
    seeds = {n.lower(): n for n in seed_airframe_names()}
    if vehicle.name.lower() in seeds:
        raise RacemjError(f"{vehicle.source}: name = {vehicle.name!r}: the name of a seed airframe; give your "
                          f"airframe its own name (the seed names are {', '.join(seed_airframe_names())})")


def vehicle_from_dict(data: dict, source) -> Vehicle:
    """Split a vehicle mapping into its airframe and ``propulsion`` parts and validate both.

    Errors from the domain validators are re-raised with ``source`` (the file) in front.
    """
    data = dict(data)
    prop_data = data.pop("propulsion", None) or {}
    try:
        if not isinstance(prop_data, dict):
            raise RacemjError(f"propulsion = {prop_data!r}: a mapping of motor/propeller/esc/battery/drag sections")
        propulsion = propulsion_from_dict(prop_data, None)
        airframe = airframe_from_dict(data, None, propulsion.propeller.diameter)
    except RacemjError as exc:
        if source is None or str(exc).startswith(str(source)):
            raise
        raise RacemjError(f"{source}: {exc}") from None
    return Vehicle(airframe=airframe, propulsion=propulsion, source=Path(source) if source else None)


def load_vehicle(name_or_path: str | Path) -> Vehicle:
    """Load a seed airframe by name (``SY250``) or a user YAML file."""
    path = resolve_airframe(name_or_path)
    return vehicle_from_dict(load_yaml(path), path)
