"""Airframes: a frozen description (:mod:`.spec`), trimesh solids (:mod:`.geometry`) and the mass
properties computed from them (:mod:`.mass`). Units and frames: :mod:`racemj.conventions`."""

from .geometry import Part, component_meshes, frame_meshes, rotor_meshes
from .mass import (AssemblyMass, MassProperties, assembly_mass, combine, motor_positions_from_com,
                   parallel_axis)
from .spec import (AirframeSpec, Box, Component, Cylinder, FrameParams, MotorBody, PropBody,
                   airframe_from_dict, default_components, load_airframe_file, seed_airframe_names,
                   seed_airframe_path, validate_airframe)

__all__ = [
    "AirframeSpec", "AssemblyMass", "Box", "Component", "Cylinder", "FrameParams", "MassProperties",
    "MotorBody", "Part", "PropBody", "airframe_from_dict", "assembly_mass", "combine", "component_meshes",
    "default_components", "frame_meshes", "load_airframe_file", "motor_positions_from_com", "parallel_axis",
    "rotor_meshes", "seed_airframe_names", "seed_airframe_path", "validate_airframe",
]
