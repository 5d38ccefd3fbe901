"""The planner's solver stages (CasADi/IPOPT): (a) point mass in a thrust cone, (b) the full rigid body.

Stage (a) is a warm start solved in about a second: a point mass whose thrust acceleration stays
in the ball ``|a| ≤ 4 T_max / m`` (gravity acts beside it, so the cone of ``a + g`` reachable
directions is what tilting buys), with quadratic drag of the frontal area ``CdA_x``. Stage (b)
flies the full model of :mod:`racemj.planning.dynamics` with per-rotor thrust bounds, the rotor
lag and body-rate limits, started from stage (a) (attitude from the thrust direction at the start
heading, thrusts from the hover allocation). Both minimise the sum of the leg times; see
:mod:`racemj.planning.shooting` for the transcription and :mod:`racemj.planning.route` for legs.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, replace

import numpy as np

from ..conventions import GRAVITY
from ..errors import RacemjError
from . import dynamics as dyn
from .route import Target, route_targets
from .shooting import ShootingProblem, ShootingSolution, solve_shooting


@dataclass(frozen=True)
class PlannerSettings:
    """Solver settings (part of the cache key).

    Attributes:
        nodes: shooting intervals per leg, ≥ 2.
        gate_margin: clearance from each edge of a gate opening, m (about the SY250's half span).
        waypoint_radius: how close to a gateless waypoint the path must pass, m.
        substeps: RK4 steps per interval in the full model.
        max_iter: IPOPT iteration limit per stage.
        tol: IPOPT tolerance.
        regularisation: weight of the normalised body-rate and thrust-lag terms added to the time cost, s.
        min_altitude: lowest height of the path at every node, m (``-inf``: none; a fast plan dives towards the
            floor on long legs, which the simulator ends as a crash).
    """

    nodes: int = 16
    gate_margin: float = 0.25
    waypoint_radius: float = 0.3
    substeps: int = 2
    max_iter: int = 1500
    tol: float = 1e-6
    regularisation: float = 1e-3
    min_altitude: float = -math.inf

    def __post_init__(self) -> None:
        if isinstance(self.nodes, bool) or not isinstance(self.nodes, (int, np.integer)) or self.nodes < 2:
            raise RacemjError(f"nodes = {self.nodes!r}: an integer >= 2 (shooting intervals per leg)")
        if not (isinstance(self.substeps, int) and self.substeps >= 1):
            raise RacemjError(f"substeps = {self.substeps!r}: an integer >= 1")

    def as_dict(self) -> dict:
        d = asdict(self)
        if not math.isfinite(d["min_altitude"]):  # no floor: the key (and the cache entries) of before
            del d["min_altitude"]
        return d


# --- stage (a): point mass --------------------------------------------------------------------

def solve_point_mass_route(start_W, targets: list[Target], *, accel_max: float, drag_per_mass: float = 0.0,
                           gravity: float = GRAVITY, nodes: int = 16, start_velocity_W=(0.0, 0.0, 0.0),
                           end_at_rest: bool = False, thrust_limit=None, mass: float = 1.0,
                           max_iter: int = 1500, tol: float = 1e-8, min_altitude: float = -math.inf) -> ShootingSolution:
    """Time-optimal point mass through ``targets`` with ``|a| ≤ accel_max`` (m/s²) beside gravity.

    Args:
        start_W: start position, m, (3,).
        targets: leg end targets (:func:`racemj.planning.route.route_targets`).
        accel_max: radius of the thrust-acceleration ball, m/s² (4·T_max/m).
        drag_per_mass: ρ·CdA/(2m), 1/m.
        gravity: m/s² (0 for the closed-form checks).
        nodes: intervals per leg.
        start_velocity_W: m/s, (3,).
        end_at_rest: also fix the final velocity to zero.
        thrust_limit: optional per-rotor limit ``T(V_a)`` (N) of the airspeed along the thrust axis
            (:meth:`QuadModel.thrust_limit`); then also ``m |a| / 4 ≤ T(v·a/|a|)`` with ``mass`` (kg).
        min_altitude: lower bound on z at every node, m.
    """
    step = dyn.point_mass_step(drag_per_mass=drag_per_mass, gravity=gravity)
    import casadi as ca

    xs, us = ca.SX.sym("x", dyn.NX_PM), ca.SX.sym("u", dyn.NU_PM)
    h, h_ub = [ca.dot(us, us)], [accel_max ** 2]
    if thrust_limit is not None:
        a_norm = ca.sqrt(ca.dot(us, us) + 1e-6)
        h.append(mass * a_norm / 4.0 - thrust_limit(ca.dot(xs[3:6], us) / a_norm))
        h_ub.append(0.0)
    path = ca.Function("cone", [xs, us], [ca.vertcat(*h)])
    x0 = np.concatenate([np.asarray(start_W, float), np.asarray(start_velocity_W, float)])
    inf = np.full(dyn.NX_PM, np.inf)
    x_lb = -inf.copy()
    x_lb[2] = min_altitude
    prob = ShootingProblem(step=step, nx=dyn.NX_PM, nu=dyn.NU_PM, x0=x0, x_lb=x_lb, x_ub=inf,
                           u_lb=np.full(3, -accel_max), u_ub=np.full(3, accel_max), targets=targets, nodes=nodes,
                           path=path, h_lb=np.full(len(h), -np.inf), h_ub=np.array(h_ub),
                           x_final=([3, 4, 5], [0.0, 0.0, 0.0]) if end_at_rest else None)
    t_guess, X_guess = _straight_guess(x0[:3], targets, nodes, accel_max)
    U_guess = np.tile([[0.0], [0.0], [gravity]], (1, len(targets) * nodes))
    sol = solve_shooting(prob, t_guess=t_guess, X_guess=X_guess, U_guess=U_guess, max_iter=max_iter, tol=tol)
    return replace(sol, name="point_mass")


def _straight_guess(start, targets, nodes, accel):
    """Straight lines between target centres, leg times of a rest-to-rest dash at ``accel/2``."""
    pts = [np.asarray(start, float)] + [t.center_W for t in targets]
    t_legs, X = [], [np.concatenate([pts[0], np.zeros(3)])]
    for a, b in zip(pts[:-1], pts[1:]):
        d = float(np.linalg.norm(b - a))
        tl = max(2.0 * math.sqrt(d / (0.5 * accel)), 0.05)
        t_legs.append(tl)
        for s in np.linspace(0, 1, nodes + 1)[1:]:
            X.append(np.concatenate([a + s * (b - a), (b - a) / tl]))
    return np.array(t_legs), np.array(X).T


# --- stage (b): full rigid body --------------------------------------------------------------

def solve_full_route(model, start_W, start_yaw: float, targets: list[Target], warm: ShootingSolution, *,
                     settings: PlannerSettings) -> ShootingSolution:
    """Time-optimal full rigid body through ``targets``, from hover at ``start_W`` (m) heading ``start_yaw`` (rad).

    ``warm`` is the point-mass stage on the same legs and nodes.
    """
    import casadi as ca

    n, K = settings.nodes, len(targets) * settings.nodes
    step = dyn.rigid_body_step(model, substeps=settings.substeps)
    t_hover = model.hover_thrusts()
    x0 = np.concatenate([start_W, np.zeros(3), _yaw_quat(start_yaw), np.zeros(3), t_hover])
    x_lb = np.concatenate([np.full(10, -np.inf), -model.rate_max_B, np.full(4, model.thrust_min)])
    x_lb[2] = settings.min_altitude
    x_ub = np.concatenate([np.full(10, np.inf), model.rate_max_B, np.full(4, model.thrust_max)])
    Xs, Us = ca.SX.sym("X", dyn.NX_RB, K + 1), ca.SX.sym("U", dyn.NU_RB, K)
    w_n = ca.DM(1.0 / model.rate_max_B)
    lag = (Us - Xs[13:17, :K]) / model.thrust_max
    reg = settings.regularisation / K * (ca.sumsqr(Xs[10:13, :] * ca.repmat(w_n, 1, K + 1)) + ca.sumsqr(lag))
    xs, us = ca.SX.sym("x", dyn.NX_RB), ca.SX.sym("u", dyn.NU_RB)
    v_axial = (dyn.rotation(xs[6:10]).T @ xs[3:6])[2]
    limit = model.thrust_limit(v_axial)
    path = ca.Function("inflow", [xs, us], [ca.vertcat(xs[13:17] - limit, us - limit)])
    prob = ShootingProblem(step=step, nx=dyn.NX_RB, nu=dyn.NU_RB, x0=x0, x_lb=x_lb, x_ub=x_ub,
                           u_lb=np.full(4, model.thrust_min), u_ub=np.full(4, model.thrust_max), targets=targets,
                           nodes=n, path=path, h_lb=np.full(8, -np.inf), h_ub=np.zeros(8),
                           regularisation=ca.Function("reg", [Xs, Us], [reg]))
    X_guess, U_guess = _rigid_body_guess(model, warm, start_yaw, n)
    sol = solve_shooting(prob, t_guess=warm.t_legs, X_guess=X_guess, U_guess=U_guess,
                         max_iter=settings.max_iter, tol=settings.tol)
    return replace(sol, name="full")


def _yaw_quat(yaw: float) -> np.ndarray:
    return np.array([math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)])


def _quat_from_matrix(R: np.ndarray) -> np.ndarray:
    """[w, x, y, z] of a rotation matrix (Shepperd's method)."""
    tr = np.trace(R)
    if tr > 0:
        s = 2.0 * math.sqrt(1.0 + tr)
        q = [0.25 * s, (R[2, 1] - R[1, 2]) / s, (R[0, 2] - R[2, 0]) / s, (R[1, 0] - R[0, 1]) / s]
    else:
        i = int(np.argmax(np.diag(R)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = 2.0 * math.sqrt(1.0 + R[i, i] - R[j, j] - R[k, k])
        q = np.zeros(4)
        q[0] = (R[k, j] - R[j, k]) / s
        q[1 + i] = 0.25 * s
        q[1 + j] = (R[j, i] + R[i, j]) / s
        q[1 + k] = (R[k, i] + R[i, k]) / s
    return np.asarray(q, float)


def _rigid_body_guess(model, warm: ShootingSolution, yaw: float, n: int):
    """States and inputs from the point-mass stage: z_B along the thrust, nose as near ``yaw`` as it allows."""
    K = warm.U.shape[1]
    a = np.concatenate([warm.U, warm.U[:, -1:]], axis=1)  # thrust acceleration per node, (3, K+1)
    a[:, 0] = [0.0, 0.0, GRAVITY]
    heading = np.array([math.cos(yaw), math.sin(yaw), 0.0])
    quats, prev = [], None
    for k in range(K + 1):
        z = a[:, k] / max(np.linalg.norm(a[:, k]), 1e-9)
        y = np.cross(z, heading)
        if np.linalg.norm(y) < 1e-6:
            y = np.cross(z, [0.0, 0.0, 1.0]) if abs(z[2]) < 0.99 else np.array([0.0, 1.0, 0.0])
        y /= np.linalg.norm(y)
        q = _quat_from_matrix(np.column_stack([np.cross(y, z), y, z]))
        if prev is not None and q @ prev < 0:
            q = -q
        quats.append(q)
        prev = q
    Q = np.array(quats).T
    dt = np.repeat(warm.t_legs / n, n)
    omega = np.zeros((3, K + 1))
    for k in range(K):  # ω_B ≈ 2 vec(q_k* ⊗ q_{k+1}) / dt
        q0, q1 = Q[:, k], Q[:, k + 1]
        w0, v0, w1, v1 = q0[0], -q0[1:], q1[0], q1[1:]
        vec = w0 * v1 + w1 * v0 + np.cross(v0, v1)
        omega[:, k] = np.clip(2.0 * vec / dt[k], -model.rate_max_B, model.rate_max_B)
    B_inv = np.linalg.inv(model.allocation)
    T = np.array([B_inv @ np.array([model.mass * np.linalg.norm(a[:, k]), 0, 0, 0]) for k in range(K + 1)]).T
    T = np.clip(T, model.thrust_min, model.thrust_max)
    X = np.vstack([warm.X, Q, omega, T])
    return X, T[:, 1:].copy()


# --- both stages ----------------------------------------------------------------------------

def plan_stages(model, track, laps: int, settings: PlannerSettings) -> tuple[list[Target], ShootingSolution, ShootingSolution]:
    """Run stage (a) then stage (b) for ``laps`` laps of ``track``, from hover at the start pose.

    Raises:
        RacemjError: bad laps or settings, or IPOPT failing in the full stage.
    """
    targets = route_targets(track, laps, gate_margin=settings.gate_margin, waypoint_radius=settings.waypoint_radius)
    start = np.array(track.start_position_W, float)
    drag = model.rho * float(model.cda_B[0]) / (2.0 * model.mass)
    pm = solve_point_mass_route(start, targets, accel_max=4.0 * model.thrust_max / model.mass, drag_per_mass=drag,
                                thrust_limit=model.thrust_limit, mass=model.mass, nodes=settings.nodes, max_iter=settings.max_iter,
                                min_altitude=settings.min_altitude)
    full = solve_full_route(model, start, float(track.start_yaw), targets, pm, settings=settings)
    if not full.success:
        raise RacemjError(f"{model.name} on {track.name}: the full-model solve did not converge "
                          f"(IPOPT: {full.status} after {full.iterations} iterations); try more --nodes")
    return targets, pm, full
