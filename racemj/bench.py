"""Benchmarks (never timed tests): bare ``mj_step`` vs the compiled stack, real-time factor, sweep wall time.

All numbers of one report come from one process on one machine, so their ratios are meaningful.
"""

from __future__ import annotations

import time

import mujoco
import numpy as np
from numba import njit

from .sim.layout import MODE_PILOT, MODE_THROTTLE, P_PASSES, P_TIMEOUT_STEPS
from .sim.mjlib import mj_step_c
from .sim.simulator import Simulator
from .tracks import load_track
from .vehicle import load_vehicle


@njit(cache=True)
def _bare_loop(n, m_ptr, d_ptr):
    for _ in range(n):
        mj_step_c(m_ptr, d_ptr)


def _rate(fn, steps: int, repeats: int = 3) -> float:
    """Best-of-``repeats`` steps per second of ``fn(steps)``."""
    fn(min(steps, 1000))  # warm-up (numba caches, MuJoCo buffers)
    best = 0.0
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn(steps)
        best = max(best, steps / (time.perf_counter() - t0))
    return best


def bench_step(airframe: str = "SY250", track: str = "square", steps: int = 200_000) -> dict:
    """Steps per second of: bare ``mj_step`` (Python call and compiled loop), open-loop propulsion, full stack."""
    vehicle = load_vehicle(airframe)
    sim = Simulator(vehicle, track=load_track(track))
    m, d = sim.model, mujoco.MjData(sim.model)

    def hover_bare():
        # bare mj_step of the same model hovering: its weight held by a constant applied force, so
        # it neither falls into floor contacts nor does any of racemj's per-step work
        mujoco.mj_resetDataKeyframe(m, d, m.key("hover").id)
        d.xfrc_applied[m.body("frame").id, 2] = -sim.geometry.mass * m.opt.gravity[2]

    def bare_python(n):
        hover_bare()
        for _ in range(n):
            mujoco.mj_step(m, d)

    def bare_compiled(n):
        hover_bare()
        _bare_loop(n, m._address, d._address)

    def open_loop(n):
        sim.reset((0, 0, 50))
        sim.set_command(MODE_THROTTLE, sim.trim.throttle)
        sim.check_exit = False
        sim.step(n)
        sim.check_exit = True

    def full_stack(n):
        sim.reset(load_track(track).start_position_W, load_track(track).start_yaw)
        sim.set_command(MODE_PILOT)
        sim.P[P_PASSES] = 1e9  # keep flying laps: timing, not racing
        sim.P[P_TIMEOUT_STEPS] = np.inf
        sim.check_exit = False
        sim.step(n)
        sim.check_exit = True

    out = {"airframe": airframe, "track": track, "steps": steps,
           "bare_mj_step_python_loop": _rate(bare_python, steps // 2),
           "bare_mj_step_compiled_loop": _rate(bare_compiled, steps),
           "open_loop_propulsion": _rate(open_loop, steps),
           "full_stack": _rate(full_stack, steps)}
    out["ratio_full_to_bare"] = out["full_stack"] / out["bare_mj_step_compiled_loop"]
    out["ratio_open_loop_to_bare"] = out["open_loop_propulsion"] / out["bare_mj_step_compiled_loop"]
    out["real_time_factor"] = out["full_stack"] * sim.dt
    return out


def format_bench(res: dict) -> str:
    lines = [f"racemj benchmark — {res['airframe']} on {res['track']}, {res['steps']} steps, best of 3"]
    for key in ("bare_mj_step_python_loop", "bare_mj_step_compiled_loop", "open_loop_propulsion", "full_stack"):
        lines.append(f"  {key:<28} {res[key]:>12,.0f} steps/s")
    lines.append(f"  full stack / bare mj_step     {res['ratio_full_to_bare']:.2f}")
    lines.append(f"  open loop / bare mj_step      {res['ratio_open_loop_to_bare']:.2f}")
    lines.append(f"  real-time factor              {res['real_time_factor']:.0f}×")
    for key, value in res.items():
        if key.startswith("sweep"):
            lines.append(f"  {key:<28} {value}")
    return "\n".join(lines)
