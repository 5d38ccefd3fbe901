"""The FPV pilot's parameters: switch radius (eq 8), throttle management, rates and tilt.

Defaults live in ``default_pilot.yaml`` (units in the key names); :func:`load_pilot` converts
them once to SI. :meth:`PilotParams.as_array` packs them for the compiled pilot; the ``P_*``
constants name the slots.
"""

from __future__ import annotations

import functools
import math
from dataclasses import MISSING, dataclass, fields
from pathlib import Path
from typing import Any

import numpy as np

from ..control.attitude import tilt_acceleration_limit
from ..conventions import DEG
from ..errors import config_error
from ..yamlio import check_keys, load_yaml, number

DEFAULT_PILOT_FILE = Path(__file__).resolve().parent / "default_pilot.yaml"

# Slots of PilotParams.as_array(), in field order.
(P_SWITCH_RADIUS, P_TOP_SPEED, P_ACCEL, P_BRAKE_DECEL, P_LATERAL_ACCEL_LIMIT, P_TURN_EXCURSION,
 P_MIN_TURN_SPEED, P_YAW_RATE_LIMIT, P_VELOCITY_GAIN, P_BRAKE_DRAG, P_RACING_LINE, P_GATE_CLEARANCE,
 P_BRAKE_LEAD, P_TILT_PRESENT_HEADING, P_CLIMB_DECEL, P_OBLIQUE_ENTRY, P_VERTICAL_BRAKE,
 P_OBLIQUE_AIM_OFFSET, P_THRUST_ACCEL0, P_THRUST_ACCEL1, P_THRUST_ACCEL2, P_THRUST_MARGIN,
 P_HOLD_GAIN, P_QUATERNION_ATTITUDE) = range(24)
P_SIZE = 24


@dataclass(frozen=True)
class PilotParams:
    """How the simulated FPV pilot flies (SI units). Defaults: :func:`default_pilot`.

    Attributes:
        switch_radius: eq 8: the next waypoint becomes the target when the horizontal
            distance to the present one is below this, m (the paper: 0.25 m).
        top_speed: horizontal speed the pilot accelerates to on straights, m/s.
        accel: how fast the speed command may rise (throttle up), m/s².
        brake_decel: deceleration the pilot plans with when braking for a turn, m/s².
        lateral_accel_limit: lateral acceleration the pilot accepts in a turn, m/s².
        turn_excursion: how far the pilot lets the drone swing wide of the next leg after a
            waypoint, m; with ``lateral_accel_limit`` it sets the turn-entry speed.
        min_turn_speed: slowest turn-entry speed, m/s.
        yaw_rate_limit: slew limit of the yaw (nose) reference, rad/s.
        velocity_gain: how hard the pilot corrects a velocity error, 1/s: the commanded
            acceleration is ``velocity_gain · (v_cmd − v)`` (before the tilt limit).
        brake_drag: the body drag the pilot counts on when braking, ``ρ·CdA/(2m)``, 1/m: the braking
            profile plans a deceleration ``brake_decel + brake_drag · v²`` (0: the paper's constant
            deceleration).
        racing_line: 1: fly a racing line (aim inside each gate opening towards the inside of the turn
            after it, turn-entry speeds from the room the openings give, :mod:`racemj.guidance.envelope`);
            0: straight at the gate centres (the paper).
        gate_clearance: with ``racing_line``, the clearance kept between the drone's edge and a pole
            (or bar) when aiming inside an opening, m.
        brake_lead: how much earlier the pilot brakes than the braking profile says, s of flight at the present
            speed command: the profile is evaluated ``brake_lead · v_cmd`` closer to the turn, so a drone whose
            velocity loop lags its command by that time still reaches the turn-entry speed at the turn
            (0: the paper's pilot).
        tilt_present_heading: 1: the cascade turns the desired acceleration into roll and pitch about the drone's
            present heading, so a nose that lags its reference (the yaw axis is the slowest) does not turn the thrust
            away from where the pilot wants to go; 0: about the commanded heading (the paper's cascade).
        climb_decel: vertical deceleration the altitude reference plans with at the top of a climb, m/s²: on a climb
            the reference rises no faster than ``√(2 a (z_target − z_ref))``, so the climb ends gently instead of at
            once (the altitude hold then asks ``−k_d ż``, about ``−g`` after a 2–3 m/s climb, the collective and with
            it the attitude authority drop to nothing, and the drone tumbles); 0: no limit (the paper's pilot).
            Flat tracks and descents are not affected.
        oblique_entry: entry angle ``α₀`` (between the flight line into a gate and the gate's normal) beyond which
            the pilot brakes more gently for the gate and aims away from its inside pole, rad: an opening entered at
            ``α`` is ``W cos α`` wide seen along the flight line, and both the leg in and the leg out pass the pole on
            the inside of the turn at only ``(W/2 + r_pole) cos α``, so the planned braking deceleration (whose
            velocity-loop lag sets how far the drone overshoots into the turn) is scaled by ``cos α / cos α₀``
            (:func:`racemj.guidance.laws.oblique_brake_factor`); 0: never (the paper's pilot). 45° leaves the
            bisector gates of 90° turns (the flat tracks) as they were.
        vertical_brake: share of the braking deceleration the pilot plans with on a leg that changes altitude (by
            more than :data:`racemj.guidance.pilot.CLIMB_LEG_M`), –: there the altitude hold takes part of the thrust
            the tilt limit leaves, so less is left to brake with; 0: the full deceleration (the paper's pilot).
        oblique_aim_offset: with ``racing_line``, how far the aim point of a gate entered beyond ``oblique_entry``
            moves from the centre away from the inside pole (towards the outside of the turn), m; 0: none.
        thrust_accel0, thrust_accel1, thrust_accel2: the full-throttle specific thrust of the four rotors at axial
            inflow ``V_a``, ``a_T = t0 + t1 V_a + t2 V_a²`` (m/s², 1/s, 1/m; :mod:`racemj.guidance.envelope`): with
            ``t0`` > 0 the speed command rises at most at ``g tan θ(v)``, the tilt at which ``thrust_margin`` of that
            thrust holds the weight at the present speed ``v`` (:func:`racemj.guidance.laws.envelope_tilt`), and at
            most at ``accel``; ``t0`` = 0: at ``accel`` (the paper's pilot).
        thrust_margin: the share ``η`` of that thrust, –.
        hold_gain: at the hold point before a stacked gate (where the pilot waits until at the gate's height), the
            speed command is at most this times the distance to the point, 1/s (the braking profile ``√(2 a d)`` has
            no bound on its gain as ``d → 0``), and the nose turns to the way through the gate, not to the point (the
            bearing of a point centimetres away swings round, and the gate is where the pilot goes next); 0:
            neither (the paper's pilot).
        quaternion_attitude: 1: the cascade's attitude loop in the velocity and pilot modes is the tilt-prioritised
            quaternion loop (:func:`racemj.control.cascade.quaternion_attitude_tick`: thrust axis first, then the
            heading, regular at any tilt; ``tilt_present_heading`` has no part in it); 0: the ZYX Euler-angle PIDs
            (the paper's cascade, singular at 90° of pitch).
    """

    switch_radius: float
    top_speed: float
    accel: float
    brake_decel: float
    lateral_accel_limit: float
    turn_excursion: float
    min_turn_speed: float
    yaw_rate_limit: float
    velocity_gain: float
    brake_drag: float = 0.0
    racing_line: float = 0.0
    gate_clearance: float = 0.25
    brake_lead: float = 0.0
    tilt_present_heading: float = 0.0
    climb_decel: float = 0.0
    oblique_entry: float = 0.0
    vertical_brake: float = 0.0
    oblique_aim_offset: float = 0.0
    thrust_accel0: float = 0.0
    thrust_accel1: float = 0.0
    thrust_accel2: float = 0.0
    thrust_margin: float = 0.0
    hold_gain: float = 0.0
    quaternion_attitude: float = 0.0

    def __post_init__(self) -> None:
        validate_pilot({f.name: getattr(self, f.name) for f in fields(self)}, None)

    def as_array(self) -> np.ndarray:
        """The parameters as a float64 vector, shape (P_SIZE,), indexed by the ``P_*`` constants."""
        return np.array([getattr(self, f.name) for f in fields(self)], dtype=np.float64)


# YAML key -> (field, factor to SI). Keys carry their units.
_YAML_KEYS = {
    "switch_radius_m": ("switch_radius", 1.0),
    "top_speed_m_s": ("top_speed", 1.0),
    "accel_m_s2": ("accel", 1.0),
    "brake_decel_m_s2": ("brake_decel", 1.0),
    "lateral_accel_limit_m_s2": ("lateral_accel_limit", 1.0),
    "turn_excursion_m": ("turn_excursion", 1.0),
    "min_turn_speed_m_s": ("min_turn_speed", 1.0),
    "yaw_rate_limit_deg_s": ("yaw_rate_limit", DEG),
    "velocity_gain_per_s": ("velocity_gain", 1.0),
    "brake_drag_per_m": ("brake_drag", 1.0),
    "racing_line": ("racing_line", 1.0),
    "gate_clearance_m": ("gate_clearance", 1.0),
    "brake_lead_s": ("brake_lead", 1.0),
    "tilt_present_heading": ("tilt_present_heading", 1.0),
    "climb_decel_m_s2": ("climb_decel", 1.0),
    "oblique_entry_deg": ("oblique_entry", DEG),
    "vertical_brake": ("vertical_brake", 1.0),
    "oblique_aim_offset_m": ("oblique_aim_offset", 1.0),
    "thrust_accel0_m_s2": ("thrust_accel0", 1.0),
    "thrust_accel1_per_s": ("thrust_accel1", 1.0),
    "thrust_accel2_per_m": ("thrust_accel2", 1.0),
    "thrust_margin": ("thrust_margin", 1.0),
    "hold_gain_per_s": ("hold_gain", 1.0),
    "quaternion_attitude": ("quaternion_attitude", 1.0),
}
_SIGNED_FIELDS = ("thrust_accel1", "thrust_accel2")
"""Fields of any sign (a fit's slope and curvature of the thrust lost to inflow)."""
_NONNEG_FIELDS = ("brake_drag", "racing_line", "gate_clearance", "brake_lead", "tilt_present_heading",
                  "climb_decel", "oblique_entry", "vertical_brake", "oblique_aim_offset", "thrust_accel0",
                  "thrust_margin", "hold_gain", "quaternion_attitude")
"""Fields that may be 0 (every other one must be > 0)."""
_OPTIONAL_KEYS = ("brake_drag_per_m", "racing_line", "gate_clearance_m", "brake_lead_s", "tilt_present_heading",
                  "climb_decel_m_s2", "oblique_entry_deg", "vertical_brake", "oblique_aim_offset_m",
                  "thrust_accel0_m_s2", "thrust_accel1_per_s", "thrust_accel2_per_m", "thrust_margin",
                  "hold_gain_per_s", "quaternion_attitude")
"""Keys a pilot file may leave out even in the shipped default file (their dataclass defaults: the paper's pilot)."""
_KEY_OF_FIELD = {f: k for k, (f, _) in _YAML_KEYS.items()}


def validate_pilot(values: dict[str, float], source: Any) -> None:
    """Check SI field values (``{field: value}``): signs and ranges. Errors name the YAML key and give
    the value in the key's units. (The accelerations are checked against the controller's tilt limit,
    the one tilt limit of a run, by :func:`check_pilot_against_tilt`.)"""
    def err(field: str, allowed: str):
        key = _KEY_OF_FIELD[field]
        return config_error(source, key, values[field] / _YAML_KEYS[key][1], allowed)

    for field, v in values.items():
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise err(field, "a finite number")
        if field in _SIGNED_FIELDS:
            continue
        if field in _NONNEG_FIELDS:
            if v < 0:
                raise err(field, "a finite number >= 0")
        elif v <= 0:
            raise err(field, "a finite number > 0")
    if values.get("racing_line", 0.0) not in (0.0, 1.0):
        raise err("racing_line", "0 (straight at the gate centres) or 1 (racing line)")
    if values.get("tilt_present_heading", 0.0) not in (0.0, 1.0):
        raise err("tilt_present_heading", "0 (tilt about the commanded heading) or 1 (about the present heading)")
    if values.get("quaternion_attitude", 0.0) not in (0.0, 1.0):
        raise err("quaternion_attitude", "0 (ZYX Euler-angle attitude loop) or 1 (quaternion, tilt first)")
    if values.get("thrust_margin", 0.0) > 1.0:
        raise err("thrust_margin", "a share in [0, 1]")
    if values.get("thrust_accel0", 0.0) > 0.0 and not values.get("thrust_margin", 0.0) > 0.0:
        raise err("thrust_margin", "a share in (0, 1] where thrust_accel0_m_s2 > 0")
    if values.get("vertical_brake", 0.0) > 1.0:
        raise err("vertical_brake", "a share in [0, 1]")
    if values.get("oblique_entry", 0.0) >= 0.5 * math.pi:
        raise err("oblique_entry", "an angle in [0, 90) deg")
    if values["min_turn_speed"] > values["top_speed"]:
        raise err("min_turn_speed", f"at most top_speed_m_s = {values['top_speed']}")


def check_pilot_against_tilt(params: PilotParams, max_tilt: float, source: Any = None) -> None:
    """A level-flying quadrotor tilted by θ can accelerate horizontally at most ``g·tan θ`` (before drag),
    so no acceleration limit of the pilot may exceed that at the controller's tilt limit ``max_tilt`` (rad)."""
    a_max = tilt_acceleration_limit(max_tilt)
    for name in ("accel", "brake_decel", "lateral_accel_limit"):
        value = getattr(params, name)
        if value > a_max:
            raise config_error(source, _KEY_OF_FIELD[name], value,
                               f"at most g*tan(max_tilt) = {a_max:.2f} m/s2 at the gains' tilt limit "
                               f"{max_tilt / DEG:.0f} deg (the tilt limit allows no more)")


def pilot_from_dict(data: dict, source: str | Path | None = None,
                    base: PilotParams | None = None) -> PilotParams:
    """Build :class:`PilotParams` from a mapping with unit-named keys.

    Keys missing from ``data`` keep the values of ``base`` (default: :func:`default_pilot`).
    """
    if not isinstance(data, dict):
        raise config_error(source, "(top level)", data, "a mapping of pilot keys")
    check_keys(data, _YAML_KEYS, source)
    values: dict[str, float] = {}
    for key, (field, factor) in _YAML_KEYS.items():
        if key in data:
            signed = field in _SIGNED_FIELDS
            values[field] = number(data[key], source, key, positive=not signed and field not in _NONNEG_FIELDS,
                                   nonneg=field in _NONNEG_FIELDS) * factor
    missing = [f for f in fields(PilotParams) if f.name not in values]
    if missing and base is None and all(f.default is not MISSING for f in missing):
        values.update({f.name: f.default for f in missing})  # only optional keys left out: the paper's values
    elif missing:
        base = base if base is not None else default_pilot()
        values = {f.name: values.get(f.name, getattr(base, f.name)) for f in fields(PilotParams)}
    validate_pilot(values, source)
    return PilotParams(**values)


def load_pilot(path: str | Path | None = None) -> PilotParams:
    """Load pilot parameters from ``path`` (default: the shipped ``default_pilot.yaml``)."""
    if path is None:
        return default_pilot()
    path = Path(path)
    return pilot_from_dict(load_yaml(path), path)


@functools.cache
def default_pilot() -> PilotParams:
    """The shipped defaults (``default_pilot.yaml``, which must set every key)."""
    data = load_yaml(DEFAULT_PILOT_FILE)
    missing = [k for k in _YAML_KEYS if k not in data and k not in _OPTIONAL_KEYS]
    if missing:
        raise config_error(DEFAULT_PILOT_FILE, missing[0], None, "required in the default pilot file")
    return pilot_from_dict(data, DEFAULT_PILOT_FILE)
