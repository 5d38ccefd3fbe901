"""Physical laws of the propulsion chain and body drag, as pure functions (no mujoco here).

Per rotor and physics step (SPEC §3): ESC duty → battery/motor currents (:mod:`.powertrain`,
exact over the step) → shaft torque (:mod:`.motor`) → rotor speed (integrated by MuJoCo's hinge)
→ thrust with inflow (:mod:`.propeller`); body drag (:mod:`.drag`). Hot-path functions are
compiled with :func:`racemj.jit.hot` (numba, cached, no reference counting) on float64 scalars /
preallocated arrays. Parameters and their calibrated defaults live in :mod:`.params`; static steady states in :mod:`.steady`.
"""

from .battery import battery_ocv, battery_terminal_voltage, cell_ocv, soc_after
from .drag import body_drag_B
from .esc import esc_duty, esc_supply_current, esc_voltage, throttle_for_voltage
from .motor import OMEGA_FRICTION_EPS, back_emf, motor_current_step, motor_mean_weight, motor_torque
from .params import (
    BENCH_ROWS,
    DEFAULT_BATTERY,
    DEFAULT_DRAG,
    DEFAULT_ESC,
    DEFAULT_MOTOR,
    DEFAULT_PROPELLER,
    DEFAULT_PROPULSION,
    LIPO_OCV_CURVE,
    BatteryParams,
    DragParams,
    EscParams,
    MotorParams,
    PropellerParams,
    PropulsionParams,
    ke_to_kv,
    kv_to_ke,
    propulsion_from_dict,
    propulsion_to_dict,
)
from .powertrain import powertrain_step
from .propeller import (
    bem_gain,
    disc_velocity,
    hover_induced_velocity,
    in_vortex_ring,
    induced_velocity,
    momentum_inflow,
    rotor_drag_torque,
    rotor_thrust,
    rotor_thrusts,
)
from .steady import (
    SteadyRotor,
    fit_bench,
    hover_throttle,
    max_static_thrust,
    rotor_time_constant,
    steady_omega,
    steady_rotor,
    throttle_for_thrust,
)

__all__ = [
    "BENCH_ROWS", "DEFAULT_BATTERY", "DEFAULT_DRAG", "DEFAULT_ESC", "DEFAULT_MOTOR", "DEFAULT_PROPELLER",
    "DEFAULT_PROPULSION", "LIPO_OCV_CURVE", "OMEGA_FRICTION_EPS", "BatteryParams", "DragParams", "EscParams",
    "MotorParams", "PropellerParams", "PropulsionParams", "SteadyRotor", "back_emf", "battery_ocv",
    "battery_terminal_voltage", "bem_gain", "body_drag_B", "cell_ocv", "disc_velocity", "esc_duty",
    "esc_supply_current", "esc_voltage", "fit_bench", "hover_induced_velocity", "hover_throttle",
    "in_vortex_ring", "induced_velocity", "ke_to_kv", "kv_to_ke", "max_static_thrust", "momentum_inflow",
    "motor_current_step", "motor_mean_weight", "motor_torque", "powertrain_step", "propulsion_from_dict",
    "propulsion_to_dict", "rotor_drag_torque", "rotor_thrust", "rotor_thrusts", "rotor_time_constant",
    "soc_after", "steady_omega", "steady_rotor", "throttle_for_thrust",
]
