"""Log a lap to rerun (rerun-sdk 0.41) from the runner's observer hooks, off the hot path.

Entity layout (``world`` is the track frame W, z up, metres):

* ``world/track/path``, ``world/track/waypoints``, ``world/track/gates``, ``world/track/poles`` — static.
* ``world/drone`` — frame pose per sample; below it static meshes (``frame``, ``components``), the
  nose/FPV arrow ``nose`` and ``rotorN`` (static translation to the motor base) with
  ``rotorN/spin`` (rotation about z_B per sample) holding the rotor mesh and a blade bar.
* ``world/trail`` (the last :data:`TRAIL_S` seconds of positions) and ``world/target`` (the pilot's
  current target waypoint), per sample.
* ``plots/<panel>/<series>`` — scalars on the ``sim_time`` timeline.

Rotor angle: integrated from the traced rotor speeds (``angle += spin · Ω · Δt`` per trace row),
which is exact to the trace's rectangle rule but, logged at 50 Hz against ~3000 rad/s, is
stroboscopically aliased in the viewer: the blade shows *a* true angle, not a smooth motion.

Every sample is sent in bulk per chunk with ``send_columns``: nothing runs inside the compiled step.
"""

from __future__ import annotations

import math
import shutil
import subprocess
from pathlib import Path

import numpy as np

from ..errors import RacemjError
from ..sim.state import trace_column

TRAIL_S = 3.0
"""Length of the drawn trail, s of flight."""

_CARBON = (30, 30, 34, 255)
_COMPONENT = {"battery": (240, 200, 30, 255), "fc_stack": (30, 150, 50, 255), "camera": (15, 15, 15, 255),
              "vtx_rx": (50, 80, 180, 255)}
_MOTOR_COLORS = [(230, 60, 60), (60, 180, 75), (60, 110, 230), (240, 170, 30)]

# plot panels: (entity folder, title, [(series name, trace column, scale)])
_DEG = 180.0 / math.pi


def _panels() -> list[tuple[str, str, list[tuple[str, str, float]]]]:
    motors = range(1, 5)
    return [
        ("thrust", "Thrust per motor (N)", [(f"m{j}", f"thrust{j}", 1.0) for j in motors]),
        ("voltage", "Motor voltage (V)", [(f"m{j}", f"voltage{j}", 1.0) for j in motors]),
        ("current", "Motor current (A)", [(f"m{j}", f"current{j}", 1.0) for j in motors]),
        ("rotor_speed", "Rotor speed (rad/s)", [(f"m{j}", f"omega{j}", 1.0) for j in motors]),
        ("attitude", "Attitude (deg)", [(a, a, _DEG) for a in ("roll", "pitch", "yaw")]
         + [(f"{a}_ref", f"{a}_ref", _DEG) for a in ("roll", "pitch", "yaw")]),
        ("rates", "Body rates (deg/s)", [(a, a, _DEG) for a in ("p", "q", "r")]
         + [(f"{a}_ref", f"{a}_ref", _DEG) for a in ("p", "q", "r")]),
        ("speed", "Speed (m/s)", [("speed", "speed", 1.0), ("speed_cmd", "speed_cmd", 1.0)]),
        ("battery", "Battery (V)", [("vbatt", "vbatt", 1.0)]),
    ]


EYE_TARGET_IN, EYE_DIST_L, EYE_DIST_S = 0.36, 0.66, 1.0
EYE_AZIMUTH_DEG, EYE_ELEVATION_DEG = 9.0, 23.0
"""The overview eye of :func:`overview_eye` (tuned by eye on ``square`` in the default layout)."""


def overview_eye(track) -> tuple[np.ndarray, np.ndarray]:
    """Eye position and look target (W, m) of a 3D view that shows the whole ``track``.

    The eye looks along the track's longer horizontal extent ``L`` (the shorter is ``S``) from the
    end nearer the start, at a target on the ground ``EYE_TARGET_IN · L`` inside that end, from
    ``EYE_DIST_L · L + EYE_DIST_S · S`` away, turned ``EYE_AZIMUTH_DEG`` to the side and raised
    ``EYE_ELEVATION_DEG``: near gates large, far ones still in the layout's tall, narrow 3D view.
    (The viewer's own heuristic eye, for a long thin track like ``square``, sits low at one end
    and shows little but the floor grid.)
    """
    wps = np.asarray(track.waypoints_W, float)
    start = np.asarray(track.start_position_W, float)
    pts = np.vstack([wps, start[None, :]])
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    centre = 0.5 * (lo + hi)
    ext = hi[:2] - lo[:2]
    k = int(np.argmax(ext))  # the long axis
    sign = 1.0 if start[k] >= centre[k] else -1.0
    target = np.array([centre[0], centre[1], 0.0])
    target[k] = (hi[k] if sign > 0 else lo[k]) - sign * EYE_TARGET_IN * ext[k]
    axis = np.zeros(2)
    axis[k] = sign
    az, el = math.radians(EYE_AZIMUTH_DEG), math.radians(EYE_ELEVATION_DEG)
    d = np.array([axis[0] * math.cos(az) + axis[1] * math.sin(az), -axis[0] * math.sin(az) + axis[1] * math.cos(az)])
    dist = EYE_DIST_L * ext[k] + EYE_DIST_S * ext[1 - k]
    eye = target + dist * np.array([math.cos(el) * d[0], math.cos(el) * d[1], math.sin(el)])
    return eye, target


def blueprint(fpv: bool = False, track=None):
    """The viewer layout: 3D view (and FPV image) on the left, a grid of plot panels on the right;
    with ``track``, the 3D view opens on :func:`overview_eye`."""
    import rerun.blueprint as rrb

    eye = None
    if track is not None:
        position, target = overview_eye(track)
        eye = rrb.EyeControls3D(position=position, look_target=target, eye_up=(0.0, 0.0, 1.0))
    left = [rrb.Spatial3DView(origin="world", name="Track", eye_controls=eye)]
    if fpv:
        left.append(rrb.Spatial2DView(origin="fpv", name="FPV"))
    plots = [rrb.TimeSeriesView(origin=f"plots/{key}", name=title) for key, title, _ in _panels()]
    plots.insert(4, rrb.TimeSeriesView(origin="plots/effort", name="Effort V − V_hover (V)"))
    return rrb.Blueprint(
        rrb.Horizontal(rrb.Vertical(*left), rrb.Grid(*plots, grid_columns=3), column_shares=[2, 3]),
        rrb.TimePanel(state="collapsed"),
        collapse_panels=False,
    )


def _mesh(rr, mesh, color):
    return rr.Mesh3D(vertex_positions=np.asarray(mesh.vertices, np.float32),
                     triangle_indices=np.asarray(mesh.faces, np.uint32),
                     vertex_normals=np.asarray(mesh.vertex_normals, np.float32), albedo_factor=color)


class RerunObserver:
    """Runner observer that streams or records a lap for the rerun viewer.

    Args:
        save: write a ``.rrd`` recording there.
        spawn: start a viewer and stream to it.
        connect: stream to a running viewer at this gRPC URL (e.g. ``rerun+http://127.0.0.1:9876/proxy``).
        decimate: log every ``decimate``-th trace row (trace rows at ``fly(trace_hz=...)``).

    Uses its own :class:`rerun.RecordingStream`, so several can exist in one process.
    """

    def __init__(self, save: Path | str | None = None, spawn: bool = False, connect: str | None = None,
                 decimate: int = 2) -> None:
        import rerun as rr

        if not isinstance(decimate, int) or isinstance(decimate, bool) or decimate < 1:
            raise RacemjError(f"rerun decimate = {decimate!r}: must be an integer >= 1")
        self.save = Path(save) if save is not None else None
        if self.save is not None:
            _check_writable(self.save, "--save")
        self.spawn = bool(spawn)
        self.connect = connect
        self.decimate = decimate
        self.rec = rr.RecordingStream("racemj", make_default=False, make_thread_default=False)
        self._sinks_open = False
        self.samples = 0

    # -- observer hooks ---------------------------------------------------------------------------------------
    def on_reset(self, sim) -> None:
        import rerun as rr

        self._open_sinks(sim.track)
        self._row = 0  # trace rows seen so far (for decimation across chunks)
        self._angle = sim.data.qpos[7:11].copy()  # rotor angles, rad, about +z_B
        self._spin = np.asarray(sim.geometry.spin, float)
        self._hover_v = np.asarray(sim.hover_voltage, float).copy()
        self._trail = np.zeros((0, 3), np.float32)
        self._trail_n = None
        self._waypoints = np.asarray(sim.track.waypoints_W if sim.track is not None else np.zeros((1, 3)), float)
        self.samples = 0
        rec = self.rec
        rec.log("world", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
        if sim.track is not None:
            _log_track(rr, rec, sim.track)
        _log_drone(rr, rec, sim)

    def on_chunk(self, sim, trace: np.ndarray) -> None:
        import rerun as rr

        n = trace.shape[0]
        if n == 0:
            return
        if self._trail_n is None:
            dt_row = float(trace["t"][1] - trace["t"][0]) if n > 1 else sim.dt
            self._dt_row = dt_row if dt_row > 0 else sim.dt
            self._trail_n = max(2, round(TRAIL_S / (self._dt_row * self.decimate)))
        omega = trace["omega"]
        angles = self._angle + np.cumsum(omega * self._spin * self._dt_row, axis=0)
        self._angle = np.mod(angles[-1], 2 * math.pi)
        first = (-self._row) % self.decimate
        idx = np.arange(first, n, self.decimate)
        self._row += n
        if idx.size == 0:
            return
        rows = trace[idx]
        self.samples += idx.size
        rec = self.rec
        times = [rr.TimeColumn("sim_time", duration=rows["t"])]
        pos = np.column_stack([rows["x"], rows["y"], rows["z"]])
        quat_xyzw = np.column_stack([rows["qx"], rows["qy"], rows["qz"], rows["qw"]])
        rec.send_columns("world/drone", indexes=times,
                         columns=rr.Transform3D.columns(translation=pos, quaternion=quat_xyzw))
        half = 0.5 * np.mod(angles[idx], 2 * math.pi)
        for j in range(4):
            q = np.zeros((idx.size, 4))
            q[:, 2] = np.sin(half[:, j])
            q[:, 3] = np.cos(half[:, j])
            rec.send_columns(f"world/drone/rotor{j + 1}/spin", indexes=times,
                             columns=rr.Transform3D.columns(quaternion=q))
        # trail: each sample shows the last TRAIL_S seconds of positions
        hist = np.concatenate([self._trail, pos.astype(np.float32)])
        k0 = self._trail.shape[0]
        lengths = np.array([min(k0 + i + 1, self._trail_n) for i in range(idx.size)])
        flat = np.concatenate([hist[k0 + i + 1 - m:k0 + i + 1] for i, m in enumerate(lengths)])
        rec.send_columns("world/trail", indexes=times,
                         columns=rr.Points3D.columns(positions=flat).partition(lengths))
        self._trail = hist[-self._trail_n:]
        target = np.clip(rows["target"].astype(int), 0, len(self._waypoints) - 1)
        rec.send_columns("world/target", indexes=times,
                         columns=rr.Points3D.columns(positions=self._waypoints[target]))
        for key, _title, series in _panels():
            for name, col, scale in series:
                rec.send_columns(f"plots/{key}/{name}", indexes=times,
                                 columns=rr.Scalars.columns(scalars=trace_column(rows, col) * scale))
        volt = rows["voltage"]
        for j in range(4):
            rec.send_columns(f"plots/effort/m{j + 1}", indexes=times,
                             columns=rr.Scalars.columns(scalars=volt[:, j] - self._hover_v[j]))

    def on_end(self, sim, result) -> None:
        import rerun as rr

        text = "\n".join(f"- **{k}**: {v}" for k, v in result.as_dict().items() if not isinstance(v, (list, dict)))
        self.rec.log("result", rr.TextDocument(text, media_type=rr.MediaType.MARKDOWN), static=True)
        self.close()

    # -- sinks ------------------------------------------------------------------------------------------------
    def _open_sinks(self, track=None) -> None:
        if self._sinks_open:
            return
        bp = blueprint(track=track)
        if self.save is not None:
            self.rec.save(str(self.save), default_blueprint=bp)
        if self.spawn:
            self.rec.spawn(default_blueprint=bp)
        if self.connect:
            self.rec.connect_grpc(self.connect, default_blueprint=bp)
        self._sinks_open = True

    def close(self) -> None:
        """Flush everything logged (and finish the file of ``save``)."""
        self.rec.flush()
        if self.save is not None and not (self.spawn or self.connect):
            self.rec.disconnect()
            self._sinks_open = False


def _check_writable(path: Path, flag: str) -> None:
    parent = path.parent if str(path.parent) else Path(".")
    if path.is_dir() or not parent.is_dir():
        raise RacemjError(f"{flag} {path}: cannot write there (folder missing or path is a folder)")
    import os

    if not os.access(parent, os.W_OK):
        raise RacemjError(f"{flag} {path}: folder {parent} is not writable")


def _log_track(rr, rec, track) -> None:
    wps = np.asarray(track.waypoints_W, float)
    rec.log("world/track/path", rr.LineStrips3D([np.vstack([wps, wps[:1]])], colors=[(200, 200, 200)],
                                                radii=0.02), static=True)
    rec.log("world/track/waypoints", rr.Points3D(wps, radii=0.12, colors=[(255, 255, 255)],
                                                 labels=[f"WP{i + 1}" for i in range(len(wps))]), static=True)
    frames, centers, lengths, radii = [], [], [], []
    for g in track.gates:
        c, left, up = np.asarray(g.center_W, float), g.left_W, np.array([0.0, 0.0, 1.0])
        w, h = 0.5 * g.width, 0.5 * g.height
        corners = [c + w * left - h * up, c + w * left + h * up, c - w * left + h * up, c - w * left - h * up]
        frames.append(np.vstack([corners, corners[:1]]))
        for base in g.poles_W():
            centers.append(base + [0.0, 0.0, 0.5 * g.pole_height])
            lengths.append(g.pole_height)
            radii.append(g.pole_radius)
    if frames:
        rec.log("world/track/gates", rr.LineStrips3D(frames, colors=[(255, 120, 0)], radii=0.03), static=True)
        rec.log("world/track/poles", rr.Cylinders3D(lengths=lengths, radii=radii, centers=centers,
                                                    colors=[(230, 230, 230)], fill_mode="Solid"), static=True)


def _log_drone(rr, rec, sim) -> None:
    import trimesh

    from ..airframe.geometry import component_meshes, frame_meshes, rotor_meshes

    spec = sim.vehicle.airframe
    frame = trimesh.util.concatenate(list(frame_meshes(spec).values()))
    rec.log("world/drone/frame", _mesh(rr, frame, _CARBON), static=True)
    for name, mesh in component_meshes(spec).items():
        color = _COMPONENT.get(name, (120, 20, 20, 255) if name.startswith("motor") else (90, 90, 90, 255))
        rec.log(f"world/drone/components/{name}", _mesh(rr, mesh, color), static=True)
    base = spec.motor_positions_B()
    for j, mesh in enumerate(rotor_meshes(spec)):
        n = j + 1
        rotor = mesh.copy()
        rotor.apply_translation(-base[j])
        top = float(rotor.bounds[1][2])
        blade = trimesh.creation.box(extents=[spec.prop.diameter, 0.014, 0.003])
        blade.apply_translation([0.0, 0.0, top + 0.002])
        rec.log(f"world/drone/rotor{n}", rr.Transform3D(translation=base[j]), static=True)
        rec.log(f"world/drone/rotor{n}/spin/hub", _mesh(rr, rotor, (150, 30, 30, 255)), static=True)
        rec.log(f"world/drone/rotor{n}/spin/blade", _mesh(rr, blade, (*_MOTOR_COLORS[j], 255)), static=True)
    cam = sim.model.camera("fpv")
    xmat = np.zeros(9)
    import mujoco

    mujoco.mju_quat2Mat(xmat, cam.quat)
    look_B = -xmat.reshape(3, 3)[:, 2]  # MuJoCo cameras look along −z_cam
    rec.log("world/drone/nose", rr.Arrows3D(origins=[cam.pos], vectors=[0.4 * look_B], colors=[(255, 0, 200)],
                                            radii=0.008), static=True)


RRD_MAGIC = (b"RRF0", b"RRF1", b"RRF2")
"""The first 4 bytes of a rerun recording: rerun-sdk 0.46 writes RRF2; RRF0 and RRF1 are the older headers its
viewer binary also names."""


def check_recording(path: Path | str) -> Path:
    """``path`` if it is a readable rerun recording (its first bytes are one of :data:`RRD_MAGIC`), else a
    one-line :class:`RacemjError` saying what it is instead."""
    path = Path(path)
    what = "expected a .rrd written by `racemj fly --save`"
    if not path.exists():
        raise RacemjError(f"replay {path}: no such file ({what})")
    if not path.is_file():
        raise RacemjError(f"replay {path}: not a file ({what})")
    try:
        with path.open("rb") as f:
            head = f.read(4)
    except OSError as exc:
        raise RacemjError(f"replay {path}: cannot read file ({exc.strerror})") from None
    if head not in RRD_MAGIC:
        found = "an empty file" if not head else f"it starts with {head!r}, not {' or '.join(map(repr, RRD_MAGIC))}"
        raise RacemjError(f"replay {path}: not a rerun recording ({found}; {what})")
    return path


def replay(path: Path | str) -> int:
    """Open a saved ``.rrd`` in the rerun viewer (spawns the ``rerun`` program); returns its exit code."""
    path = check_recording(path)
    exe = shutil.which("rerun")
    if exe is None:
        import sys

        cand = Path(sys.executable).parent / "rerun"
        exe = str(cand) if cand.is_file() else None
    if exe is None:
        raise RacemjError("replay: the `rerun` viewer program was not found (pip install rerun-sdk)")
    return subprocess.call([exe, str(path)])
