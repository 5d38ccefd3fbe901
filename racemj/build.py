"""Generate ``models/<NAME>/`` for a vehicle: ``drone.xml`` (with the hover keyframe) and ``scene.xml``."""

from __future__ import annotations

from pathlib import Path

import mujoco

from .airframe.mass import assembly_mass
from .mjcf import HoverKey, add_hover_key, build_spec, precise_xml, scene_spec_xml, write_model
from .sim.simulator import Simulator
from .vehicle import Vehicle


def generate_spec(vehicle: Vehicle) -> mujoco.MjSpec:
    """The vehicle's model spec with its ``hover`` keyframe solved on the model itself."""
    spec = build_spec(vehicle.airframe, assembly_mass(vehicle.airframe))
    model = mujoco.MjModel.from_xml_string(scene_spec_xml("drone.xml", vehicle.name),
                                           {"drone.xml": precise_xml(spec).encode()})
    sim = Simulator(vehicle, model=model)
    sim.reset()
    add_hover_key(spec, HoverKey(rotor_speed=sim.trim.rotor_speed, motor_torque=sim.trim.motor_torque))
    return spec


def build_model(vehicle: Vehicle, out_dir: Path) -> tuple[Path, Path]:
    """Write the vehicle's model files into ``out_dir`` (created); returns (drone.xml, scene.xml)."""
    spec = generate_spec(vehicle)
    return write_model(spec, Path(out_dir), vehicle.name)
