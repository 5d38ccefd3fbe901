"""The pilot's laws as compiled scalar functions (:func:`racemj.jit.hot`, no allocation).

Each is one small law, named by what it returns; angles in rad, positions in W (m), speeds m/s.
They run inside the simulator's compiled step; :mod:`racemj.guidance.pilot` composes them.
"""

from __future__ import annotations

import math

from ..conventions import GRAVITY
from ..jit import hot

TWO_PI = 2.0 * math.pi

# Results of gate_crossing().
CROSS_NONE = 0
"""The segment did not cross the gate plane in the flight direction."""
CROSS_OPENING = 1
"""It crossed the plane in the flight direction inside the opening."""
CROSS_OUTSIDE = 2
"""It crossed the plane in the flight direction outside the opening (a miss)."""


@hot
def wrap_angle(a: float) -> float:
    """Wrap an angle to (−π, π], rad."""
    w = a - TWO_PI * math.floor((a + math.pi) / TWO_PI)  # [−π, π) up to rounding
    if w <= -math.pi:
        w += TWO_PI
    elif w > math.pi:
        w -= TWO_PI
    return w


@hot
def heading_to(x: float, y: float, xt: float, yt: float) -> float:
    """Eq 9 (the spec's corrected form): bearing from ``(x, y)`` to the target ``(xt, yt)``.

    ``ψ_ref = atan2(y_t − y, x_t − x)``, rad in (−π, π], measured from +x_W towards +y_W.
    """
    return math.atan2(yt - y, xt - x)


@hot
def reached_waypoint(x: float, y: float, xt: float, yt: float, radius: float) -> bool:
    """Eq 8: the horizontal distance to the target ``√((x_t−x)² + (y_t−y)²)`` is below ``radius`` (m)."""
    dx = xt - x
    dy = yt - y
    return dx * dx + dy * dy < radius * radius


@hot
def turn_heading_change(x0: float, y0: float, x1: float, y1: float, x2: float, y2: float) -> float:
    """|Δψ| at waypoint 1 between legs 0→1 and 1→2 (top view), rad in [0, π]."""
    return abs(wrap_angle(math.atan2(y2 - y1, x2 - x1) - math.atan2(y1 - y0, x1 - x0)))


@hot
def turn_entry_speed(delta_psi: float, lateral_accel_limit: float, top_speed: float, min_speed: float,
                     excursion: float) -> float:
    """Speed at which the pilot can take a turn of ``delta_psi`` (rad) at a waypoint, m/s.

    The pilot starts turning at the waypoint (eq 8 switches there) on an arc of radius
    ``R = v²/a_lat``; after turning by Δψ the drone lies ``R (1 − cos Δψ)`` wide of the new
    leg. Allowing an excursion ``e`` (m) gives

        v = √(a_lat · e / (1 − cos Δψ)),   1 − cos Δψ = 2 sin²(Δψ/2),

    clipped to ``[min_speed, top_speed]``. Non-increasing in |Δψ|: a straight (Δψ → 0) is
    flown at top speed; 90° with a_lat = 8 m/s², e = 1 m gives 2.83 m/s.
    """
    s = math.sin(0.5 * abs(delta_psi))
    denom = 2.0 * s * s
    if denom * top_speed * top_speed <= lateral_accel_limit * excursion:
        v = top_speed
    else:
        v = math.sqrt(lateral_accel_limit * excursion / denom)
    return min(top_speed, max(min_speed, v))


@hot
def speed_command(dist_to_target: float, v_entry: float, top_speed: float, brake_decel: float) -> float:
    """Braking profile: the fastest speed from which ``v_entry`` is reached at the target, m/s.

    ``v = min(v_top, √(v_entry² + 2 a_brake d))`` with ``d`` the distance to the target (m):
    top speed far away, ``v_entry`` at the waypoint.
    """
    d = max(dist_to_target, 0.0)
    return min(top_speed, math.sqrt(v_entry * v_entry + 2.0 * brake_decel * d))


@hot
def rate_limit(value: float, target: float, max_rate: float, dt: float) -> float:
    """Move ``value`` towards ``target`` by at most ``max_rate · dt``."""
    step = max_rate * dt
    if target > value + step:
        return value + step
    if target < value - step:
        return value - step
    return target


@hot
def slew_angle(value: float, target: float, max_rate: float, dt: float) -> float:
    """Turn angle ``value`` towards ``target`` the short way round by at most ``max_rate · dt``;
    the result is wrapped to (−π, π], rad."""
    return wrap_angle(value + rate_limit(0.0, wrap_angle(target - value), max_rate, dt))


@hot
def gate_crossing(x0: float, y0: float, z0: float, x1: float, y1: float, z1: float,
                  cx: float, cy: float, cz: float, yaw: float, width: float, height: float) -> int:
    """Did the step ``p0 → p1`` cross the gate's plane, and where?

    The gate plane passes through the centre ``c`` with horizontal normal
    ``n = (cos yaw, sin yaw, 0)`` (the flight direction). A crossing in the flight direction
    goes from ``(p0 − c)·n < 0`` to ``(p1 − c)·n ≥ 0``; it is inside the opening when the
    crossing point is within ``width/2`` sideways and ``height/2`` vertically of ``c``.

    Returns:
        CROSS_NONE, CROSS_OPENING or CROSS_OUTSIDE.
    """
    nx = math.cos(yaw)
    ny = math.sin(yaw)
    s0 = (x0 - cx) * nx + (y0 - cy) * ny
    s1 = (x1 - cx) * nx + (y1 - cy) * ny
    if not (s0 < 0.0 <= s1):
        return CROSS_NONE
    t = s0 / (s0 - s1)
    qx = x0 + t * (x1 - x0)
    qy = y0 + t * (y1 - y0)
    qz = z0 + t * (z1 - z0)
    lateral = -(qx - cx) * ny + (qy - cy) * nx
    if abs(lateral) <= 0.5 * width and abs(qz - cz) <= 0.5 * height:
        return CROSS_OPENING
    return CROSS_OUTSIDE


@hot
def crossed_gate(x0: float, y0: float, z0: float, x1: float, y1: float, z1: float,
                 cx: float, cy: float, cz: float, yaw: float, width: float, height: float) -> bool:
    """True when the step ``p0 → p1`` passed through the gate's opening in the flight direction
    (see :func:`gate_crossing`)."""
    return gate_crossing(x0, y0, z0, x1, y1, z1, cx, cy, cz, yaw, width, height) == CROSS_OPENING


@hot
def reached_waypoint_3d(x: float, y: float, z: float, xt: float, yt: float, zt: float, radius: float) -> bool:
    """Eq 8 in 3-D: the distance to the target ``|p_t − p|`` is below ``radius`` (m). Used where a waypoint has a
    neighbour straight above or below it (Split-S's stacked gates), which the top-view distance cannot tell apart."""
    dx = xt - x
    dy = yt - y
    dz = zt - z
    return dx * dx + dy * dy + dz * dz < radius * radius


BRAKE_EXPONENT_MAX = 50.0
"""Cap on ``2 c d`` in :func:`speed_command_drag` (e⁵⁰: far beyond any top speed)."""


@hot
def speed_command_drag(dist_to_target: float, v_entry: float, top_speed: float, brake_decel: float,
                       drag_per_mass: float) -> float:
    """Braking profile with body drag helping: the fastest speed from which ``v_entry`` is reached at the target, m/s.

    Braking at ``v̇ = −(a + c v²)`` (``a`` = ``brake_decel`` from the tilted thrust, ``c`` = ``ρ CdA/(2m)`` =
    ``drag_per_mass`` in 1/m) covers ``d = ln((a + c v²)/(a + c v_e²)) / (2c)`` from ``v`` down to ``v_e``, so

        v = √(((a + c v_e²) e^{2 c d} − a) / c),

    clipped to ``top_speed``; as ``c → 0`` it tends to :func:`speed_command`'s ``√(v_e² + 2 a d)``.
    """
    d = max(dist_to_target, 0.0)
    c = drag_per_mass
    if c <= 0.0:
        return speed_command(d, v_entry, top_speed, brake_decel)
    a = brake_decel
    v2 = ((a + c * v_entry * v_entry) * math.exp(min(2.0 * c * d, BRAKE_EXPONENT_MAX)) - a) / c
    return min(top_speed, math.sqrt(max(v2, 0.0)))


OBLIQUE_TOLERANCE = 1e-6
"""Slack on ``cos α₀`` in :func:`oblique_brake_factor`, so a gate entered at exactly ``α₀`` (rounding) keeps 1, –."""


@hot
def oblique_brake_factor(x0: float, y0: float, x1: float, y1: float, gate_yaw: float, ref_angle: float) -> float:
    """Share of the braking deceleration the pilot plans with for a gate entered off its normal, –.

    The leg ``(x0, y0) → (x1, y1)`` (top view) enters the gate at ``α`` = the angle between its direction and the
    gate's normal ``(cos yaw, sin yaw)``. Seen along the flight line the opening is ``W cos α`` wide and both the
    leg in and the leg out pass the pole on the inside of the turn at ``(W/2 + r_pole) cos α``, so the overshoot the
    velocity loop's lag leaves at the turn (it grows with the deceleration braked at) must shrink in proportion:

        f = min(1, cos α / cos α₀),   α₀ = ``ref_angle``,

    1 up to ``α₀`` (45°: the bisector gate of a 90° turn) and towards 0 for a gate entered edge-on.
    """
    dx = x1 - x0
    dy = y1 - y0
    d = math.sqrt(dx * dx + dy * dy)
    if d <= 1e-9:
        return 1.0
    c = (dx * math.cos(gate_yaw) + dy * math.sin(gate_yaw)) / d
    c_ref = math.cos(ref_angle)
    if c >= c_ref - OBLIQUE_TOLERANCE:
        return 1.0
    return max(c, 0.0) / c_ref


# --- the limit pilot's envelope (racemj.guidance.envelope) --------------------------------------------------------

ENVELOPE_BISECTIONS = 52
"""Bisection steps of :func:`envelope_tilt` (π/2 / 2⁵²: at the last bit of the angle), –."""


@hot
def full_thrust_accel(t0: float, t1: float, t2: float, v_axial: float) -> float:
    """Full-throttle specific thrust of the four rotors at axial inflow ``v_axial`` (m/s), m/s²:
    ``a_T = t0 + t1 V_a + t2 V_a²`` (:func:`racemj.planning.model.fit_thrust_inflow` × 4/m), at least 0."""
    return max(t0 + (t1 + t2 * v_axial) * v_axial, 0.0)


@hot
def envelope_tilt(speed: float, t0: float, t1: float, t2: float, margin: float) -> float:
    """Largest tilt at which ``margin`` (η) of the full-throttle thrust still holds the weight in level flight at
    horizontal ``speed`` (m/s), rad: the root of

        η a_T(v sin θ) cos θ = g,

    the rotors' axial inflow ``v sin θ`` taking thrust away (:func:`full_thrust_accel`, non-increasing in the
    inflow, so the left side falls with θ and the root is unique), found by :data:`ENVELOPE_BISECTIONS`
    bisections on [0, π/2]. 0 where the thrust cannot hold the weight at all; at rest ``acos(g / (η a_T(0)))``."""
    if margin * full_thrust_accel(t0, t1, t2, 0.0) <= GRAVITY:
        return 0.0
    lo = 0.0
    hi = 0.5 * math.pi
    for _ in range(ENVELOPE_BISECTIONS):
        mid = 0.5 * (lo + hi)
        if margin * full_thrust_accel(t0, t1, t2, speed * math.sin(mid)) * math.cos(mid) > GRAVITY:
            lo = mid
        else:
            hi = mid
    return lo
