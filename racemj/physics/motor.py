"""Brushless motor as an average-value PMDC machine (SPEC §3, paper eq 4), compiled for the step.

    L di/dt = V − R i − K_e Ω,        τ_shaft = K_t (i − i_0 sign Ω)

All functions take float64 scalars in SI units (V, A, rad/s, Ω, H, s) and return scalars or tuples;
they allocate nothing and may be called from other ``njit`` code.
"""

from __future__ import annotations

import math

from ..jit import hot

OMEGA_FRICTION_EPS = 1.0
"""Below this rotor speed (rad/s) ``sign Ω`` in the friction term is replaced by ``Ω / ε``, so a
stopped rotor does not chatter between ±i_0 from one step to the next."""


@hot
def motor_current_step(i0: float, v: float, omega: float, dt: float, k_e: float, r: float,
                       l: float) -> tuple[float, float]:
    """Exact current over one step of ``L di/dt = V − R i − K_e Ω`` with V and Ω held.

    ``i(t) = i_ss + (i0 − i_ss) e^{−t/τ}``, ``i_ss = (V − K_e Ω)/R``, ``τ = L/R``; the step average
    is ``i_ss + (i0 − i_ss)(1 − e^{−h})/h`` with ``h = dt/τ`` (``expm1`` keeps it accurate for
    small h). Exact for any dt, so it is stable when ``L/R`` (~0.1 ms) is shorter than the step.

    Args:
        i0: current at the start of the step, A.
        v: motor terminal voltage, V.
        omega: rotor speed, rad/s.
        dt: step, s.
        k_e: back-EMF constant, V·s/rad.
        r: resistance, Ω (> 0).
        l: inductance, H (0 gives the quasi-static ``i = i_ss``).

    Returns:
        (i_end, i_mean): current at the end of the step and its time average over the step, A.
    """
    decay, g = motor_step_weights(dt, r, l)
    return motor_current_step_weighted(i0, v, omega, k_e, r, decay, g)


@hot
def motor_step_weights(dt: float, r: float, l: float) -> tuple[float, float]:
    """``(e^{−h}, (1 − e^{−h})/h)`` with ``h = dt R/L``: the end and mean weights of the initial current, –.

    They depend on the step and the motor only, so a caller stepping several motors computes them once.
    ``dt ≤ 0`` gives (1, 1) (nothing changes); ``L ≤ 0`` gives (0, 0) (quasi-static ``i = i_ss``).
    """
    if dt <= 0.0:
        return 1.0, 1.0
    if l <= 0.0:
        return 0.0, 0.0
    h = dt * r / l
    return math.exp(-h), -math.expm1(-h) / h


@hot
def motor_current_step_weighted(i0: float, v: float, omega: float, k_e: float, r: float, decay: float,
                                g: float) -> tuple[float, float]:
    """:func:`motor_current_step` with its weights from :func:`motor_step_weights`: ``(i_end, i_mean)``, A."""
    i_ss = (v - k_e * omega) / r
    return i_ss + (i0 - i_ss) * decay, i_ss + (i0 - i_ss) * g


@hot
def motor_mean_weight(dt: float, r: float, l: float) -> float:
    """``g = (1 − e^{−h})/h``, ``h = dt R/L``: the weight of the initial current in the step mean, –.

    The mean current over a step is ``(1 − g) i_ss + g i0`` (see :func:`motor_current_step`).
    """
    return motor_step_weights(dt, r, l)[1]


@hot
def motor_torque(i: float, omega: float, k_t: float, i_nl: float) -> float:
    """Shaft torque ``K_t (i − i_0 sign Ω)``, N·m.

    Friction and iron losses are modelled as the no-load current ``i_0`` (the current a free-spinning
    motor draws), opposing the rotation; ``sign Ω`` is ramped linearly below
    :data:`OMEGA_FRICTION_EPS` rad/s.

    Args:
        i: motor current, A (the step mean when used with :func:`motor_current_step`).
        omega: rotor speed, rad/s.
        k_t: torque constant, N·m/A.
        i_nl: no-load current, A.
    """
    s = omega / OMEGA_FRICTION_EPS
    if s > 1.0:
        s = 1.0
    elif s < -1.0:
        s = -1.0
    return k_t * (i - i_nl * s)


@hot
def back_emf(omega: float, k_e: float) -> float:
    """Back-EMF ``K_e Ω``, V."""
    return k_e * omega
