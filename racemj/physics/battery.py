"""LiPo pack: open-circuit voltage from state of charge, series resistance, coulomb counting.

    V_batt = cells · V_oc,cell(SoC) − R_int · I,        SoC(t + dt) = SoC(t) − I dt / Q

Tables are float64 arrays (``BatteryParams.soc_table``, ``cell_voltage_table``) so the compiled
step can use them without allocating.
"""

from __future__ import annotations

import numpy as np

from ..jit import hot


@hot
def cell_ocv(soc: float, soc_table: np.ndarray, volt_table: np.ndarray) -> float:
    """Per-cell open-circuit voltage by linear interpolation, V; SoC outside the table is clamped.

    Args:
        soc: state of charge, – (1 full, 0 empty).
        soc_table: ascending breakpoints, shape (n,).
        volt_table: cell voltage at the breakpoints, V, shape (n,).
    """
    n = soc_table.shape[0]
    if soc <= soc_table[0]:
        return volt_table[0]
    if soc >= soc_table[n - 1]:
        return volt_table[n - 1]
    k = 1
    while soc_table[k] < soc:
        k += 1
    s0 = soc_table[k - 1]
    w = (soc - s0) / (soc_table[k] - s0)
    return volt_table[k - 1] + w * (volt_table[k] - volt_table[k - 1])


@hot
def battery_ocv(soc: float, soc_table: np.ndarray, volt_table: np.ndarray, cells: int) -> float:
    """Open-circuit pack voltage ``cells · V_oc,cell(SoC)``, V."""
    return cells * cell_ocv(soc, soc_table, volt_table)


@hot
def battery_terminal_voltage(soc: float, i_total: float, soc_table: np.ndarray, volt_table: np.ndarray,
                             cells: int, r_int: float) -> float:
    """Terminal voltage ``V_oc(SoC) − R_int I``, V.

    Args:
        i_total: current drawn from the pack, A (negative when charging, e.g. regenerative braking).
        r_int: pack internal resistance, Ω.
    """
    return battery_ocv(soc, soc_table, volt_table, cells) - r_int * i_total


@hot
def soc_after(soc: float, i_total: float, dt: float, capacity: float) -> float:
    """State of charge after drawing ``i_total`` (A) for ``dt`` (s) from ``capacity`` (C), –.

    Not clipped: a negative value means the pack was drawn past its rated capacity (the voltage
    stays at the table's empty value); the caller decides what that means for the run.
    """
    return soc - i_total * dt / capacity
