"""The :class:`Simulator`: owns ``MjModel``/``MjData`` for one vehicle and runs the compiled step.

Everything the compiled loop needs is packed here once: parameters from the vehicle's propulsion,
geometry read back from the compiled model (mass, centre of mass, rotor positions, spin axes —
never re-typed), the mixer from that geometry, gains, and (optionally) a track for the pilot.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np

from ..airframe.mass import assembly_mass
from ..control.allocation import allocation_matrix, mixer_matrix
from ..control.attitude import tilt_acceleration_limit
from ..control.gains import DEFAULT_GAINS, POS_X, POS_Y, CascadeGains, load_gains
from ..control.pid import OUT_MAX, OUT_MIN, PID_STATE_SIZE
from ..conventions import AIR_DENSITY, GRAVITY
from ..errors import RacemjError
from ..guidance.params import PilotParams, default_pilot
from ..guidance.pilot import OUT_SIZE, pilot_reset, turn_speeds
from ..mjcf import build_spec, precise_xml, scene_spec_xml
from ..paths import MODELS_DIR
from ..physics.propeller import hover_induced_velocity
from ..tracks.track import GATE_COLS, Track
from ..vehicle import Vehicle
from . import kernel
from .layout import *  # noqa: F403


def model_dir(name: str) -> Path:
    """Folder of a shipped generated model, ``models/<NAME>``."""
    return MODELS_DIR / name


def compile_model(vehicle: Vehicle) -> mujoco.MjModel:
    """The vehicle's MuJoCo model with its scene: the committed files for a seed airframe,
    otherwise generated in memory from the same builder (same result, see tests)."""
    scene = model_dir(vehicle.name) / "scene.xml"
    if vehicle.is_seed and scene.is_file():
        return mujoco.MjModel.from_xml_path(str(scene))
    spec = build_spec(vehicle.airframe, assembly_mass(vehicle.airframe))
    drone_xml = precise_xml(spec)
    return mujoco.MjModel.from_xml_string(scene_spec_xml("drone.xml", vehicle.name), {"drone.xml": drone_xml.encode()})


def default_gains(vehicle: Vehicle) -> CascadeGains:
    """Tuned gains saved with the model (``models/<NAME>/gains.yaml``) if present, else the defaults."""
    path = model_dir(vehicle.name) / "gains.yaml"
    if vehicle.is_seed and path.is_file():
        return load_gains(path)
    return DEFAULT_GAINS


@dataclass(frozen=True)
class Geometry:
    """What the controller needs to know about the compiled model (SI, body frame B).

    Attributes:
        mass: total mass, kg.
        com_B: centre of mass, m, (3,).
        inertia_B: inertia about the COM, kg·m², (3, 3).
        rotor_B: rotor hub positions relative to the frame origin, m, (4, 3).
        spin: spin sign per motor (+1 CCW from above), (4,).
        rotor_inertia: rotating inertia about each spin axis, kg·m², (4,).
    """

    mass: float
    com_B: np.ndarray
    inertia_B: np.ndarray
    rotor_B: np.ndarray
    spin: np.ndarray
    rotor_inertia: np.ndarray


def read_geometry(model: mujoco.MjModel) -> Geometry:
    """Mass properties and rotor layout as MuJoCo compiled them (at the reference pose)."""
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    frame = model.body("frame").id
    rotors = [model.body(f"rotor{n}").id for n in range(1, 5)]
    if rotors != list(range(frame + 1, frame + 5)):
        raise RacemjError("model: rotor bodies rotor1..4 must directly follow the frame body")
    R = data.xmat[frame].reshape(3, 3)
    p0 = data.xpos[frame]
    mass = float(model.body_subtreemass[frame])
    com_W = data.subtree_com[frame]
    inertia_W = np.zeros((3, 3))
    for b in [frame] + rotors:
        Rb = data.ximat[b].reshape(3, 3)
        r = data.xipos[b] - com_W
        inertia_W += Rb @ np.diag(model.body_inertia[b]) @ Rb.T + model.body_mass[b] * (r @ r * np.eye(3) - np.outer(r, r))
    rotor_B = np.array([R.T @ (data.xipos[b] - p0) for b in rotors])
    spin = np.array([np.sign(model.jnt_axis[model.joint(f"rotor{n}").id][2]) for n in range(1, 5)])
    rotor_inertia = np.zeros(4)
    for j, b in enumerate(rotors):  # inertia about the hinge axis (MuJoCo stores principal axes, any order)
        axis = model.jnt_axis[model.joint(f"rotor{j + 1}").id]
        rot = np.zeros(9)
        mujoco.mju_quat2Mat(rot, model.body_iquat[b])
        rot = rot.reshape(3, 3)
        rotor_inertia[j] = axis @ rot @ np.diag(model.body_inertia[b]) @ rot.T @ axis
    return Geometry(mass=mass, com_B=R.T @ (com_W - p0), inertia_B=R.T @ inertia_W @ R, rotor_B=rotor_B,
                    spin=spin, rotor_inertia=rotor_inertia)


class Simulator:
    """One vehicle in MuJoCo with its compiled propulsion, controller and (optionally) pilot.

    Args:
        vehicle: the airframe and propulsion (:func:`racemj.vehicle.load_vehicle`).
        gains: cascade gains; default: the tuned gains saved with the model.
        track: track for the pilot mode (poles also end the run on contact).
        pilot: pilot parameters; default :func:`racemj.guidance.params.default_pilot`.
        model: a compiled model to use instead of the vehicle's own (tests).
    """

    def __init__(self, vehicle: Vehicle, *, gains: CascadeGains | None = None, track: Track | None = None,
                 pilot: PilotParams | None = None, model: mujoco.MjModel | None = None) -> None:
        self.vehicle = vehicle
        self.model = model if model is not None else compile_model(vehicle)
        self.data = mujoco.MjData(self.model)
        self.dt = float(self.model.opt.timestep)
        if not self.dt > 0:
            raise RacemjError(f"model: timestep = {self.dt}: must be > 0 s")
        self.geometry = read_geometry(self.model)
        self.gains = gains if gains is not None else default_gains(vehicle)
        self.pilot = pilot if pilot is not None else default_pilot()
        self.track = track
        prop = vehicle.propulsion
        g = self.geometry
        self.allocation = allocation_matrix(g.rotor_B - g.com_B, g.spin, prop.propeller.k_q / prop.propeller.k_t)
        self.mixer = mixer_matrix(self.allocation)
        self.P = self._pack_params()
        self.S = np.zeros(S_SIZE)
        self.C = np.zeros(CMD_SIZE)
        self.mode = MODE_THROTTLE
        self.pid = np.zeros((self.gains.as_array().shape[0], PID_STATE_SIZE))
        self.gain_rows = self.gains.as_array()
        # the x–y position loops' acceleration is cut by the tilt limit after the PID; tighten their output
        # limits to that acceleration so the anti-windup clamp sees the saturation that really happens
        a_tilt = tilt_acceleration_limit(min(self.gains.max_tilt, self.pilot.max_tilt))
        for row in (POS_X, POS_Y):
            self.gain_rows[row, OUT_MIN] = max(self.gain_rows[row, OUT_MIN], -a_tilt)
            self.gain_rows[row, OUT_MAX] = min(self.gain_rows[row, OUT_MAX], a_tilt)
        self.pilot_p = self.pilot.as_array()
        self.pilot_out = np.zeros(OUT_SIZE)
        self._set_track(track)
        self.trace = np.zeros((0, T_SIZE))
        self.soc_tab = prop.battery.soc_table
        self.volt_tab = prop.battery.cell_voltage_table
        self.hover_voltage = np.zeros(4)
        self.hover_thrust = np.zeros(4)
        self.check_exit = True

    # -- packing ------------------------------------------------------------------------------------------------
    def _pack_params(self) -> np.ndarray:
        prop = self.vehicle.propulsion
        m, pp, b = prop.motor, prop.propeller, prop.battery
        n_rate, n_att, n_pos, n_alt = self.gains.steps_per_tick(1.0 / self.dt)
        P = np.zeros(P_SIZE)
        P[P_DT] = self.dt
        P[P_MASS] = self.geometry.mass
        P[P_KE] = m.k_e
        P[P_R] = m.resistance
        P[P_L] = m.inductance
        P[P_I0] = m.no_load_current
        P[P_KT] = pp.k_t
        P[P_KQ] = pp.k_q
        P[P_BEM] = pp.bem_slope(AIR_DENSITY)
        P[P_RHO] = AIR_DENSITY
        P[P_AREA] = pp.disc_area
        P[P_IDLE] = prop.esc.idle_duty
        P[P_CELLS] = b.cells
        P[P_CAPACITY] = b.capacity
        P[P_RINT] = b.internal_resistance
        P[P_CDA_X:P_CDA_Z + 1] = prop.drag.as_array()
        P[P_FRAME_BODY] = self.model.body("frame").id
        P[P_ROTOR_BODY] = self.model.body("rotor1").id
        P[P_N_RATE], P[P_N_ATT], P[P_N_POS], P[P_N_ALT] = n_rate, n_att, n_pos, n_alt
        P[P_MAX_TILT] = min(self.gains.max_tilt, self.pilot.max_tilt)
        P[P_TILT_CRASH] = math.radians(110.0)
        P[P_RATE_CRASH] = math.radians(2500.0)
        P[P_GROUND_Z] = 0.02
        P[P_DRONE_RADIUS] = float(np.max(np.linalg.norm(self.geometry.rotor_B[:, :2], axis=1))
                                  + 0.5 * self.vehicle.airframe.prop.diameter)
        P[P_TIMEOUT_STEPS] = np.inf
        P[P_V_HOVER_INFLOW] = hover_induced_velocity(self.geometry.mass * GRAVITY / 4, AIR_DENSITY, pp.disc_area)
        P[P_SPEED_LIMIT] = 150.0
        P[P_COM_X:P_COM_Z + 1] = self.geometry.com_B
        return P

    def _set_track(self, track: Track | None) -> None:
        if track is None:
            self.waypoints = np.zeros((1, 3))
            self.gates = np.zeros((1, GATE_COLS))
            self.v_turn = np.zeros(1)
            self.poles = np.zeros((0, 4))
            self.seg = np.zeros((1, SEG_SIZE))
            self.splits = np.zeros(0)
            return
        self.waypoints = np.ascontiguousarray(track.waypoints_W, dtype=np.float64)
        self.gates = np.ascontiguousarray(track.gate_array(), dtype=np.float64)
        self.v_turn = np.ascontiguousarray(turn_speeds(track, self.pilot), dtype=np.float64)
        poles = [[p[0], p[1], gate.pole_radius, gate.pole_height] for gate in track.gates for p in gate.poles_W()]
        self.poles = np.array(poles, dtype=np.float64).reshape(-1, 4)
        n = len(self.waypoints)
        self.seg = np.zeros((n, SEG_SIZE))
        self.splits = np.zeros(track.laps * n + 1)

    # -- state --------------------------------------------------------------------------------------------------
    def reset(self, position_W=(0.0, 0.0, 1.0), yaw: float = 0.0, *, hover: bool = True, soc: float = 1.0) -> None:
        """Put the drone at ``position_W`` (m) with heading ``yaw`` (rad), level and at rest.

        With ``hover`` the rotors spin at the hover trim and the motor currents and throttles hold it
        (:func:`racemj.sim.trim.solve_hover`); otherwise everything starts stopped.
        """
        from .trim import solve_hover

        mujoco.mj_resetData(self.model, self.data)
        self.data.qpos[0:3] = position_W
        self.data.qpos[3:7] = [math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)]
        S = self.S
        S[:] = 0.0
        S[S_SOC] = soc
        kernel.reset_pids(self.pid)
        trim = solve_hover(self, soc=soc)
        self.trim = trim
        self.hover_voltage = trim.motor_voltage.copy()
        self.hover_thrust = trim.thrust.copy()
        if hover:
            self.data.qvel[6:10] = trim.rotor_speed
            S[S_CURRENT:S_CURRENT + 4] = trim.current
            S[S_CURRENT_MEAN:S_CURRENT_MEAN + 4] = trim.current
            S[S_THROTTLE:S_THROTTLE + 4] = trim.throttle
            S[S_TCMD:S_TCMD + 4] = trim.thrust
            S[S_THRUST:S_THRUST + 4] = trim.thrust  # hover: thrust effectiveness 1 from the first step
            S[S_VBATT] = trim.vbatt
            S[S_COLLECTIVE] = trim.thrust.sum()
            self.data.ctrl[:] = trim.motor_torque
        else:
            S[S_VBATT] = self.vehicle.propulsion.battery.full_voltage
        S[S_ATT_REF + 2] = yaw
        S[S_MIN_VBATT] = S[S_VBATT]
        S[S_PREV:S_PREV + 3] = position_W
        self.seg[:, SEG_EFFORT_MIN] = np.inf
        self.seg[:, SEG_EFFORT_MAX] = -np.inf
        self.seg[:, SEG_THRUST_MAX:SEG_THRUST_MAX + 4] = -np.inf
        self.seg[:, SEG_THRUST_MIN:SEG_THRUST_MIN + 4] = np.inf
        self.splits[:] = np.nan
        pilot_reset(self.pilot_out, yaw, 0.0, float(position_W[2]))
        mujoco.mj_forward(self.model, self.data)

    def set_command(self, mode: int, command=(0.0, 0.0, 0.0, 0.0)) -> None:
        """Select a command mode (``MODE_*`` of :mod:`racemj.sim.layout`) and its 4 values."""
        self.mode = int(mode)
        self.C[:] = command

    def step(self, n: int = 1, *, trace_every: int = 0) -> int:
        """Advance ``n`` physics steps in compiled code; returns the exit status (``RUNNING`` = 0).

        With ``trace_every`` > 0 a row of :data:`TRACE_COLUMNS` is recorded every that many steps
        into :attr:`trace` (replaced by this call).
        """
        self.P[P_TRACE_EVERY] = trace_every
        rows = n // trace_every + 1 if trace_every > 0 else 0
        if self.trace.shape[0] != rows:
            self.trace = np.zeros((rows, T_SIZE))
        self.S[S_TRACE_ROWS] = 0
        d = self.data
        status = kernel.run_steps(
            int(n), self.model._address, d._address, d.qpos, d.qvel, d.ctrl, d.xfrc_applied, self.P, self.S,
            self.C, self.mode, self.geometry.spin, self.geometry.rotor_B, self.mixer, self.soc_tab, self.volt_tab,
            self.gain_rows, self.pid, self.pilot_p, self.pilot_out, self.waypoints, self.gates, self.v_turn,
            self.poles, self.splits, self.seg, self.hover_voltage, self.hover_thrust, self.trace, self.check_exit)
        if trace_every > 0:
            self.trace = self.trace[: int(self.S[S_TRACE_ROWS])]
        return int(status)

    # -- convenient views ---------------------------------------------------------------------------------------
    @property
    def time(self) -> float:
        """Simulated time since reset, s."""
        return self.S[S_STEP] * self.dt

    @property
    def position_W(self) -> np.ndarray:
        return self.data.qpos[0:3].copy()

    @property
    def rotor_speed(self) -> np.ndarray:
        """Rotor speeds Ω, rad/s, (4,)."""
        return self.data.qvel[6:10].copy()

    @property
    def thrust(self) -> np.ndarray:
        """Rotor thrusts of the last step, N, (4,)."""
        return self.S[S_THRUST:S_THRUST + 4].copy()
