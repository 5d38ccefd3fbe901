"""Hover trim: the steady state of the full model, solved on MuJoCo's own equations of motion.

The unknowns are the four rotor speeds. For given speeds the motors are in steady state
(shaft torque = aerodynamic drag torque, so the rotors do not accelerate) and the throttles follow
from the steady motor model at the sagging battery voltage. The speeds are then solved so that
the frame does not accelerate: ``qacc`` of the free joint (z, roll, pitch, yaw) computed by
``mj_forward`` with the very forces the compiled step applies. The allocation matrix gives the
first guess; HS frames, whose centre of mass is not at the motor centroid, hover with unequal
thrusts.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np
from scipy.optimize import root

from ..conventions import GRAVITY
from ..errors import RacemjError
from ..physics.battery import battery_ocv
from . import kernel
from .layout import P_CELLS, P_I0, P_IDLE, P_KE, P_KQ, P_KT, P_R, P_RINT, S_CURRENT, S_SIZE, S_SOC, S_THROTTLE, \
    S_VBATT


@dataclass(frozen=True)
class HoverTrim:
    """Steady hover (per motor arrays have shape (4,), SI units).

    Attributes:
        rotor_speed: Ω, rad/s.  throttle: command, 0..1.  current: motor current, A.
        motor_voltage: V.  motor_torque: shaft torque, N·m.  thrust: N.
        vbatt: battery terminal voltage, V.  battery_current: A.
        electrical_power: battery power, W.  thrust_to_weight: static full-throttle thrust / weight.
        residual: largest |qacc| of the frame at the solution, m/s² or rad/s².
    """

    rotor_speed: np.ndarray
    throttle: np.ndarray
    current: np.ndarray
    motor_voltage: np.ndarray
    motor_torque: np.ndarray
    thrust: np.ndarray
    vbatt: float
    battery_current: float
    electrical_power: float
    thrust_to_weight: float
    residual: float

    def as_dict(self) -> dict:
        """JSON-ready view (the ``hover`` block of ``racemj inspect --json``)."""
        return {
            "rotor_speed_rad_s": self.rotor_speed.tolist(),
            "rotor_speed_rpm": (self.rotor_speed * 60 / (2 * np.pi)).tolist(),
            "throttle": self.throttle.tolist(),
            "current_a": self.current.tolist(),
            "thrust_n": self.thrust.tolist(),
            "motor_voltage_v": self.motor_voltage.tolist(),
            "battery_voltage_v": self.vbatt,
            "electrical_power_w": self.electrical_power,
            "thrust_to_weight": self.thrust_to_weight,
        }


def _steady_motors(P: np.ndarray, omega: np.ndarray, v_oc: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
    """Current, voltage and duty for steady rotor speeds ``omega``, and the sagged battery voltage."""
    current = P[P_KQ] * omega**2 / P[P_KE] + P[P_I0]
    voltage = P[P_KE] * omega + P[P_R] * current
    vbatt = v_oc
    for _ in range(50):  # fixed point: V_batt = V_oc − R_int Σ d_j i_j, contracting fast (R_int I ≪ V)
        duty = voltage / vbatt
        vbatt = v_oc - P[P_RINT] * float(duty @ current)
    return current, voltage, voltage / vbatt, vbatt


def full_throttle_thrust(P: np.ndarray, v_oc: float) -> float:
    """Static thrust of all four motors at full throttle on a battery at ``v_oc`` (with its sag), N."""
    vbatt = v_oc
    for _ in range(50):
        omega = kernel.steady_speed(vbatt, P)
        current = P[P_KQ] * omega**2 / P[P_KE] + P[P_I0]
        vbatt = v_oc - P[P_RINT] * 4 * current
    return 4 * P[P_KT] * omega**2


def solve_hover(sim, soc: float = 1.0) -> HoverTrim:
    """Solve the hover steady state of ``sim``'s model (at its present pose, level, at rest)."""
    P = sim.P
    m, d = sim.model, mujoco.MjData(sim.model)
    d.qpos[:] = sim.data.qpos
    weight = sim.geometry.mass * GRAVITY
    v_oc = battery_ocv(soc, sim.soc_tab, sim.volt_tab, int(P[P_CELLS]))
    t_max = full_throttle_thrust(P, v_oc)
    if t_max < weight:
        raise RacemjError(f"{sim.vehicle.source or sim.vehicle.name}: thrust-to-weight = {t_max / weight:.2f}: "
                          f"the frame cannot hover (needs > 1; mass {sim.geometry.mass:.3f} kg, "
                          f"full-throttle thrust {t_max:.2f} N)")
    S = np.zeros(S_SIZE)

    def forces(omega):
        current, voltage, duty, vbatt = _steady_motors(P, omega, v_oc)
        S[:] = 0.0
        S[S_SOC] = soc
        S[S_VBATT] = vbatt
        S[S_CURRENT:S_CURRENT + 4] = current
        S[S_THROTTLE:S_THROTTLE + 4] = (duty - P[P_IDLE]) / (1 - P[P_IDLE])
        d.qvel[:] = 0.0
        d.qvel[6:10] = omega
        d.xfrc_applied[:] = 0.0
        kernel.propulsion_step(P, sim.geometry.spin, sim.geometry.rotor_B, d.qpos, d.qvel, d.xfrc_applied, d.ctrl,
                               S, sim.soc_tab, sim.volt_tab)
        mujoco.mj_forward(m, d)
        return current, voltage, duty, vbatt

    def residual(omega):
        forces(omega)
        return d.qacc[2:6].copy()

    guess = np.sqrt(np.maximum(sim.mixer @ np.array([weight, 0, 0, 0]), 1e-6) / P[P_KT])
    sol = root(residual, guess, method="hybr", options={"xtol": 1e-12})
    omega = sol.x
    current, voltage, duty, vbatt = forces(omega)
    res = float(np.max(np.abs(d.qacc[:6])))
    throttle = (duty - P[P_IDLE]) / (1 - P[P_IDLE])
    if not sol.success or res > 1e-6 or np.any(throttle > 1.0):
        raise RacemjError(f"{sim.vehicle.name}: no hover trim found (residual {res:.2e}, throttle {throttle.round(3)})")
    i_batt = float(duty @ current)
    return HoverTrim(rotor_speed=omega, throttle=throttle, current=current, motor_voltage=voltage,
                     motor_torque=d.ctrl[:4].copy(), thrust=P[P_KT] * omega**2, vbatt=vbatt,
                     battery_current=i_batt, electrical_power=vbatt * i_batt, thrust_to_weight=t_max / weight,
                     residual=res)
