"""rerun recordings and offscreen video: content, sample counts, frame counts, the FPV view, bad input."""

import os

os.environ.setdefault("MUJOCO_GL", "egl")  # headless rendering; before mujoco is first imported

import math
from collections import Counter

import numpy as np
import pytest

from egl_probe import egl_problem
from racemj.errors import RacemjError
from racemj.render import project_points, render_lap, world_model
from racemj.render.video import _make_renderer
from racemj.sim.runner import ExitStatus, fly
from racemj.sim.simulator import Simulator
from racemj.tracks import load_track, track_names
from racemj.vehicle import load_vehicle
from racemj.viz import RerunObserver
from racemj.viz.rerun_log import blueprint, overview_eye


@pytest.fixture(scope="module")
def lap():
    return load_vehicle("SY250"), load_track("square")


@pytest.fixture
def egl(monkeypatch):
    """Render with EGL, set here (not left to the caller's MUJOCO_GL); skip only where EGL cannot initialise.
    Yields the GL context classes of the renderers made (``_make_renderer`` falls back to OSMesa on its own: the
    tests check that it did not)."""
    import mujoco.egl

    from racemj.render import video

    problem = egl_problem()
    if problem:
        pytest.skip(f"EGL cannot initialise on this machine (MUJOCO_GL=egl): {problem}")
    monkeypatch.setenv("MUJOCO_GL", "egl")
    made = []

    def spy(*args, **kwargs):
        renderer = _make_renderer(*args, **kwargs)
        made.append(type(renderer._gl_context))
        return renderer

    monkeypatch.setattr(video, "_make_renderer", spy)
    yield made
    assert made and all(issubclass(c, mujoco.egl.GLContext) for c in made), made  # EGL, not the OSMesa fallback


def _rrd_rows(path):
    import rerun.chunk as rc

    rows = Counter()
    for chunk in rc.RrdReader(str(path)).store().stream():
        rows[str(chunk.entity_path)] += chunk.num_rows
    return rows


def test_rrd_holds_track_drone_and_decimated_series(lap, tmp_path):
    vehicle, track = lap
    path = tmp_path / "lap.rrd"
    obs = RerunObserver(save=path, decimate=3)
    ep = fly(vehicle, track, observers=(obs,), timeout_s=2.0)
    rows = _rrd_rows(path)
    n = math.ceil(len(ep.trace) / 3)  # every 3rd trace row across chunk boundaries, starting with the first
    assert obs.samples == n
    for entity in ("/world/drone", "/world/drone/rotor1/spin", "/world/trail", "/world/target",
                   "/plots/thrust/m1", "/plots/voltage/m4", "/plots/current/m2", "/plots/rotor_speed/m3",
                   "/plots/effort/m1", "/plots/attitude/roll_ref", "/plots/rates/q", "/plots/speed/speed",
                   "/plots/battery/vbatt"):
        assert rows[entity] == n, entity
    for entity in ("/world/track/gates", "/world/track/poles", "/world/track/waypoints", "/world/drone/frame",
                   "/world/drone/nose", "/world/drone/rotor4/spin/blade"):
        assert rows[entity] == 1, entity  # static, logged once


@pytest.mark.parametrize("name", track_names())
def test_overview_eye_sees_the_whole_track(name):
    track = load_track(name)
    eye, target = overview_eye(track)
    sight = (target - eye) / np.linalg.norm(target - eye)
    to_wps = track.waypoints_W - eye
    cos = to_wps @ sight / np.linalg.norm(to_wps, axis=1)
    # every gate in front of the eye and near the line of sight: square's, 19° off at most, all lie
    # inside the 3D view of the default layout (docs/rerun_viewer.png); 25° leaves room, not a whole half-space
    assert np.all(cos > math.cos(math.radians(25.0)))
    assert eye[2] > track.waypoints_W[:, 2].max() + 5.0  # looking down on the gates, not along the floor
    assert blueprint(track=track) is not None


def test_two_recordings_in_one_process(lap, tmp_path):
    vehicle, track = lap
    a, b = RerunObserver(save=tmp_path / "a.rrd"), RerunObserver(save=tmp_path / "b.rrd", decimate=5)
    fly(vehicle, track, observers=(a, b), timeout_s=0.5)
    assert _rrd_rows(tmp_path / "a.rrd")["/world/drone"] == a.samples > _rrd_rows(tmp_path / "b.rrd")["/world/drone"]


class _Counter:
    """Counts the runner's hook calls."""

    def __init__(self):
        self.calls = Counter()

    def on_reset(self, sim):
        self.calls["reset"] += 1

    def on_chunk(self, sim, trace):
        self.calls["chunk"] += 1

    def on_end(self, sim, result):
        self.calls["end"] += 1


def test_observers_change_neither_the_flight_nor_the_compiled_chunks(lap, tmp_path, monkeypatch):
    # the structural half of "logging costs nothing when off" (the timing is `racemj bench`): the
    # runner calls the compiled kernel once per chunk of the same length whether or not observers are
    # attached, so with none there is no Python between the steps of a chunk; and observers only read
    # the simulator, so the lap is bit-for-bit the same with and without them
    from racemj.sim import kernel

    vehicle, track = lap
    calls = []
    run_steps = kernel.run_steps

    def counting_run_steps(n, *args):
        calls.append(int(n))
        return run_steps(n, *args)

    monkeypatch.setattr(kernel, "run_steps", counting_run_steps)
    bare = fly(vehicle, track)
    bare_calls, calls[:] = list(calls), []
    counter = _Counter()
    logged = fly(vehicle, track, observers=(RerunObserver(save=tmp_path / "lap.rrd"), counter))
    assert bare.result.status == ExitStatus.COMPLETED and calls == bare_calls  # same compiled calls, same sizes
    assert len(set(bare_calls)) == 1 and bare_calls[0] == 500  # every chunk: 0.5 s at 1 kHz in one call
    assert counter.calls == {"reset": 1, "chunk": len(bare_calls), "end": 1}
    assert np.array_equal(bare.trace, logged.trace)  # bitwise: observers must not change physics
    assert bare.result.as_dict() == logged.result.as_dict()


def test_bench_observers_reports_all_variants():
    from racemj.bench import bench_observers

    res = bench_observers(repeats=1)  # numbers are not asserted (no timed tests): only what is reported
    assert res["lap_chunks"] == math.ceil(res["lap_sim_time_s"] / 0.5)  # 0.5 s chunks, the last one partial
    for name in ("none", "noop", "rerun"):
        assert res[f"lap_wall_s_{name}"] > 0
        assert res[f"lap_sim_per_wall_{name}"] == pytest.approx(res["lap_sim_time_s"] / res[f"lap_wall_s_{name}"])
    assert res["rrd_bytes"] > 100_000  # a real recording was written (a square lap is ~1.9 MB)


def test_mp4_frame_count_and_not_blank(lap, tmp_path, egl):
    import imageio.v3 as iio

    vehicle, track = lap
    out = tmp_path / "lap.mp4"
    res = render_lap(vehicle, track, out, size=(96, 64), fps=10, duration_s=1.0, still_path=tmp_path / "s.png",
                     still_time_s=0.55)
    frames = iio.imread(out)
    assert res.frames == 10 and frames.shape == (10, 64, 96, 3)  # duration × fps, exact frame times k/fps
    assert res.still_time_s == pytest.approx(0.6)  # the first frame at or after the asked time
    assert all(f.std() > 10 for f in frames)  # sky, floor and gates: far from a uniform (blank) image
    assert np.abs(np.diff(frames.astype(int), axis=0)).mean() > 0.5  # it flies: the view changes frame to frame
    still = iio.imread(tmp_path / "s.png")
    assert still.shape == (64, 96, 3) and still.std() > 10


def test_fpv_sees_the_next_gates_poles(lap, egl):
    vehicle, track = lap
    model = world_model(vehicle, track)
    sim = Simulator(vehicle, track=track, model=model)
    sim.reset(track.start_position_W, track.start_yaw)
    gate = track.gates[0]  # the pilot's first target; the start pose faces it
    W, H = 320, 180
    ends = [b + [0, 0, gate.center_W[2]] for b in gate.poles_W()]
    uv, depth = project_points(model, sim.data, "fpv", ends, W, H)
    assert np.all(depth > 0) and np.all((uv[:, 0] > 0) & (uv[:, 0] < W) & (uv[:, 1] > 0) & (uv[:, 1] < H))
    from racemj.render import video

    r = video._make_renderer(model, W, H)
    r.update_scene(sim.data, camera="fpv")
    img = r.render().astype(int)
    r.close()
    assert img.shape == (H, W, 3) and img.std() > 10  # a real frame: sky, floor, gates
    for u, v in uv:  # the pole colour (orange: red high, blue low) where the projection puts the poles
        patch = img[int(v) - 2:int(v) + 3, int(u) - 2:int(u) + 3]
        assert np.any((patch[..., 0] > 150) & (patch[..., 2] < 90)), (u, v)


@pytest.mark.parametrize("kwargs, needle", [
    (dict(camera="side"), "--camera"),
    (dict(size=(0, 64)), "--size"),
    (dict(size=(95, 64)), "--size"),
    (dict(out_path="@file/lap.mp4"), "-o"),  # a file where the folder should be
    (dict(out_path="lap.avi"), "-o"),
    (dict(still_time_s=-0.5), "--still-time"),
    (dict(still_time_s=math.nan), "--still-time"),
    (dict(still_time_s=0.1), "--still-time"),  # = --duration: no frame is rendered at the run's end time
])
def test_bad_input(lap, tmp_path, kwargs, needle):
    vehicle, track = lap
    args = dict(out_path=tmp_path / "x.mp4", size=(96, 64), duration_s=0.1)
    args.update(kwargs)
    if str(args["out_path"]).startswith("@file"):
        (tmp_path / "file").write_text("")
        args["out_path"] = tmp_path / "file" / "lap.mp4"
    with pytest.raises(RacemjError, match=needle):
        render_lap(vehicle, track, **args)


def test_cli_errors(tmp_path, capsys):
    from racemj.cli import main

    assert main(["render", "SY250", "square", "-o", str(tmp_path / "x.mp4"), "--size", "640by360"]) == 2
    assert "--size" in capsys.readouterr().err
    render = ["render", "SY250", "square", "-o", str(tmp_path / "x.mp4")]
    for extra in (["--still-time", "soon"], ["--still-time", "-1"], ["--still-time", "inf"]):
        assert main(render + ["--still", str(tmp_path / "s.png"), *extra]) == 2
        assert "--still-time" in capsys.readouterr().err
    assert main(render + ["--still-time", "6.4"]) == 2  # a still time without a still file
    assert "needs --still" in capsys.readouterr().err
    assert main(["replay", str(tmp_path / "none.rrd")]) == 2
    with pytest.raises(RacemjError, match="--save"):
        RerunObserver(save=tmp_path / "missing" / "a.rrd")
