"""Control allocation: rotor thrusts ↔ collective thrust and body torques, and the saturating mixer.

Allocation (steady rotor speeds, thrust along +z_B, frames and spin per :mod:`racemj.conventions`)::

    [T, τx, τy, τz]ᵀ = B · [T1, T2, T3, T4]ᵀ

    T  = Σ T_i                        collective thrust, N
    τx = Σ  y_i T_i                   (r_i × T_i z_B)·x_B, N·m
    τy = Σ −x_i T_i                   (r_i × T_i z_B)·y_B, N·m
    τz = Σ −spin_i (k_Q/k_T) T_i      rotor drag reaction, N·m

where ``r_i = (x_i, y_i, z_i)`` is motor i's position relative to the centre of mass (m) and
``T_i = k_T Ω_i²``. Yaw sign: rotor i turns with angular velocity ``Ω_i spin_i z_B``; air drag on it
is ``−k_Q Ω_i² spin_i z_B``. At steady speed the motor must apply the opposite torque
``+k_Q Ω_i² spin_i z_B`` to the rotor, and by reaction it applies ``−k_Q Ω_i² spin_i z_B`` to the
frame. So a counter-clockwise rotor (spin +1) yaws the frame clockwise (negative τz). Transient
reaction torques (``J_rotor Ω̇``) are not part of B: the simulator gets them from MuJoCo's motor
joints.
"""

from __future__ import annotations

import numpy as np

from ..errors import config_error
from ..jit import hot

MAX_CONDITION = 1e8
"""Largest accepted condition number of B; above it the frame cannot be controlled on all axes."""


def allocation_matrix(r_B: np.ndarray, spin: np.ndarray, k_q_over_k_t: float) -> np.ndarray:
    """The allocation matrix B (4, 4) with ``[T, τx, τy, τz] = B @ [T1..T4]`` (see module docstring).

    Args:
        r_B: motor (thrust-point) positions relative to the centre of mass, body frame, m, shape (4, 3).
        spin: spin sign per motor, +1 counter-clockwise seen from above, −1 clockwise, shape (4,).
        k_q_over_k_t: rotor torque-to-thrust ratio k_Q/k_T, m (> 0).
    """
    r_B = np.asarray(r_B, dtype=float)
    spin = np.asarray(spin, dtype=float)
    if r_B.shape != (4, 3) or not np.all(np.isfinite(r_B)):
        raise config_error(None, "allocation.r_B", r_B.tolist(), "4 finite motor positions (x, y, z) in m")
    if spin.shape != (4,) or not np.all(np.abs(spin) == 1.0):
        raise config_error(None, "allocation.spin", spin.tolist(), "4 spin signs, each +1 (CCW) or -1 (CW)")
    if not (np.isfinite(k_q_over_k_t) and k_q_over_k_t > 0.0):
        raise config_error(None, "allocation.k_q_over_k_t", k_q_over_k_t, "a torque-to-thrust ratio > 0 m")
    B = np.empty((4, 4))
    B[0] = 1.0
    B[1] = r_B[:, 1]
    B[2] = -r_B[:, 0]
    B[3] = -spin * k_q_over_k_t
    return B


def mixer_matrix(B: np.ndarray) -> np.ndarray:
    """The mixer ``M = B⁻¹`` (4, 4): ``[T1..T4] = M @ [T, τx, τy, τz]``.

    Raises RacemjError if B is singular or ill-conditioned (e.g. all motors on a line, or
    spin signs that cancel yaw), or if some motor's share of the collective ``M[:, 0]`` is not
    positive (the centre of mass lies outside the rotor polygon: that frame cannot hover).
    """
    B = np.asarray(B, dtype=float)
    cond = np.linalg.cond(B) if np.all(np.isfinite(B)) else np.inf
    if not cond < MAX_CONDITION:
        raise config_error(None, "allocation.B", B.round(6).tolist(),
                           f"an invertible allocation matrix (condition number {cond:.3g} >= {MAX_CONDITION:.0e}): "
                           "check motor positions and spin directions")
    M = np.linalg.inv(B)
    if not np.all(M[:, 0] > 0.0):
        raise config_error(None, "allocation.hover_share", M[:, 0].round(6).tolist(),
                           "every motor must carry positive thrust in hover "
                           "(centre of mass inside the rotor polygon)")
    return M


def hover_thrusts(M: np.ndarray, weight: float) -> np.ndarray:
    """Per-motor thrust (N) that holds ``weight`` (N) with zero torque: ``M[:, 0] · weight``."""
    return np.asarray(M)[:, 0] * weight


@hot
def _max_scale(M, ax, ay, az, dx, dy, dz, t_min, t_max):
    """Largest s in [0, 1] such that some collective c keeps every motor within [t_min, t_max].

    Motor i gets ``M[i,0] c + a_i + s d_i`` with ``a_i = M[i,1:] · (ax, ay, az)`` and
    ``d_i = M[i,1:] · (dx, dy, dz)``. A c exists iff, for every pair (i, j),
    ``(t_min − a_i − s d_i)/M[i,0] ≤ (t_max − a_j − s d_j)/M[j,0]``: linear in s, so s is the
    minimum of the pairwise bounds. A pair that the previous priority level left exactly on a bound
    has ``rhs = 0`` up to rounding: within ``1e-12`` of the thrust range it counts as 0; and two motors
    with the same mix of an axis (``coef`` zero up to rounding) bound nothing. So one ulp of ``t_max``
    cannot switch an axis's authority from full to none.
    """
    s = 1.0
    tol = 1e-12 * (t_max - t_min)
    for i in range(4):
        a_i = M[i, 1] * ax + M[i, 2] * ay + M[i, 3] * az
        d_i = M[i, 1] * dx + M[i, 2] * dy + M[i, 3] * dz
        for j in range(4):
            a_j = M[j, 1] * ax + M[j, 2] * ay + M[j, 3] * az
            d_j = M[j, 1] * dx + M[j, 2] * dy + M[j, 3] * dz
            coef = d_j / M[j, 0] - d_i / M[i, 0]
            rhs = (t_max - a_j) / M[j, 0] - (t_min - a_i) / M[i, 0]
            if coef > 1e-12 * (abs(d_j / M[j, 0]) + abs(d_i / M[i, 0])):  # motors of equal mix: no bound
                s = min(s, max(rhs, 0.0) / coef)
            elif rhs < -tol / min(M[i, 0], M[j, 0]):
                s = 0.0
    return max(s, 0.0)


@hot
def mix(wrench_cmd: np.ndarray, mixer: np.ndarray, t_min: float, t_max: float, out: np.ndarray) -> bool:
    """Per-motor thrusts for a commanded wrench with prioritised saturation; True if anything gave way.

    Priority (the idea behind Betaflight's airmode / mixer saturation): roll/pitch torque, then
    yaw torque, then collective thrust.

    1. Roll/pitch with the collective free: the largest scale λ ≤ 1 of (τx, τy) for which some
       collective fits every motor in [t_min, t_max] (λ = 1 unless even that is impossible).
    2. Yaw: the largest scale μ ≤ 1 of τz that still fits, with λ·(τx, τy) kept.
    3. Collective: the commanded T clipped to the interval that fits (airmode: raised at low
       throttle, lowered at full throttle), then a final clip for rounding.

    Torques are scaled, not clipped per axis, so the torque direction within each priority level
    is kept. With λ = 1 the achieved roll/pitch torques are exact.

    Args:
        wrench_cmd: commanded [T (N), τx, τy, τz (N·m)], shape (4,).
        mixer: M = B⁻¹ from :func:`mixer_matrix`, shape (4, 4), ``M[:, 0] > 0``.
        t_min, t_max: per-motor thrust bounds, N (t_min < t_max).
        out: per-motor thrusts T1..T4, N, shape (4,), written in place.
    """
    thrust = wrench_cmd[0]
    tx = wrench_cmd[1]
    ty = wrench_cmd[2]
    tz = wrench_cmd[3]
    # the common case first: the plain mix fits every motor (then λ = μ = 1 and c = T below, bit for bit)
    fits = True
    for i in range(4):
        t = mixer[i, 0] * thrust + mixer[i, 1] * tx + mixer[i, 2] * ty + mixer[i, 3] * tz
        if t < t_min or t > t_max:
            fits = False
            break
    if fits:
        for i in range(4):
            out[i] = mixer[i, 0] * thrust + mixer[i, 1] * tx + mixer[i, 2] * ty + mixer[i, 3] * tz
        return False
    lam = _max_scale(mixer, 0.0, 0.0, 0.0, tx, ty, 0.0, t_min, t_max)
    mu = _max_scale(mixer, lam * tx, lam * ty, 0.0, 0.0, 0.0, tz, t_min, t_max)
    ax = lam * tx
    ay = lam * ty
    az = mu * tz
    lo = -np.inf
    hi = np.inf
    for i in range(4):
        a_i = mixer[i, 1] * ax + mixer[i, 2] * ay + mixer[i, 3] * az
        lo = max(lo, (t_min - a_i) / mixer[i, 0])
        hi = min(hi, (t_max - a_i) / mixer[i, 0])
    c = min(max(thrust, lo), hi)
    clipped = False
    for i in range(4):
        t = mixer[i, 0] * c + mixer[i, 1] * ax + mixer[i, 2] * ay + mixer[i, 3] * az
        t_clip = min(max(t, t_min), t_max)
        if abs(t - t_clip) > 1e-9 * (t_max - t_min):  # more than rounding: the bounds were infeasible
            clipped = True
        out[i] = t_clip
    tol = 1e-12 * (abs(thrust) + t_max)
    # Scales within rounding of 1 mean the command just touches a bound: not a saturation.
    return lam < 1.0 - 1e-12 or mu < 1.0 - 1e-12 or abs(c - thrust) > tol or clipped


def torque_authority(mixer: np.ndarray, collective: float, t_min: float, t_max: float) -> np.ndarray:
    """Largest body torque about each axis alone, N·m, (3,): with the collective held at ``collective`` (N),
    the torque ``τ`` on axis k must keep every motor's ``M[i,0]·T + M[i,k]·τ`` within [t_min, t_max], both signs.

    This is what the rate loops can really command; their output limits are set to it by the design.
    """
    base = mixer[:, 0] * collective
    out = np.zeros(3)
    for k in range(3):
        col = mixer[:, k + 1]
        bound = np.inf
        for i in range(4):
            if col[i] != 0.0:
                room_up, room_down = t_max - base[i], base[i] - t_min
                bound = min(bound, min(room_up, room_down) / abs(col[i]))
        out[k] = max(bound, 0.0)
    return out
