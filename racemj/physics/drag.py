"""Quadratic body drag with per-axis body-frame drag areas."""

from __future__ import annotations

import math

import numpy as np
from numba import njit


@njit(cache=True)
def body_drag_B(v_B: np.ndarray, cda_B: np.ndarray, rho: float, out: np.ndarray) -> np.ndarray:
    """Body drag in B, ``F_i = −½ ρ CdA_i |v| v_i``, N; written into ``out`` and returned.

    Args:
        v_B: velocity of the body relative to the air, in B, m/s, shape (3,).
        cda_B: drag areas Cd·A along x_B, y_B, z_B, m², shape (3,).
        rho: air density, kg/m³.
        out: result buffer, shape (3,).
    """
    speed = math.sqrt(v_B[0] * v_B[0] + v_B[1] * v_B[1] + v_B[2] * v_B[2])
    q = -0.5 * rho * speed
    for k in range(3):
        out[k] = q * cda_B[k] * v_B[k]
    return out
