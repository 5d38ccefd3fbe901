"""Mass, centre of mass and inertia of an airframe, from its trimesh solids.

Every part's mass properties come from trimesh (``mesh.density = mass / volume``), the assembly's
from parallel-axis sums (:func:`combine`). These are the only mass numbers in racemj: the MJCF
writer copies them into the model's inertials.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np
import trimesh

from .geometry import Part, component_parts, frame_parts, rotor_parts
from .spec import AirframeSpec


@dataclass(frozen=True, eq=False)
class MassProperties:
    """Rigid-body mass properties.

    Attributes:
        mass: kg.
        com_B: centre of mass in B, (3,), m.
        inertia_B: inertia tensor about the centre of mass, axes of B, (3, 3), kg·m².
    """

    mass: float
    com_B: np.ndarray
    inertia_B: np.ndarray

    def __post_init__(self):
        com = np.array(self.com_B, dtype=float).reshape(3)
        inertia = np.array(self.inertia_B, dtype=float).reshape(3, 3)
        inertia = 0.5 * (inertia + inertia.T)  # symmetric by definition; removes round-off
        com.setflags(write=False)
        inertia.setflags(write=False)
        object.__setattr__(self, "mass", float(self.mass))
        object.__setattr__(self, "com_B", com)
        object.__setattr__(self, "inertia_B", inertia)

    def principal(self) -> tuple[np.ndarray, np.ndarray]:
        """Principal moments (3,), ascending, kg·m², and axes as columns of a (3, 3) rotation."""
        moments, axes = np.linalg.eigh(self.inertia_B)
        if np.linalg.det(axes) < 0:
            axes[:, 2] *= -1
        return moments, axes

    def inertia_about(self, point_B) -> np.ndarray:
        """Inertia tensor about ``point_B`` (3,), axes of B, kg·m² (parallel-axis theorem)."""
        return parallel_axis(self.inertia_B, self.mass, np.asarray(point_B, float) - self.com_B)


def parallel_axis(inertia_com: np.ndarray, mass: float, d: np.ndarray) -> np.ndarray:
    """Inertia about a point displaced by ``d`` from the centre of mass.

    ``I_P = I_com + m (|d|² E − d dᵀ)``; inertia in kg·m², mass in kg, d (3,) in m.
    """
    d = np.asarray(d, float)
    return np.asarray(inertia_com, float) + mass * (float(d @ d) * np.eye(3) - np.outer(d, d))


def combine(parts: Iterable[MassProperties]) -> MassProperties:
    """Mass properties of rigidly joined parts: ``m = Σ m_i``, ``c = Σ m_i c_i / m``,
    ``I = Σ [I_i + m_i (|d_i|² E − d_i d_iᵀ)]`` with ``d_i = c_i − c``."""
    parts = list(parts)
    mass = sum(p.mass for p in parts)
    com = sum(p.mass * p.com_B for p in parts) / mass
    inertia = sum(parallel_axis(p.inertia_B, p.mass, p.com_B - com) for p in parts)
    return MassProperties(mass, com, inertia)


def mesh_mass_properties(mesh: trimesh.Trimesh, mass: float) -> MassProperties:
    """Mass properties of ``mesh`` (watertight, m) with ``mass`` (kg) spread uniformly over it."""
    if not mesh.is_watertight or mesh.volume <= 0:
        raise ValueError("mass properties need a watertight mesh with positive volume")
    m = mesh.copy()
    m.density = mass / m.volume
    return MassProperties(mass, m.center_mass, m.moment_inertia)


def part_mass_properties(part: Part) -> MassProperties:
    """Mass properties of one :class:`~racemj.airframe.geometry.Part`."""
    return mesh_mass_properties(part.mesh, part.mass)


def axisymmetric(mp: MassProperties, axis_xy) -> MassProperties:
    """Average ``mp`` over rotations about the z_B axis through ``axis_xy`` (2,), m.

    Puts the centre of mass on the axis and sets Ixx = Iyy = their mean, Ixy = Ixz = Iyz = 0:
    exactly the rotor's mass properties averaged over its angle, and what a hinge body needs so
    that the model does not depend on the rotor angle. For our rotors (coaxial cylinders) it only
    removes round-off.
    """
    com = np.array([axis_xy[0], axis_xy[1], mp.com_B[2]])
    i = mp.inertia_B
    t = 0.5 * (i[0, 0] + i[1, 1])
    return MassProperties(mp.mass, com, np.diag([t, t, i[2, 2]]))


@dataclass(frozen=True, eq=False)
class AssemblyMass:
    """Mass properties of an airframe split the way the MJCF needs them.

    Attributes:
        frame: everything that does not spin (plates, arms, standoffs, stators, components).
        rotors: per motor (motor order) the rotating part, bell + propeller; centre of mass on
            the motor axis, inertia axisymmetric about it.
        total: frame + rotors.
        dry: total without the battery.
        parts: every part by name (``bottom_plate``, ``arm1``, ``standoff1``, ``battery``,
            ``motor1_stator``, ``rotor1_bell``, ``rotor1_prop``, …).
    """

    frame: MassProperties
    rotors: tuple[MassProperties, ...]
    total: MassProperties
    dry: MassProperties
    parts: dict[str, MassProperties]

    def rotor_inertia_axial(self) -> np.ndarray:
        """Each rotor's inertia about its spin axis (4,), kg·m²."""
        return np.array([r.inertia_B[2, 2] for r in self.rotors])


def assembly_mass(spec: AirframeSpec) -> AssemblyMass:
    """Mass properties of ``spec``: carbon parts density × volume, components mass / volume."""
    fixed = {p.name: part_mass_properties(p) for p in frame_parts(spec) + component_parts(spec)}
    parts = dict(fixed)
    rotors = []
    for p_B, solids in zip(spec.motor_positions_B(), rotor_parts(spec)):
        mps = [part_mass_properties(s) for s in solids]
        parts.update({s.name: mp for s, mp in zip(solids, mps)})
        rotors.append(axisymmetric(combine(mps), p_B[:2]))
    frame = combine(fixed.values())
    total = combine([frame, *rotors])
    dry = combine([mp for name, mp in fixed.items() if name != "battery"] + rotors)
    return AssemblyMass(frame=frame, rotors=tuple(rotors), total=total, dry=dry, parts=parts)


def motor_positions_from_com(spec: AirframeSpec, mass: AssemblyMass | None = None) -> np.ndarray:
    """Motor base centres relative to the total centre of mass (4, 3), m, motor order."""
    mass = assembly_mass(spec) if mass is None else mass
    return spec.motor_positions_B() - mass.total.com_B
