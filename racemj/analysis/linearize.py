"""Hover linearisation of the full MuJoCo model and the per-axis loop plants derived from it.

Two independent routes, checked against each other in the tests:

* :func:`linearize_hover` — MuJoCo's ``mjd_transitionFD`` on the compiled model at the hover trim.
  State ``x = [dq (nv), qvel (nv)]`` (free joint: position, rotation; four rotor hinges), inputs
  ``u = ctrl`` (the rotor hinge torques, N·m). The rotor thrust and drag torque are *not* MuJoCo
  actuators (the compiled step writes them into ``xfrc_applied`` and ``qfrc_applied`` from the rotor speeds), so during
  the differencing a control callback recomputes them from the perturbed state with the very law
  the step uses (:func:`racemj.physics.propeller.rotor_thrust`, ``Q = k_Q Ω|Ω|``). The result
  therefore contains rotor speed → thrust → body acceleration.
* :class:`LoopPlants` — the analytic per-axis plants that the design uses (SI, Laplace variable s)::

      motor lag      M(s) = 1/(τ s + 1),  τ = rotor_time_constant(Ω_hover, J_rotor)
      delay          e^{−s T_d},          T_d = T_loop/2 (zero-order hold) + dt (one physics step
                                          from command to hinge torque) + L/R (motor current)
      roll/pitch rate   ω/τ_cmd    = M(s) e^{−s T_d} / (I_xx s)          (rad/s per N·m)
      yaw rate          r/τz_cmd   = Y(s) e^{−s T_d} / (I_zz s)
                        Y(s) = (1 + τ s (b + c)/c)/(τ s + 1): the frame feels the *motor* torque
                        (which jumps with the voltage) rather than the rotor drag, b = K_t K_e/R,
                        c = 2 k_Q Ω
      attitude          θ/θ_cmd-rate = T_rate(s) e^{−s T_att/2} / s        (closed rate loop / s)
      x–y position      x/a_cmd    = T_att(s) e^{−s T_pos/2} / s²   (the attitude loop turns a
                        desired acceleration a into a tilt θ = a/g, which accelerates the centre of
                        mass, the point the loops act on, by g·θ; ``position_plant(..., at_origin=True)``
                        gives the frame origin's instead, h below it: 1/s² − h/g, a zero pair at
                        ±√(g/h) ≈ ±20 rad/s, one in the right half plane)
      altitude          z/a_cmd    = M(s) e^{−s T_alt/2} / s²   (the loop outputs a specific
                        force in m/s², multiplied by the mass before the mixer, so 1/(m s²) · m)

Delays enter the python-control models as Padé approximants (:data:`PADE_ORDER`). The plants are
``control.StateSpace`` chains of the factors' own small realisations (:func:`series_ss`), never the
polynomials of their product, whose coefficients span ~10 decades once the loops are nested.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from ..physics.steady import rotor_time_constant

PADE_ORDER = 2
"""Order of the Padé approximant of each loop delay (delays ≤ a few ms: order 2 is exact to far above crossover)."""


def series_ss(*factors):
    """The product of SISO factors (transfer functions or state spaces) as one ``control.StateSpace``.

    Each factor is realised on its own and balanced by an exact power-of-two state scaling
    (``scipy.linalg.matrix_balance``), then the chain is composed block-triangularly: the product's
    polynomials (ill-conditioned for a nested loop) are never formed.
    """
    import control
    from scipy.linalg import matrix_balance

    out = None
    for f in factors:
        f = control.ss(f)
        if f.nstates:
            _, (scale, _) = matrix_balance(f.A, permute=False, separate=True)
            f = control.ss(f.A / scale[:, None] * scale[None, :], f.B / scale[:, None], f.C * scale[None, :], f.D)
        out = f if out is None else out * f
    return out


def spin_axis_inertia(model: mujoco.MjModel, n: int) -> float:
    """Inertia of rotor ``n`` (1..4) about its hinge axis, kg·m², from the compiled principal inertia.

    ``body_inertia`` is diagonal in the body's *principal* frame (``body_iquat``), which need not
    order the spin axis last, so project: ``J = a_iᵀ diag(I) a_i`` with ``a_i`` the hinge axis in the
    principal frame.
    """
    b = model.body(f"rotor{n}").id
    j = model.joint(f"rotor{n}").id
    R = np.zeros(9)
    mujoco.mju_quat2Mat(R, model.body_iquat[b])
    axis_i = R.reshape(3, 3).T @ model.jnt_axis[j]
    return float(axis_i @ (model.body_inertia[b] * axis_i) + model.dof_armature[model.jnt_dofadr[j]])


@dataclass(frozen=True)
class HoverLinearization:
    """Discrete-time hover linearisation from ``mjd_transitionFD`` (one physics step ``dt``).

    Attributes:
        A: state transition, (2 nv, 2 nv); state ``[dq, qvel]`` with nv = 10 (6 free + 4 rotors).
        B: input matrix, (2 nv, 4); inputs are the rotor hinge torques, N·m.
        dt: physics step, s.
        rotor_speed: hover rotor speeds Ω, rad/s, (4,).
    """

    A: np.ndarray
    B: np.ndarray
    dt: float
    rotor_speed: np.ndarray

    @property
    def nv(self) -> int:
        return self.A.shape[0] // 2

    def velocity_jacobian(self) -> np.ndarray:
        """Continuous ``∂(dqvel/dt)/∂qvel`` ≈ (A_vv − I)/dt, (nv, nv) (rows/cols: free-joint 6, rotors 4)."""
        nv = self.nv
        return (self.A[nv:, nv:] - np.eye(nv)) / self.dt

    def torque_jacobian(self) -> np.ndarray:
        """Continuous ``∂(dqvel/dt)/∂ctrl`` ≈ B_v/dt, (nv, 4): hinge torque → accelerations."""
        return self.B[self.nv:, :] / self.dt


def _propulsion_callback(sim):
    """A MuJoCo control callback writing rotor thrust, drag torque and body drag for the present state,
    with the very function the compiled step uses (:func:`racemj.sim.kernel.aero_forces`)."""
    from ..sim import kernel
    from ..sim.state import STATE

    S = STATE.zeros()

    def callback(m, d):
        kernel.aero_forces(sim.P[0], S[0], d.qpos, d.qvel, d.xfrc_applied, d.qfrc_applied)

    return callback


def linearize_hover(sim, eps: float = 1e-6) -> HoverLinearization:
    """Linearise the full model about hover with ``mujoco.mjd_transitionFD`` (centred differences).

    Args:
        sim: a :class:`racemj.sim.simulator.Simulator`; it is reset to hover at 1 m (its state is
            overwritten; the MuJoCo control callback is restored afterwards).
        eps: finite-difference step.
    """
    sim.reset((0.0, 0.0, 1.0))
    m, d = sim.model, sim.data
    d.ctrl[:] = sim.trim.motor_torque
    nx = 2 * m.nv + m.na
    A = np.zeros((nx, nx))
    B = np.zeros((nx, m.nu))
    previous = mujoco.get_mjcb_control()
    mujoco.set_mjcb_control(_propulsion_callback(sim))
    try:
        mujoco.mj_forward(m, d)
        mujoco.mjd_transitionFD(m, d, eps, True, A, B, None, None)
    finally:
        mujoco.set_mjcb_control(previous)
    return HoverLinearization(A=A, B=B, dt=float(m.opt.timestep), rotor_speed=sim.trim.rotor_speed.copy())


@dataclass(frozen=True)
class LoopPlants:
    """Per-axis hover plants of one vehicle (SI); see the module docstring for the formulas.

    Attributes:
        name: airframe name.  mass: kg.  inertia: principal-axis diagonal (I_xx, I_yy, I_zz), kg·m².
        tau_motor: rotor-speed time constant at hover, s.  yaw_lead: (b + c)/c of the yaw plant.
        dt: physics step, s.  t_rate, t_att, t_pos, t_alt: loop sample times, s.
        t_actuation: delay from a rate-loop command to the hinge torque (dt + L/R), s.
        rotor_inertia: hinge-axis rotor inertia, kg·m².  hover_speed: mean hover Ω, rad/s.
        com_height: height of the centre of mass above the frame's origin, m (the x–y loops act on the
            centre of mass; see :meth:`position_plant`).
    """

    name: str
    mass: float
    inertia: tuple[float, float, float]
    tau_motor: float
    yaw_lead: float
    dt: float
    t_rate: float
    t_att: float
    t_pos: float
    t_alt: float
    t_actuation: float
    rotor_inertia: float
    hover_speed: float
    com_height: float = 0.0

    # -- building blocks ------------------------------------------------------------------------------------
    @staticmethod
    def delay(t: float):
        """``e^{−s t}`` as a Padé transfer function (1 for t = 0)."""
        import control

        if t <= 0.0:
            return control.tf([1.0], [1.0])
        num, den = control.pade(t, PADE_ORDER)
        return control.tf(num, den)

    def motor_lag(self):
        import control

        return control.tf([1.0], [self.tau_motor, 1.0])

    def rate_plant(self, axis: int):
        """Body-rate plant ω_axis / τ_cmd,axis (rad/s per N·m), axis 0 roll, 1 pitch, 2 yaw."""
        import control

        actuator = self.motor_lag()
        if axis == 2:
            actuator = control.tf([self.tau_motor * self.yaw_lead, 1.0], [self.tau_motor, 1.0])
        return series_ss(actuator, self.delay(0.5 * self.t_rate + self.t_actuation),
                         control.tf([1.0], [self.inertia[axis], 0.0]))

    def attitude_plant(self, rate_closed_loop):
        """Angle / angle-rate command (rad per rad/s): the closed rate loop, the attitude hold, 1/s."""
        import control

        return series_ss(rate_closed_loop, self.delay(0.5 * self.t_att), control.tf([1.0], [1.0, 0.0]))

    def position_plant(self, attitude_closed_loop, at_origin: bool = False):
        """x (or y) of the centre of mass / commanded acceleration (m per m/s²): tilt a/g through the closed
        attitude loop, g·tilt, 1/s². ``at_origin``: of the frame origin, less its lever ``h·tilt``."""
        import control

        from ..conventions import GRAVITY

        h = self.com_height if at_origin else 0.0
        return series_ss(attitude_closed_loop, self.delay(0.5 * self.t_pos),
                         control.tf([-h / GRAVITY, 0.0, 1.0], [1.0, 0.0, 0.0]))

    def altitude_plant(self):
        """z / commanded vertical specific force (m per m/s²): motor lag, hold, 1/s² (mass cancels)."""
        import control

        return series_ss(self.motor_lag(), self.delay(0.5 * self.t_alt + self.t_actuation),
                         control.tf([1.0], [1.0, 0.0, 0.0]))


def loop_plants(sim, gains=None) -> LoopPlants:
    """The analytic :class:`LoopPlants` of a :class:`~racemj.sim.simulator.Simulator`'s compiled model.

    Loop sample times come from ``gains`` (default: the simulator's); the hover rotor speed from
    the trim (the simulator is reset to hover if it has no trim yet).
    """
    gains = gains if gains is not None else sim.gains
    if not hasattr(sim, "trim"):
        sim.reset((0.0, 0.0, 1.0))
    prop = sim.vehicle.propulsion
    motor = prop.motor
    omega = float(np.mean(sim.trim.rotor_speed))
    J = float(np.mean([spin_axis_inertia(sim.model, n) for n in range(1, 5)]))
    tau = float(rotor_time_constant(omega, J, prop))
    b = motor.k_t * motor.k_e / motor.resistance
    c = 2.0 * prop.propeller.k_q * omega
    # body-axis diagonal: per-axis design (products of inertia ≪ diagonal on these frames)
    inertia = tuple(float(v) for v in np.diag(sim.geometry.inertia_B))
    n_rate, n_att, n_pos, n_alt = gains.steps_per_tick(1.0 / sim.dt)
    return LoopPlants(name=sim.vehicle.name, mass=float(sim.geometry.mass), inertia=inertia, tau_motor=tau,
                      yaw_lead=(b + c) / c, dt=sim.dt, t_rate=n_rate * sim.dt, t_att=n_att * sim.dt,
                      t_pos=n_pos * sim.dt, t_alt=n_alt * sim.dt,
                      t_actuation=sim.dt + motor.inductance / motor.resistance, rotor_inertia=J, hover_speed=omega,
                      com_height=float(sim.geometry.com_B[2]))


def analytic_rate_jacobian(sim, rotor_speed: np.ndarray) -> np.ndarray:
    """∂ω̇_B/∂Ω_j (rad/s² per rad/s), (3, 4), from the allocation: I⁻¹ · B_τ · 2 k_T Ω_j."""
    k_t = sim.vehicle.propulsion.propeller.k_t
    return np.linalg.solve(sim.geometry.inertia_B, sim.allocation[1:4, :] * (2.0 * k_t * rotor_speed))


__all__ = ["HoverLinearization", "LoopPlants", "PADE_ORDER", "analytic_rate_jacobian", "linearize_hover",
           "loop_plants", "series_ss", "spin_axis_inertia"]
