"""Flying laps: completion on every track, splits, heading, speed profile, determinism, CLI errors."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from racemj.airframe.spec import seed_airframe_names
from racemj.cli import main
from racemj.sim.state import T_COL
from racemj.sim.runner import ExitStatus, fly
from racemj.tracks import load_track, track_names
from racemj.vehicle import load_vehicle


@pytest.fixture(scope="module")
def square_lap():
    return fly(load_vehicle("SY250"), load_track("square"))


@pytest.mark.parametrize("airframe", ["SY250", "NSY230", "HS200"])
@pytest.mark.parametrize("track", track_names())
def test_representative_airframes_complete_every_track(airframe, track):
    r = fly(load_vehicle(airframe), load_track(track)).result
    assert r.status == ExitStatus.COMPLETED and r.gate_misses == 0


@pytest.mark.slow
@pytest.mark.parametrize("airframe", seed_airframe_names())
def test_all_15_airframes_complete_every_track(airframe):
    for track in track_names():
        r = fly(load_vehicle(airframe), load_track(track)).result
        assert r.status == ExitStatus.COMPLETED and r.gate_misses == 0, (airframe, track)


def test_splits_are_monotonic_and_sum_to_the_lap(square_lap):
    r = square_lap.result
    assert np.all(np.diff(r.pass_times_s) > 0)
    assert len(r.splits_s) == 4 and sum(r.splits_s) == pytest.approx(r.lap_time_s, abs=1e-9)
    # the 50 m straights take much longer than the 2.5 m legs
    assert min(r.splits_s[1], r.splits_s[3]) > 2.5 * max(r.splits_s[0], r.splits_s[2])


def test_square_reaches_tens_of_m_s_and_slows_for_the_turns(square_lap):
    tr = square_lap.trace
    speed = tr[:, T_COL["speed"]]
    assert speed.max() > 18.0
    # at each 2.5 m leg (targets 2 and 4 → indices 1 and 3 after passing 1 and 3) the drone is slow
    target = tr[:, T_COL["target"]]
    t = tr[:, T_COL["t"]]
    after_start = t > square_lap.result.pass_times_s[0]
    short_legs = after_start & ((target == 1) | (target == 3))
    assert speed[short_legs].max() < 0.5 * speed.max()


def test_nose_points_at_the_next_waypoint_on_straights(square_lap):
    tr, track = square_lap.trace, load_track("square")
    t, target = tr[:, T_COL["t"]], tr[:, T_COL["target"]].astype(int)
    wps = track.waypoints_W
    # the middle of the 2 → 3 straight: ψ_ref = atan2(Δy, Δx) and the yaw has converged to it
    p = square_lap.result.pass_times_s
    mid = (t > p[1] + 1.0) & (t < p[2] - 1.0)
    dx = wps[target[mid], 0] - tr[mid, T_COL["x"]]
    dy = wps[target[mid], 1] - tr[mid, T_COL["y"]]
    err = np.angle(np.exp(1j * (np.arctan2(dy, dx) - tr[mid, T_COL["yaw"]])))
    assert np.abs(err).max() < math.radians(3.0)


def test_same_run_twice_gives_identical_summary():
    v, tr = load_vehicle("HS230"), load_track("i")
    a, b = fly(v, tr).result.as_dict(), fly(v, tr).result.as_dict()
    assert a == b


def test_fly_cli_json_and_files(tmp_path, capsys):
    rc = main(["fly", "SY250", "square", "--json", "--out", str(tmp_path / "run"), "--plot"])
    out = json.loads(capsys.readouterr().out)
    assert rc == 0 and out["status"] == "completed"
    for key in ("airframe", "track", "lap_time_s", "splits_s", "max_speed_m_s", "energy_wh", "charge_mah", "segments"):
        assert key in out
    seg = out["segments"][0]
    assert len(seg["thrust_dev_n_max"]) == 4 and seg["effort_v_max"] > seg["effort_v_min"]
    for f in ("trace.parquet", "summary.json", "top_view.png", "effort_thrust.png"):
        assert (tmp_path / "run" / f).stat().st_size > 0


@pytest.mark.parametrize("argv, text", [
    (["fly", "XY999"], "unknown airframe 'XY999'"),
    (["fly", "SY250", "nosuch"], "nosuch"),
    (["fly", "SY250", "square", "--laps", "0"], "--laps"),
    (["inspect", "nope.yaml"], "nope.yaml"),
])
def test_cli_errors_are_one_line_and_nonzero(argv, text, capsys, tmp_path):
    rc = main(argv + (["--out", str(tmp_path / "o")] if argv[0] == "fly" else []))
    err = capsys.readouterr().err
    assert rc == 2 and text in err and "Traceback" not in err and len(err.strip().splitlines()) == 1


def test_malformed_track_file_names_file_and_key(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: bad\nwaypoints: [[0,0,2],[5,0,2],[5,5,2]]\nbogus: 1\n")
    rc = main(["fly", "SY250", str(bad), "--out", str(tmp_path / "o")])
    err = capsys.readouterr().err
    assert rc == 2 and str(bad) in err and "bogus" in err
