"""rerun recordings and offscreen video: content, sample counts, frame counts, the FPV view, bad input."""

import os

os.environ.setdefault("MUJOCO_GL", "egl")  # headless rendering; before mujoco is first imported

import math
from collections import Counter

import mujoco
import numpy as np
import pytest

from racemj.errors import RacemjError
from racemj.render import project_points, render_lap, world_model
from racemj.render.video import _make_renderer
from racemj.sim.runner import fly
from racemj.sim.simulator import Simulator
from racemj.tracks import load_track
from racemj.vehicle import load_vehicle
from racemj.viz import RerunObserver


@pytest.fixture(scope="module")
def lap():
    return load_vehicle("SY250"), load_track("square")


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


def test_two_recordings_in_one_process(lap, tmp_path):
    vehicle, track = lap
    a, b = RerunObserver(save=tmp_path / "a.rrd"), RerunObserver(save=tmp_path / "b.rrd", decimate=5)
    fly(vehicle, track, observers=(a, b), timeout_s=0.5)
    assert _rrd_rows(tmp_path / "a.rrd")["/world/drone"] == a.samples > _rrd_rows(tmp_path / "b.rrd")["/world/drone"]


def test_mp4_frame_count_and_not_blank(lap, tmp_path):
    import imageio.v3 as iio

    vehicle, track = lap
    out = tmp_path / "lap.mp4"
    res = render_lap(vehicle, track, out, size=(96, 64), fps=10, duration_s=1.0, still_path=tmp_path / "s.png")
    frames = iio.imread(out)
    assert res.frames == 10 and frames.shape == (10, 64, 96, 3)  # duration × fps, exact frame times k/fps
    assert all(f.std() > 10 for f in frames)  # sky, floor and gates: far from a uniform (blank) image
    assert iio.imread(tmp_path / "s.png").shape == (64, 96, 3)


def test_fpv_sees_the_next_gates_poles(lap):
    vehicle, track = lap
    model = world_model(vehicle, track)
    sim = Simulator(vehicle, track=track, model=model)
    sim.reset(track.start_position_W, track.start_yaw)
    gate = track.gates[0]  # the pilot's first target; the start pose faces it
    W, H = 320, 180
    ends = [b + [0, 0, gate.center_W[2]] for b in gate.poles_W()]
    uv, depth = project_points(model, sim.data, "fpv", ends, W, H)
    assert np.all(depth > 0) and np.all((uv[:, 0] > 0) & (uv[:, 0] < W) & (uv[:, 1] > 0) & (uv[:, 1] < H))
    r = _make_renderer(model, W, H)
    r.update_scene(sim.data, camera="fpv")
    img = r.render().astype(int)
    r.close()
    for u, v in uv:  # the pole colour (orange: red high, blue low) where the projection puts the poles
        patch = img[int(v) - 2:int(v) + 3, int(u) - 2:int(u) + 3]
        assert np.any((patch[..., 0] > 150) & (patch[..., 2] < 90)), (u, v)


@pytest.mark.parametrize("kwargs, needle", [
    (dict(camera="side"), "--camera"),
    (dict(size=(0, 64)), "--size"),
    (dict(size=(95, 64)), "--size"),
    (dict(out_path="/nonexistent_dir/lap.mp4"), "-o"),
    (dict(out_path="lap.avi"), "-o"),
])
def test_bad_input(lap, tmp_path, kwargs, needle):
    vehicle, track = lap
    args = dict(out_path=tmp_path / "x.mp4", size=(96, 64), duration_s=0.1)
    args.update(kwargs)
    with pytest.raises(RacemjError, match=needle):
        render_lap(vehicle, track, **args)


def test_cli_errors(tmp_path, capsys):
    from racemj.cli import main

    assert main(["render", "SY250", "square", "-o", str(tmp_path / "x.mp4"), "--size", "640by360"]) == 2
    assert "--size" in capsys.readouterr().err
    assert main(["replay", str(tmp_path / "none.rrd")]) == 2
    with pytest.raises(RacemjError, match="--save"):
        RerunObserver(save=tmp_path / "missing" / "a.rrd")
