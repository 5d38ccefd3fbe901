"""Rotor thrust in flight: momentum theory with Glauert's inflow coupled to blade-element thrust.

Momentum (Glauert, SPEC §3 / paper eq 5)::

    T = 2ρA v_i √(V_inplane² + (V_axial + v_i)²)

Blade element, ideally twisted blade, ``C_T = (σa/4)(θ_tip − λ)`` with ``λ = (V_axial + v_i)/(ΩR)``::

    T = a1 Ω² − a2 Ω (V_axial + v_i),    a2 = ρ A R σ a / 4,    a1 = k_T + a2 √(k_T / (2ρA))

so that in hover (no airspeed) ``v_i = v_h = Ω √(k_T/(2ρA))`` and ``T = k_T Ω²`` exactly.

``V_axial`` is the component of the rotor's velocity relative to the air along its thrust axis
(positive climbing: the air enters the disc from above); ``V_inplane ≥ 0`` the edgewise remainder
(:func:`disc_velocity`). Thrust at fixed Ω falls as the axial inflow ``V_axial + v_i`` rises.

Solver: ``f(v) = 2ρA v √(V_p² + (V_a + v)²) + a2 Ω (V_a + v) − a1 Ω²`` is increasing on
``v ≥ max(0, −V_a)``, ``f(max(0, −V_a)) ≤ 0`` in all normal working states, and
``f(max(0, −V_a) + √(a1Ω²/(2ρA))) ≥ 0``: Newton's method, kept inside that bracket by bisection,
converges from the bracket's upper end in ~5 residual evaluations (at most 8 over the flight envelope).

Regions the model does not resolve, and what the code does there:

* Vortex ring (``−2 < V_a/v_h < 0`` with small edgewise speed): the solver stays on the continuous
  normal-working-state momentum branch (net flow downward through the disc), which is smooth
  through this region and gives the ideal-momentum thrust. Real rotors lose thrust and shake there;
  :func:`in_vortex_ring` lets the simulator count the time spent in it.
* Steep descent with strong edgewise flow (``2ρA |V_a| V_p > a1 Ω²``, net upflow through the disc,
  the autogyro / windmill-brake side): the root lies in ``[0, −V_a]`` and is found by the same
  safeguarded Newton on that bracket; the branch switch is continuous (both roots meet at
  ``v = −V_a``). Where the momentum equation has several roots there (pure axial descent faster
  than ``2 v_h`` at low rotor speed) one root in the bracket is returned.
* Windmilling (blade thrust ``a1 Ω² − a2 Ω V_a ≤ 0`` at very high climb speed, or ``Ω ≤ 0``):
  thrust is clamped to zero with ``v_i = 0`` (reverse thrust and reverse spin are not modelled).
"""

from __future__ import annotations

import math

import numpy as np

from ..jit import hot

_NEWTON_MAX_ITER = 60
_NEWTON_RTOL = 1e-8    # relative Newton step at exit; the quadratic tail makes the returned iterate ~1e-16 accurate
_NEWTON_ATOL = 1e-14   # m/s


@hot
def _inflow_residual(v: float, c0: float, c1: float, va: float, vp: float, k: float) -> tuple[float, float]:
    """``f(v) = k v √(vp² + (va + v)²) + c1 (va + v) − c0`` and ``df/dv``."""
    w = va + v
    s = math.sqrt(vp * vp + w * w)
    f = k * v * s + c1 * w - c0
    if s > 0.0:
        df = k * (s + v * w / s) + c1
    else:
        df = k * v + c1  # right derivative at the kink w = 0, vp = 0
    return f, df


@hot
def _solve_inflow(c0: float, c1: float, va: float, vp: float, k: float, guess: float = -1.0) -> float:
    """Root ``v ≥ 0`` of ``k v √(vp² + (va + v)²) = c0 − c1 (va + v)``, m/s (see module docstring).

    ``guess``: a start inside the bracket (the last step's solution, which the simulator keeps) saves
    most Newton iterations; outside it (default −1) Newton starts from the bracket's upper end.
    """
    if c0 <= 0.0:
        return 0.0
    vp = abs(vp)
    if va >= 0.0:
        if c1 * va - c0 >= 0.0:
            return 0.0  # windmilling: no positive thrust even without induced flow
        lo = 0.0
        hi = math.sqrt(c0 / k)
    else:
        lo = -va
        if k * lo * vp - c0 <= 0.0:
            hi = lo + math.sqrt(c0 / k)  # normal working state, net flow down through the disc
        else:
            hi = lo  # net upflow (strong edgewise flow while descending): root in [0, −va]
            lo = 0.0
    v = guess if lo < guess < hi else hi
    for _ in range(_NEWTON_MAX_ITER):
        f, df = _inflow_residual(v, c0, c1, va, vp, k)
        if f == 0.0:
            return v
        if f > 0.0:
            hi = v
        else:
            lo = v
        if df > 0.0:
            step = f / df
            vn = v - step
            if abs(step) <= _NEWTON_RTOL * v + _NEWTON_ATOL:
                return max(vn, 0.0)  # converged: the next step would be below rounding
        else:
            vn = 0.5 * (lo + hi)
        if not (lo < vn < hi):
            vn = 0.5 * (lo + hi)  # Newton left the bracket: bisect
        if hi - lo <= _NEWTON_ATOL:
            return 0.5 * (lo + hi)
        v = vn
    return v


@hot
def momentum_inflow(thrust: float, v_axial: float, v_inplane: float, rho: float, area: float) -> float:
    """Induced velocity from momentum theory at a *given* thrust, m/s.

    Solves ``T = 2ρA v_i √(V_inplane² + (V_axial + v_i)²)``. Closed forms: hover ``√(T/2ρA)``, axial
    climb ``−V_c/2 + √(V_c²/4 + v_h²)``, edgewise ``v_i² = (−V² + √(V⁴ + 4v_h⁴))/2``.

    Args:
        thrust: rotor thrust, N (≤ 0 gives 0).
        v_axial: axial velocity of the rotor relative to the air, m/s, positive climbing.
        v_inplane: edgewise speed, m/s.
        rho: air density, kg/m³.
        area: disc area, m².
    """
    return _solve_inflow(thrust, 0.0, v_axial, v_inplane, 2.0 * rho * area)


@hot
def hover_induced_velocity(thrust: float, rho: float, area: float) -> float:
    """Hover induced velocity ``v_h = √(T / (2ρA))``, m/s (0 for T ≤ 0)."""
    if thrust <= 0.0:
        return 0.0
    return math.sqrt(thrust / (2.0 * rho * area))


@hot
def bem_gain(k_t: float, bem_slope: float, rho: float, area: float) -> float:
    """``a1 = k_T + a2 √(k_T/(2ρA))``, N/(rad/s)²: the Ω² gain that makes hover thrust ``k_T Ω²``."""
    return k_t + bem_slope * math.sqrt(k_t / (2.0 * rho * area))


@hot
def induced_velocity(omega: float, v_axial: float, v_inplane: float, k_t: float, bem_slope: float,
                     rho: float, area: float) -> float:
    """Induced velocity of the coupled momentum/blade-element model, m/s.

    Args:
        omega: rotor speed, rad/s (≤ 0 gives 0).
        v_axial: axial velocity of the rotor relative to the air, m/s, positive climbing.
        v_inplane: edgewise speed, m/s.
        k_t: static thrust coefficient, N/(rad/s)².
        bem_slope: ``a2``, N/((rad/s)·(m/s)) (``PropellerParams.bem_slope(rho)``).
        rho: air density, kg/m³.
        area: disc area, m².
    """
    if omega <= 0.0:
        return 0.0
    a1 = bem_gain(k_t, bem_slope, rho, area)
    return _solve_inflow(a1 * omega * omega, bem_slope * omega, v_axial, v_inplane, 2.0 * rho * area)


@hot
def rotor_thrust(omega: float, v_axial: float, v_inplane: float, k_t: float, bem_slope: float,
                 rho: float, area: float, v_guess: float = -1.0) -> tuple[float, float]:
    """Thrust along the rotor axis and induced velocity, ``(T [N], v_i [m/s])``.

    ``T = a1 Ω² − a2 Ω (V_axial + v_i)`` at the self-consistent ``v_i``; exactly ``k_T Ω²`` at zero
    airspeed; clamped to 0 when windmilling. Arguments as :func:`induced_velocity`; ``v_guess`` (m/s) is an
    optional warm start for the inflow solver (e.g. the previous step's ``v_i``; same root either way).
    """
    if omega <= 0.0:
        return 0.0, 0.0
    a1 = bem_gain(k_t, bem_slope, rho, area)
    c0 = a1 * omega * omega
    c1 = bem_slope * omega
    v_i = _solve_inflow(c0, c1, v_axial, v_inplane, 2.0 * rho * area, v_guess)
    thrust = c0 - c1 * (v_axial + v_i)
    if thrust < 0.0:
        thrust = 0.0
    return thrust, v_i


@hot
def rotor_thrusts(omega: np.ndarray, v_axial: np.ndarray, v_inplane: np.ndarray, k_t: float,
                  bem_slope: float, rho: float, area: float, thrust_out: np.ndarray,
                  v_i_out: np.ndarray) -> None:
    """:func:`rotor_thrust` for each rotor; inputs and outputs shape (n,), results written in place."""
    for j in range(omega.shape[0]):
        t, v = rotor_thrust(omega[j], v_axial[j], v_inplane[j], k_t, bem_slope, rho, area)
        thrust_out[j] = t
        v_i_out[j] = v


@hot
def rotor_drag_torque(omega: float, k_q: float) -> float:
    """Aerodynamic drag torque magnitude ``k_Q Ω²``, N·m, signed to oppose the spin (``k_Q Ω |Ω|``)."""
    return k_q * omega * abs(omega)


@hot
def disc_velocity(vx: float, vy: float, vz: float, ax: float, ay: float, az: float) -> tuple[float, float]:
    """Split the rotor's velocity relative to the air into ``(V_axial, V_inplane)``, m/s.

    Args:
        vx, vy, vz: velocity of the rotor hub relative to the air, any frame, m/s.
        ax, ay, az: unit thrust axis in the same frame.
    """
    va = vx * ax + vy * ay + vz * az
    px = vx - va * ax
    py = vy - va * ay
    pz = vz - va * az
    return va, math.sqrt(px * px + py * py + pz * pz)


@hot
def in_vortex_ring(v_axial: float, v_inplane: float, v_h: float, inplane_limit: float = 1.0) -> bool:
    """True in the vortex-ring region ``−2 < V_axial / v_h < 0`` with ``V_inplane < inplane_limit · v_h``.

    The edgewise limit: once the edgewise speed is about the induced velocity the wake is blown
    clear of the disc (boundaries in the literature range 0.5–1 v_h); the default 1 v_h is generous.

    Args:
        v_axial: axial velocity, m/s, positive climbing (negative: descending into the own wake).
        v_inplane: edgewise speed, m/s.
        v_h: hover induced velocity at the present thrust, m/s (:func:`hover_induced_velocity`).
    """
    if v_h <= 0.0:
        return False
    r = v_axial / v_h
    return -2.0 < r < 0.0 and abs(v_inplane) < inplane_limit * v_h
