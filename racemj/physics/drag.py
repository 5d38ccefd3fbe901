"""Quadratic body drag with per-axis body-frame drag areas, and the drag coefficients of simple shapes.

The drag coefficients below weight each part's projected area when a frame's drag areas are derived
from its geometry (:func:`racemj.airframe.aero.derived_drag_areas`). All are from S. F. Hoerner,
*Fluid-Dynamic Drag* (1965), chapter 3 ("Pressure drag"), for Reynolds numbers of 10⁴–10⁵ (a 20 mm
part at 5–40 m/s): subcritical, so the coefficients of bluff shapes do not depend on speed.
"""

from __future__ import annotations

import math

from ..jit import hot

CD_FLAT_PLATE = 1.17
"""Square flat plate normal to the flow (Hoerner 1965, p. 3-16: 1.17 for aspect ratio 1); used for the
plates and arms seen from above and for a propeller disc seen edge-on, –."""

CD_BLOCK = 1.05
"""Cube or flat-faced block face-on (Hoerner 1965, p. 3-16: 1.05); used for boxes (battery, the body between
the plates, components) and for the edges of plates and arms, –."""

CD_CYLINDER_CROSS = 0.63
"""Short circular cylinder in cross flow, length/diameter ≈ 1 (Hoerner 1965, fig. 3-16 / p. 3-15: 0.63 at
L/D = 1, rising to 1.2 for an infinite cylinder); used for a motor bell seen from the side, –."""

CD_CYLINDER_AXIAL = 0.91
"""Flat-faced circular cylinder along its axis, length/diameter ≈ 1 (Hoerner 1965, p. 3-12: 0.91); used for a
motor seen from above, –."""


@hot
def body_drag_B(vx: float, vy: float, vz: float, cda_x: float, cda_y: float, cda_z: float,
                rho: float) -> tuple[float, float, float]:
    """Body drag in B, ``F_i = −½ ρ CdA_i |v| v_i``, N, as ``(F_x, F_y, F_z)``.

    Args:
        vx, vy, vz: velocity of the body relative to the air, in B, m/s.
        cda_x, cda_y, cda_z: drag areas Cd·A along x_B, y_B, z_B, m².
        rho: air density, kg/m³.
    """
    q = -0.5 * rho * math.sqrt(vx * vx + vy * vy + vz * vz)
    return q * cda_x * vx, q * cda_y * vy, q * cda_z * vz
