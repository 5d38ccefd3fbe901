"""Offscreen video of a lap: MuJoCo's ``Renderer`` (EGL, OSMesa fallback) to MP4 with an FPV OSD."""

import os

os.environ.setdefault("MUJOCO_GL", "egl")  # headless by default; must precede the first import of mujoco

from .video import CAMERAS, RenderResult, project_points, render_lap, world_model  # noqa: E402

__all__ = ["CAMERAS", "RenderResult", "project_points", "render_lap", "world_model"]
