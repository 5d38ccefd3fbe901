"""Quadratic body drag with per-axis body-frame drag areas."""

from __future__ import annotations

import math

from ..jit import hot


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
