"""Time-optimal reference laps: a quadrotor model, CasADi/IPOPT solver stages, the trajectory file.

The planner reads airframes and tracks; it never drives the simulator loop. CasADi is imported
inside the solver functions only, so importing this package stays cheap.
"""

from .model import BETAFLIGHT_MAX_RATE, PLANNING_SOC, QuadModel, quad_model_from_file, quad_model_from_vehicle

__all__ = ["BETAFLIGHT_MAX_RATE", "PLANNING_SOC", "QuadModel", "quad_model_from_file", "quad_model_from_vehicle"]
