"""Can MuJoCo render offscreen with EGL here? One probe per test session (tests/test_viz.py, test_interrupt.py)."""

from __future__ import annotations

import os
import subprocess
import sys

EGL_PROBE = """
import os
os.environ["MUJOCO_GL"] = os.environ["PYOPENGL_PLATFORM"] = "egl"
import mujoco
m = mujoco.MjModel.from_xml_string('<mujoco><worldbody><light pos="0 0 3"/><geom type="box" size=".3 .3 .3"/>'
                                   '</worldbody></mujoco>')
d = mujoco.MjData(m)
mujoco.mj_forward(m, d)
r = mujoco.Renderer(m, 24, 32)
r.update_scene(d)
assert r.render().std() > 0, "EGL initialised, but the probe's frame is blank"
"""


def egl_problem() -> str | None:
    """Why MuJoCo cannot render with EGL on this machine, or None: probed once per test session, in a fresh
    interpreter (the probe must not fix this process's OpenGL platform); the answer is kept in the environment,
    so subprocesses and later calls reuse it."""
    key = "RACEMJ_TESTS_EGL_PROBLEM"
    if key not in os.environ:
        try:
            res = subprocess.run([sys.executable, "-c", EGL_PROBE], capture_output=True, text=True, timeout=120)
            problem = "" if res.returncode == 0 else (res.stderr.strip().splitlines() or [f"exit {res.returncode}"])[-1]
        except subprocess.TimeoutExpired:
            problem = "the EGL probe did not finish in 120 s"
        os.environ[key] = problem
    return os.environ[key] or None
