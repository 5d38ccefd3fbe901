"""Trimesh solids of an airframe, in B (metres), each watertight.

Parts carry their mass so :mod:`racemj.airframe.mass` can turn them into mass properties:
carbon parts weigh density × volume, standoffs are aluminium, components and motors have a given
mass spread uniformly over their solid.

Arms without double counting: each arm is a box from the frame centre to one motor radius
beyond its motor axis, clipped to its *angular cell* — the wedge between the bisectors of the
angles to its neighbouring arms. Where two arm boxes overlap near the centre, the overlap lies in
one cell only, and inside that cell it is covered by that cell's own arm box (for a point p in
cell k, the angle to arm k is the smallest and below 90°, so its distance to arm k's centre line is
smaller than to any other arm's), so the four clipped pieces tile the union of the four boxes
exactly, each piece is convex and the volume is counted once. No boolean library is needed.
Plates lie above and below the arm layer, standoffs between the plates, so nothing else overlaps
except the standoffs where an arm happens to pass a plate corner (only for arms within ~15° of
the x axis, i.e. none of the seed frames).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..interrupts import deferred_interrupt

with deferred_interrupt():  # trimesh drops a Ctrl-C that lands in its (many) guarded imports of scipy and others
    import trimesh

from .spec import BELL_START_FRACTION, STATOR_RADIUS_FRACTION, AirframeSpec, Box, Component

CYLINDER_SECTIONS = 64
"""Facets of every cylinder. A regular polygon's inertia is isotropic in its plane, so the
polygonal cylinders keep Ixx = Iyy exactly. Masses are given (or density × the polygon's volume),
and a 64-gon's polar inertia per unit mass is (2 + cos(2π/64))/3 = 0.9984 of a true circle's."""


@dataclass(frozen=True)
class Part:
    """A solid with its mass: ``mesh`` in B, m; ``mass`` in kg."""

    name: str
    mesh: trimesh.Trimesh
    mass: float


def box_mesh(size, centre) -> trimesh.Trimesh:
    """Box with full edge lengths ``size`` (3,) along B, centred at ``centre`` (3,), m."""
    m = trimesh.creation.box(extents=np.asarray(size, float))
    m.apply_translation(np.asarray(centre, float))
    return m


def cylinder_mesh(radius: float, length: float, centre) -> trimesh.Trimesh:
    """Solid cylinder, axis along z_B, centred at ``centre`` (3,), m."""
    m = trimesh.creation.cylinder(radius=radius, height=length, sections=CYLINDER_SECTIONS)
    m.apply_translation(np.asarray(centre, float))
    return m


def _clip(poly: np.ndarray, normal: np.ndarray) -> np.ndarray:
    """Clip a convex polygon (n, 2) to the half-plane normal · p ≥ 0 (Sutherland–Hodgman)."""
    out = []
    d = poly @ normal
    for i in range(len(poly)):
        j = (i + 1) % len(poly)
        if d[i] >= 0:
            out.append(poly[i])
        if (d[i] >= 0) != (d[j] >= 0):
            t = d[i] / (d[i] - d[j])
            out.append(poly[i] + t * (poly[j] - poly[i]))
    return np.array(out)


def arm_footprint(spec: AirframeSpec, j: int) -> np.ndarray:
    """Outline (n, 2) in the xy plane of arm j (index 0..3, motor order), m, counter-clockwise.

    The arm box from the frame centre to one motor radius beyond the motor axis (the arm carries
    the motor's whole footprint), clipped to the arm's angular cell (see the module docstring).
    """
    ang = spec.arm_angles()
    lam = spec.arm_lengths[j]
    w = spec.frame.arm_width
    u = np.array([np.cos(ang[j]), np.sin(ang[j])])
    n = np.array([-u[1], u[0]])
    end = lam + spec.motor.radius
    rect = np.array([0.5 * w * -n, end * u - 0.5 * w * n, end * u + 0.5 * w * n, 0.5 * w * n])
    # Neighbours by angle: bisector towards the next arm counter-clockwise and the previous one.
    order = np.argsort(ang)
    k = int(np.where(order == j)[0][0])
    nxt, prv = ang[order[(k + 1) % 4]], ang[order[(k - 1) % 4]]
    gap_next = (nxt - ang[j]) % (2 * np.pi)
    gap_prev = (ang[j] - prv) % (2 * np.pi)
    b_next = ang[j] + 0.5 * gap_next
    b_prev = ang[j] - 0.5 * gap_prev
    # Keep points clockwise of the next bisector and counter-clockwise of the previous one.
    poly = _clip(rect, np.array([np.sin(b_next), -np.cos(b_next)]))
    poly = _clip(poly, np.array([-np.sin(b_prev), np.cos(b_prev)]))
    return poly


def _prism(outline: np.ndarray, z0: float, z1: float) -> trimesh.Trimesh:
    """Convex prism over a convex outline (n, 2) between heights z0 < z1, m."""
    pts = np.vstack([np.column_stack([outline, np.full(len(outline), z)]) for z in (z0, z1)])
    return trimesh.convex.convex_hull(pts)


def frame_parts(spec: AirframeSpec) -> list[Part]:
    """Plates, arms (carbon, density × volume) and four standoffs (aluminium), each convex."""
    f = spec.frame
    half_t = 0.5 * f.arm_thickness
    parts = []
    bottom = box_mesh((f.plate_length, f.plate_width, f.bottom_plate_thickness),
                      (0, 0, -half_t - 0.5 * f.bottom_plate_thickness))
    top = box_mesh((f.plate_length, f.plate_width, f.top_plate_thickness),
                   (0, 0, f.top_plate_bottom_z + 0.5 * f.top_plate_thickness))
    parts.append(Part("bottom_plate", bottom, f.density * bottom.volume))
    parts.append(Part("top_plate", top, f.density * top.volume))
    for j in range(4):
        arm = _prism(arm_footprint(spec, j), -half_t, half_t)
        parts.append(Part(f"arm{j + 1}", arm, f.density * arm.volume))
    length = f.top_plate_bottom_z + half_t  # from the bottom plate to the top plate
    zc = -half_t + 0.5 * length
    for k, (x, y) in enumerate(f.standoff_positions_xy()):
        standoff = cylinder_mesh(0.5 * f.standoff_diameter, length, (x, y, zc))
        parts.append(Part(f"standoff{k + 1}", standoff, f.standoff_density * standoff.volume))
    return parts


def component_mesh(c: Component) -> trimesh.Trimesh:
    """The solid of a component, in B."""
    if isinstance(c.shape, Box):
        return box_mesh(c.shape.size, c.position_B)
    return cylinder_mesh(c.shape.radius, c.shape.length, c.position_B)


def component_parts(spec: AirframeSpec) -> list[Part]:
    """Components and the four motor stators (the non-rotating motor parts)."""
    parts = [Part(c.name, component_mesh(c), c.mass) for c in spec.components]
    m = spec.motor
    for j, p in enumerate(spec.motor_positions_B()):
        stator = cylinder_mesh(STATOR_RADIUS_FRACTION * m.radius, m.height, p + [0, 0, 0.5 * m.height])
        parts.append(Part(f"motor{j + 1}_stator", stator, m.stator_mass))
    return parts


def rotor_parts(spec: AirframeSpec) -> list[list[Part]]:
    """Per motor, the rotating solids: the bell and the equivalent propeller disc.

    Bell: solid cylinder of the motor radius from ``BELL_START_FRACTION`` of the motor height to
    its top. Propeller: uniform disc of radius D/√6 (same spin-axis inertia as a D-long rod,
    m D²/12) and thickness ``prop.thickness`` on top of the bell. Both are centred on the motor
    axis, so the rotor is axisymmetric about it.
    """
    m, pr = spec.motor, spec.prop
    h_bell = (1.0 - BELL_START_FRACTION) * m.height
    out = []
    for j, p in enumerate(spec.motor_positions_B()):
        bell = cylinder_mesh(m.radius, h_bell, p + [0, 0, m.height - 0.5 * h_bell])
        disc = cylinder_mesh(pr.disc_radius, pr.thickness, p + [0, 0, m.height + 0.5 * pr.thickness])
        out.append([Part(f"rotor{j + 1}_bell", bell, m.bell_mass), Part(f"rotor{j + 1}_prop", disc, pr.mass)])
    return out


def frame_meshes(spec: AirframeSpec) -> dict[str, trimesh.Trimesh]:
    """``bottom_plate``, ``top_plate``, ``arm1``..``arm4`` (carbon) and ``standoff1``..``standoff4``
    (aluminium), in B, m, watertight and each convex (MuJoCo treats a mesh as its convex hull for
    collisions and, by default, for inertia). Arm j belongs to motor j (1 RR … 4 FL)."""
    return {p.name: p.mesh for p in frame_parts(spec)}


def component_meshes(spec: AirframeSpec) -> dict[str, trimesh.Trimesh]:
    """The non-rotating parts besides the frame: every component by name and ``motor1_stator`` …
    ``motor4_stator``, in B, m, watertight."""
    return {p.name: p.mesh for p in component_parts(spec)}


def rotor_meshes(spec: AirframeSpec) -> list[trimesh.Trimesh]:
    """Per motor (motor order) the rotating part, bell + equivalent propeller disc, in B, m.

    Like every mesh here it is in B coordinates: translate by ``-spec.motor_positions_B()[j]`` for
    a rotor body whose origin is the motor base. Axisymmetric about the motor axis. Two convex
    solids in one mesh: for MuJoCo geoms use :func:`rotor_parts` (one convex mesh each), since
    MuJoCo would take this mesh's convex hull. The disc has radius D/√6 (an inertia equivalent, not the
    swept disc: draw the swept disc of ``spec.prop.diameter`` separately if wanted)."""
    return [trimesh.util.concatenate([p.mesh for p in parts]) for parts in rotor_parts(spec)]
