"""Steady states of the propulsion chain (static, zero airspeed): bench, hover throttle, time constant.

Pure numpy/scipy for setup and reports, except :func:`throttle_for_thrust`, which is compiled so
the controller can invert the motor model at the present battery voltage on every tick.

Steady motor with aerodynamic load (eq 4 with di/dt = 0, dΩ/dt = 0)::

    K_t (i − i_0) = k_Q Ω²,   i = (V − K_e Ω)/R
    ⇒  k_Q Ω² + (K_t K_e / R) Ω − K_t (V/R − i_0) = 0,   Ω = 2c / (b + √(b² + 4 k_Q c))

with ``b = K_t K_e / R``, ``c = K_t (V/R − i_0)`` (Ω = 0 when c ≤ 0: the voltage cannot overcome
friction). Static thrust ``k_T Ω²``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit

from ..conventions import GRAVITY, RPM
from .params import BENCH_ROWS, DEFAULT_PROPULSION, MotorParams, PropellerParams, PropulsionParams


@dataclass(frozen=True)
class SteadyRotor:
    """Static steady state of one motor + propeller (scalars or arrays of one shape).

    Attributes:
        duty: ESC duty, –.  motor_voltage: V.  omega: rad/s.  motor_current: A.
        supply_current: battery-side current ``d · i``, A.  thrust: N.  torque: shaft torque ``k_Q Ω²``, N·m.
    """

    duty: np.ndarray | float
    motor_voltage: np.ndarray | float
    omega: np.ndarray | float
    motor_current: np.ndarray | float
    supply_current: np.ndarray | float
    thrust: np.ndarray | float
    torque: np.ndarray | float

    @property
    def rpm(self) -> np.ndarray | float:
        """Rotor speed, rpm."""
        return self.omega / RPM

    @property
    def thrust_g(self) -> np.ndarray | float:
        """Thrust in grams-force (as bench reports give it)."""
        return self.thrust / GRAVITY * 1e3


def steady_omega(v_motor, motor: MotorParams, propeller: PropellerParams):
    """Steady rotor speed at terminal voltage ``v_motor`` (V) under the static load ``k_Q Ω²``, rad/s."""
    v = np.asarray(v_motor, dtype=float)
    b = motor.k_t * motor.k_e / motor.resistance
    c = motor.k_t * (v / motor.resistance - motor.no_load_current)
    c = np.maximum(c, 0.0)
    omega = 2.0 * c / (b + np.sqrt(b * b + 4.0 * propeller.k_q * c))
    return omega if omega.ndim else float(omega)


def steady_rotor(throttle, v_supply, params: PropulsionParams = DEFAULT_PROPULSION) -> SteadyRotor:
    """Static bench steady state at throttle ``u`` with the supply voltage held at ``v_supply`` (V)."""
    u = np.clip(np.asarray(throttle, dtype=float), 0.0, 1.0)
    d = params.esc.idle_duty + (1.0 - params.esc.idle_duty) * u
    v = d * np.asarray(v_supply, dtype=float)
    m, p = params.motor, params.propeller
    omega = np.asarray(steady_omega(v, m, p))
    i = (v - m.k_e * omega) / m.resistance
    out = dict(duty=d, motor_voltage=v, omega=omega, motor_current=i, supply_current=d * i,
               thrust=p.k_t * omega**2, torque=p.k_q * omega**2)
    if np.ndim(omega) == 0:
        out = {k: float(x) for k, x in out.items()}
    return SteadyRotor(**out)


@njit(cache=True)
def throttle_for_thrust(thrust: float, v_batt: float, k_t: float, k_q: float, k_e: float, r: float,
                        i_nl: float, idle_duty: float) -> float:
    """Throttle command for a static thrust at battery voltage ``v_batt``, by inverting the steady model.

    ``Ω = √(T/k_T)``, ``i = k_Q Ω²/K_t + i_0``, ``V = K_e Ω + R i``, ``u = (V/V_b − d_idle)/(1 − d_idle)``.
    Not clipped (a result above 1 means the thrust is out of reach). Thrust ≤ 0 gives the command
    for Ω = 0 with no current, i.e. ``−d_idle/(1 − d_idle)``.

    Args:
        thrust: N. v_batt: V. k_t: N/(rad/s)². k_q: N·m/(rad/s)². k_e: V·s/rad (= K_t).
        r: Ω. i_nl: no-load current, A. idle_duty: –.
    """
    if thrust <= 0.0:
        return -idle_duty / (1.0 - idle_duty)
    omega = np.sqrt(thrust / k_t)
    i = k_q * omega * omega / k_e + i_nl
    v = k_e * omega + r * i
    return (v / v_batt - idle_duty) / (1.0 - idle_duty)


def hover_throttle(thrust_per_motor, v_batt, params: PropulsionParams = DEFAULT_PROPULSION):
    """Throttle command giving ``thrust_per_motor`` (N, scalar or array) statically at ``v_batt`` (V)."""
    m, p, e = params.motor, params.propeller, params.esc
    f = np.vectorize(lambda t, vb: throttle_for_thrust(float(t), float(vb), p.k_t, p.k_q, m.k_e,
                                                       m.resistance, m.no_load_current, e.idle_duty))
    u = f(thrust_per_motor, v_batt)
    return u if np.ndim(u) else float(u)


def max_static_thrust(v_batt, params: PropulsionParams = DEFAULT_PROPULSION):
    """Static thrust at full throttle with the battery voltage held at ``v_batt`` (V), N."""
    return steady_rotor(1.0, v_batt, params).thrust


def rotor_time_constant(omega0, rotor_inertia: float, params: PropulsionParams = DEFAULT_PROPULSION):
    """Small-signal rotor-speed time constant about ``Ω0``: ``τ = J / (K_t K_e / R + 2 k_Q Ω0)``, s.

    From ``J dΩ/dt = K_t ((V − K_e Ω)/R − i_0) − k_Q Ω²`` linearised (current quasi-static: L/R ≪ τ).

    Args:
        omega0: operating rotor speed, rad/s.
        rotor_inertia: bell + propeller inertia about the spin axis, kg·m².
    """
    m = params.motor
    return rotor_inertia / (m.k_t * m.k_e / m.resistance + 2.0 * params.propeller.k_q * np.asarray(omega0))


def fit_bench(rows=BENCH_ROWS, params: PropulsionParams = DEFAULT_PROPULSION) -> dict:
    """Least-squares fit of ``idle_duty``, ``R``, ``k_T``, ``k_Q`` to bench rows; ``K_e`` and ``i_0`` held.

    Minimises the relative errors of thrust, rpm and supply current over all rows, each row's supply
    voltage held fixed as on the stand. Used to derive (and, in the tests, re-check) the defaults.

    Args:
        rows: (throttle, supply V, supply A, rpm, thrust g) tuples.

    Returns:
        dict with ``idle_duty``, ``resistance``, ``k_t``, ``k_q`` and ``residuals`` (relative, per row:
        thrust, rpm, current).
    """
    from dataclasses import replace

    from scipy.optimize import least_squares

    rows = np.asarray(rows, dtype=float)

    def make(x):
        d_idle, r, k_t, k_q = x
        return replace(params, motor=replace(params.motor, resistance=r),
                       propeller=replace(params.propeller, k_t=k_t, k_q=k_q),
                       esc=replace(params.esc, idle_duty=d_idle))

    def residuals(x):
        s = steady_rotor(rows[:, 0], rows[:, 1], make(x))
        return np.column_stack([s.thrust_g / rows[:, 4] - 1, s.rpm / rows[:, 3] - 1,
                                s.supply_current / rows[:, 2] - 1]).ravel()

    x0 = [params.esc.idle_duty, params.motor.resistance, params.propeller.k_t, params.propeller.k_q]
    sol = least_squares(residuals, x0, x_scale=[0.01, 0.01, 1e-7, 1e-9],
                        bounds=([0.0, 1e-3, 1e-8, 1e-10], [0.3, 1.0, 1e-4, 1e-6]))
    d_idle, r, k_t, k_q = sol.x
    return dict(idle_duty=d_idle, resistance=r, k_t=k_t, k_q=k_q,
                residuals=residuals(sol.x).reshape(len(rows), 3))
