"""One compiled step of the electrical power train: battery → four ESCs → four motors.

The battery voltage depends on the current the motors draw and the motor currents on the battery
voltage. Over one step with the rotor speeds held, the step-mean motor current is affine in the
terminal voltage (:func:`~racemj.physics.motor.motor_current_step`), so the loop closes exactly:

    Ī_j = (1 − g)(d_j V_b − K_e Ω_j)/R + g i_j,      I = Σ d_j Ī_j,      V_b = V_oc − R_int I
    ⇒  V_b = (V_oc − R_int β) / (1 + R_int α),   α = (1 − g)/R Σ d_j²,   β = Σ d_j (g i_j − (1 − g) K_e Ω_j / R)

with ``g = (1 − e^{−h})/h``, ``h = dt R/L``. The battery voltage is held at this step-mean value
while each motor current is advanced exactly. Stable for any dt; no algebraic loop is left.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from .battery import battery_ocv
from .esc import esc_duty
from .motor import motor_current_step, motor_mean_weight


@njit(cache=True)
def powertrain_step(throttle: np.ndarray, omega: np.ndarray, current: np.ndarray, soc: float,
                    soc_table: np.ndarray, volt_table: np.ndarray, cells: int, r_int: float,
                    idle_duty: float, k_e: float, r: float, l: float, dt: float,
                    i_mean_out: np.ndarray, v_motor_out: np.ndarray) -> tuple[float, float]:
    """Advance the motor currents over one step and return the battery's voltage and current.

    Args:
        throttle: ESC commands u, –, shape (n,).
        omega: rotor speeds held over the step, rad/s, shape (n,).
        current: motor currents at the start of the step, A, shape (n,); overwritten with the
            currents at the end of the step.
        soc: battery state of charge, –.
        soc_table, volt_table: per-cell open-circuit voltage table (``BatteryParams``), shape (m,).
        cells: cells in series.
        r_int: pack internal resistance, Ω.
        idle_duty: ESC duty at zero command, –.
        k_e, r, l: motor back-EMF constant (V·s/rad), resistance (Ω), inductance (H).
        dt: step, s.
        i_mean_out: step-mean motor currents (for the shaft torque), A, shape (n,), written.
        v_motor_out: motor terminal voltages ``d_j V_b``, V, shape (n,), written.

    Returns:
        (v_batt, i_batt): battery terminal voltage (V) and current drawn from it (A), step means.
        Advance the state of charge with ``soc_after(soc, i_batt, dt, capacity)``.
    """
    g = motor_mean_weight(dt, r, l)
    alpha = 0.0
    beta = 0.0
    for j in range(throttle.shape[0]):
        d = esc_duty(throttle[j], idle_duty)
        alpha += d * d
        beta += d * (g * current[j] - (1.0 - g) * k_e * omega[j] / r)
    alpha *= (1.0 - g) / r
    v_oc = battery_ocv(soc, soc_table, volt_table, cells)
    v_batt = (v_oc - r_int * beta) / (1.0 + r_int * alpha)
    i_batt = 0.0
    for j in range(throttle.shape[0]):
        d = esc_duty(throttle[j], idle_duty)
        v = d * v_batt
        i_end, i_mean = motor_current_step(current[j], v, omega[j], dt, k_e, r, l)
        current[j] = i_end
        i_mean_out[j] = i_mean
        v_motor_out[j] = v
        i_batt += d * i_mean
    return v_batt, i_batt
