"""Every user mistake on every command: exit status 2, one line ``racemj: error: …`` on stderr that
names the flag or file and the value, no traceback, and no file or folder left behind.

One row per bad input (issue 12 lists most of them). The rows run in-process through
``racemj.cli.main`` (fast); the few that need a fresh environment (``MUJOCO_GL``) use a subprocess.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from racemj.cli import main

GOOD = """name: MYFRAME
shape: SY
wheelbase_front_mm: 250
wheelbase_rear_mm: 250
alpha_deg: 90
beta_deg: 90
"""
TRACK = """name: tri
waypoints: [[0, 0, 2.0], [20, 8, 2.0], [20, -8, 2.0]]
gates: all
"""


def _airframe(**changes) -> str:
    lines = [ln for ln in GOOD.splitlines() if ln.split(":")[0] not in changes]
    return "\n".join(lines + [f"{k}: {v}" for k, v in changes.items()]) + "\n"


FILES = {
    "my.yaml": GOOD,
    "twin.yaml": GOOD.replace("250\n", "230\n", 1),  # another file with the same name: MYFRAME
    "sy.yaml": _airframe(name="SY250"),
    "malformed.yaml": "name: [unclosed\nshape: SY\n",
    "list.yaml": "- 1\n- 2\n",
    "unknown_key.yaml": _airframe(colour="red"),
    "mismatch.yaml": _airframe(alpha_deg=80),
    "too_wide.yaml": _airframe(wheelbase_front_mm=400, wheelbase_rear_mm=400),
    "negative.yaml": _airframe(wheelbase_front_mm=-250),
    "props_overlap.yaml": _airframe(shape="NSY", wheelbase_front_mm=200, wheelbase_rear_mm=200, alpha_deg=80,
                                    beta_deg=80) + "propulsion: {propeller: {diameter_in: 6.0}}\n",
    "prop_key.yaml": GOOD + "propulsion: {motor: {kv: 2550}}\n",
    "prop_scalar.yaml": GOOD + "propulsion: 5\n",
    "outside.yaml": GOOD + "components: {camera: {position_mm: [900, 0, 0]}}\n",
    "missing_key.yaml": "name: X\nshape: SY\n",
    "nan.yaml": _airframe(alpha_deg=".nan"),
    "tri.yaml": TRACK,
    "two_wp.yaml": "name: two\nwaypoints: [[0, 0, 2], [10, 0, 2]]\n",
    "nan_wp.yaml": "name: n\nwaypoints: [[0, 0, 2], [10, .nan, 2], [5, 5, 2]]\n",
    "repeat_wp.yaml": "name: r\nwaypoints: [[0, 0, 2], [0, 0, 2], [5, 5, 2]]\n",
    "track_key.yaml": TRACK + "speed: 3\n",
    "track_laps.yaml": TRACK + "laps: 0\n",
    "stack.yaml": "name: stack\nwaypoints: [[0, 0, 2.0], [20, 8, 2.0], [0, 0, 3.0], [20, -8, 2.0]]\ngates: all\n",
    "low_gate.yaml": "name: low\nwaypoints: [[0, 0, 0.5], [20, 8, 2.0], [20, -8, 2.0]]\ngates: all\n",
    "gains_bad.yaml": "rate_roll: {kp: -1}\n",
    "pilot_bad.yaml": "top_speed_m_s: -3\n",
    "req_bad.yaml": "nonsense: 1\n",
    "afile": "",
}


@pytest.fixture(scope="module")
def workdir(tmp_path_factory) -> Path:
    d = tmp_path_factory.mktemp("bad")
    for name, text in FILES.items():
        (d / name).write_text(text)
    (d / "bin.yaml").write_bytes(bytes(range(128, 256)) * 3)
    (d / "adir.yaml").mkdir()
    bad_sweep = d / "badsweep"
    bad_sweep.mkdir()
    (bad_sweep / "results.parquet").write_bytes(b"PAR1 not really parquet")
    (d / "emptysweep").mkdir()
    (d / "old.rrd").write_bytes(b"")
    return d


# (id, argv, words the one line must contain)
CASES = [
    # the list
    ("sweep-seed-name-file", ["sweep", "--airframes", "SY200,HS250,sy.yaml", "--tracks", "square", "--out", "o"],
     ["sy.yaml", "SY250", "seed airframe"]),
    ("sweep-two-files-one-name", ["sweep", "--airframes", "my.yaml,twin.yaml", "--out", "o"], ["MYFRAME", "two"]),
    ("build-seed-name", ["build", "--airframe-file", "sy.yaml"], ["sy.yaml", "SY250"]),
    ("build-force-without-out", ["build", "--airframe-file", "sy.yaml", "--force"], ["--force", "--out"]),
    ("binary-airframe", ["inspect", "bin.yaml"], ["bin.yaml", "UTF-8"]),
    ("binary-airframe-fly", ["fly", "bin.yaml", "square", "--out", "o"], ["bin.yaml", "UTF-8"]),
    ("folder-airframe", ["inspect", "adir.yaml"], ["adir.yaml", "folder"]),
    ("timeout-nan", ["fly", "--timeout", "nan", "--out", "o"], ["--timeout", "nan"]),
    ("timeout-inf", ["fly", "--timeout", "inf", "--out", "o"], ["--timeout", "inf"]),
    ("timeout-negative", ["fly", "--timeout", "-1", "--out", "o"], ["--timeout", "-1"]),
    ("timeout-zero", ["fly", "--timeout", "0", "--out", "o"], ["--timeout", "'0'"]),
    ("timeout-word", ["fly", "--timeout", "soon"], ["--timeout", "soon"]),
    ("track-plot-unwritable", ["track", "square", "--plot", "afile/x.png"], ["--plot", "afile"]),
    ("thrust-plot-unwritable", ["thrust-curve", "SY250", "--plot", "afile/x.png"], ["--plot", "afile"]),
    ("render-unwritable", ["render", "SY250", "square", "-o", "afile/lap.mp4"], ["-o", "afile"]),
    ("render-proc", ["render", "SY250", "square", "-o", "/proc/lap.mp4"], ["-o", "/proc/lap.mp4"]),
    ("connect-bogus", ["fly", "--connect", "bogus", "--out", "o"], ["--connect", "bogus", "rerun+http://"]),
    ("connect-closed-port", ["fly", "--connect", "rerun+http://127.0.0.1:9/proxy", "--out", "o"],
     ["--connect", "127.0.0.1:9", "--save"]),
    ("connect-bad-port", ["fly", "--connect", "rerun+http://127.0.0.1:99999/proxy"], ["--connect", "port"]),
    ("report-corrupt-table", ["report", "badsweep"], ["results.parquet", "sweep"]),
    ("report-no-table", ["report", "emptysweep"], ["emptysweep", "results.parquet"]),
    ("gates-intersect", ["track", "stack.yaml"], ["stack.yaml", "gates", "intersect"]),
    ("gates-intersect-fly", ["fly", "SY250", "stack.yaml", "--out", "o"], ["stack.yaml", "intersect"]),
    ("size-2x2", ["render", "SY250", "square", "-o", "x.mp4", "--size", "2x2"], ["--size", "2x2", "64x48"]),
    ("size-odd", ["render", "SY250", "square", "-o", "x.mp4", "--size", "641x360"], ["--size", "641x360", "even"]),
    ("size-huge", ["render", "SY250", "square", "-o", "x.mp4", "--size", "4000x4000"], ["--size", "1920x1080"]),
    ("size-word", ["render", "SY250", "square", "-o", "x.mp4", "--size", "640by360"], ["--size", "640by360"]),
    ("voltage-1000", ["thrust-curve", "SY250", "--voltage", "1000"], ["--voltage", "1000", "25.2 V"]),
    ("voltage-zero", ["thrust-curve", "SY250", "--voltage", "0"], ["--voltage", "'0'"]),
    ("voltage-word", ["thrust-curve", "SY250", "--voltage", "lots"], ["--voltage", "lots"]),
    ("plot-xyz", ["track", "square", "--plot", "x.xyz"], ["--plot", "x.xyz", ".png"]),
    ("plot-xyz-thrust", ["thrust-curve", "SY250", "--plot", "x.xyz"], ["--plot", "x.xyz", ".png"]),
    ("unknown-key", ["inspect", "unknown_key.yaml"], ["unknown_key.yaml", "colour", "propulsion"]),
    # airframe files
    ("malformed-yaml", ["inspect", "malformed.yaml"], ["malformed.yaml", "malformed YAML", "line"]),
    ("yaml-list", ["inspect", "list.yaml"], ["list.yaml", "mapping"]),
    ("shape-mismatch", ["inspect", "mismatch.yaml"], ["mismatch.yaml", "alpha"]),
    ("wheelbase-limit", ["inspect", "too_wide.yaml"], ["too_wide.yaml", "wheelbase"]),
    ("wheelbase-negative", ["inspect", "negative.yaml"], ["negative.yaml", "wheelbase_front_mm"]),
    ("props-overlap", ["inspect", "props_overlap.yaml"], ["props_overlap.yaml", "propeller"]),
    ("propulsion-unknown-key", ["inspect", "prop_key.yaml"], ["prop_key.yaml", "kv"]),
    ("propulsion-not-mapping", ["inspect", "prop_scalar.yaml"], ["prop_scalar.yaml", "propulsion"]),
    ("component-outside", ["inspect", "outside.yaml"], ["outside.yaml", "camera"]),
    ("missing-key", ["inspect", "missing_key.yaml"], ["missing_key.yaml", "required"]),
    ("nan-angle", ["inspect", "nan.yaml"], ["nan.yaml", "alpha_deg"]),
    ("unknown-airframe", ["inspect", "XY999"], ["XY999", "SY250"]),
    ("missing-airframe-file", ["inspect", "nope.yaml"], ["nope.yaml", "not found"]),
    ("airframes-missing-file", ["airframes", "--airframe-file", "nope.yaml"], ["nope.yaml"]),
    ("build-nothing", ["build"], ["build", "--all"]),
    ("build-unknown", ["build", "XY999"], ["XY999"]),
    ("build-out-is-file", ["build", "--airframe-file", "my.yaml", "--out", "afile"], ["--out", "afile"]),
    ("build-own-models", ["build", "--airframe-file", "my.yaml", "--out", "@models"], ["--out", "seed"]),
    # tracks
    ("unknown-track", ["track", "nowhere"], ["nowhere", "square"]),
    ("two-waypoints", ["track", "two_wp.yaml"], ["two_wp.yaml", "waypoints"]),
    ("nan-waypoint", ["track", "nan_wp.yaml"], ["nan_wp.yaml", "waypoints"]),
    ("repeated-waypoint", ["track", "repeat_wp.yaml"], ["repeat_wp.yaml", "repeats"]),
    ("track-unknown-key", ["track", "track_key.yaml"], ["track_key.yaml", "speed"]),
    ("track-laps-zero", ["track", "track_laps.yaml"], ["track_laps.yaml", "laps"]),
    ("gate-below-ground", ["track", "low_gate.yaml"], ["low_gate.yaml", "ground"]),
    ("fly-unknown-track", ["fly", "SY250", "nowhere", "--out", "o"], ["nowhere"]),
    # run flags
    ("laps-zero", ["fly", "--laps", "0"], ["--laps", "'0'"]),
    ("laps-word", ["fly", "--laps", "two"], ["--laps", "two"]),
    ("laps-huge", ["fly", "--laps", "100000"], ["--laps", "100000", "1000"]),
    ("gains-missing", ["fly", "--gains", "nope.yaml", "--out", "o"], ["nope.yaml"]),
    ("gains-bad", ["fly", "--gains", "gains_bad.yaml", "--out", "o"], ["gains_bad.yaml", "kp"]),
    ("pilot-bad", ["fly", "--pilot", "pilot_bad.yaml", "--out", "o"], ["pilot_bad.yaml", "top_speed"]),
    ("fly-out-is-file", ["fly", "--out", "afile/run"], ["--out", "afile"]),
    ("fly-save-unwritable", ["fly", "--out", "o", "--save", "afile/x.rrd"], ["--save", "afile"]),
    ("fly-save-suffix", ["fly", "--out", "o", "--save", "lap.mp4"], ["--save", ".rrd"]),
    ("fly-unknown-flag", ["fly", "--bogus"], ["--bogus"]),
    ("unknown-command", ["flyy"], ["flyy"]),
    # sweep and report
    ("sweep-unknown-airframe", ["sweep", "--airframes", "XY999", "--out", "o"], ["XY999"]),
    ("sweep-unknown-track", ["sweep", "--tracks", "nowhere", "--out", "o"], ["nowhere"]),
    ("sweep-jobs-zero", ["sweep", "-j", "0", "--out", "o"], ["--jobs", "'0'"]),
    ("sweep-seeds-zero", ["sweep", "--seeds", "0", "--out", "o"], ["--seeds", "'0'"]),
    ("sweep-laps-word", ["sweep", "--laps", "x", "--out", "o"], ["--laps", "'x'"]),
    ("sweep-timeout-nan", ["sweep", "--timeout", "nan", "--out", "o"], ["--timeout", "nan"]),
    ("sweep-backend", ["sweep", "--backend", "slurm"], ["--backend", "slurm"]),
    ("sweep-gains-missing", ["sweep", "--tracks", "square", "--gains", "nope.yaml", "--out", "o"], ["nope.yaml"]),
    ("sweep-pilot-bad", ["sweep", "--tracks", "square", "--pilot", "pilot_bad.yaml", "--out", "o"], ["pilot_bad.yaml"]),
    ("sweep-out-is-file", ["sweep", "--airframes", "SY250", "--tracks", "square", "--out", "afile"], ["--out", "afile"]),
    ("sweep-bad-airframe-file", ["sweep", "--airframes", "unknown_key.yaml", "--out", "o"], ["unknown_key.yaml"]),
    # render
    ("render-camera", ["render", "SY250", "square", "-o", "x.mp4", "--camera", "side"], ["--camera", "side", "fpv"]),
    ("render-fps-zero", ["render", "SY250", "square", "-o", "x.mp4", "--fps", "0"], ["--fps", "0"]),
    ("render-fps-huge", ["render", "SY250", "square", "-o", "x.mp4", "--fps", "1000", "--duration", "0.1"],
     ["--fps", "1000"]),
    ("render-duration", ["render", "SY250", "square", "-o", "x.mp4", "--duration", "-1"], ["--duration", "-1"]),
    ("render-still-time-alone", ["render", "SY250", "square", "-o", "x.mp4", "--still-time", "2"],
     ["--still-time", "--still"]),
    ("render-still-suffix", ["render", "SY250", "square", "-o", "x.mp4", "--still", "f.jpg"], ["--still", ".png"]),
    ("render-suffix", ["render", "SY250", "square", "-o", "x.avi"], ["-o", ".mp4"]),
    ("render-no-output", ["render", "SY250", "square"], ["-o"]),
    ("render-laps-zero", ["render", "SY250", "square", "-o", "x.mp4", "--laps", "0"], ["--laps"]),
    ("render-timeout-inf", ["render", "SY250", "square", "-o", "x.mp4", "--timeout", "inf"], ["--timeout"]),
    ("render-unknown-airframe", ["render", "XY999", "square", "-o", "x.mp4"], ["XY999"]),
    ("replay-missing", ["replay", "none.rrd"], ["none.rrd"]),
    # design
    ("design-nothing", ["design"], ["AIRFRAME", "--all"]),
    ("design-both", ["design", "SY250", "--all"], ["--all"]),
    ("design-requirements-bad", ["design", "SY250", "--requirements", "req_bad.yaml"], ["req_bad.yaml", "nonsense"]),
    ("design-plots-unwritable", ["design", "SY250", "--plots", "afile/plots"], ["--plots", "afile"]),
    ("design-save-seed-name", ["design", "sy.yaml", "--save"], ["sy.yaml", "SY250"]),
    ("design-unknown", ["design", "XY999"], ["XY999"]),
    # bench
    ("bench-steps-zero", ["bench", "--steps", "0"], ["--steps"]),
]


def _tree(root: Path) -> set[str]:
    return {str(p.relative_to(root)) for p in root.rglob("*")}


@pytest.mark.parametrize("argv, words", [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_bad_input_is_one_line_exit_2(workdir, monkeypatch, capsys, argv, words):
    from racemj.paths import MODELS_DIR

    monkeypatch.chdir(workdir)
    monkeypatch.delenv("DISPLAY", raising=False)
    argv = [str(MODELS_DIR) if a == "@models" else a for a in argv]
    before = _tree(workdir)
    try:
        rc = main(argv)
    except SystemExit as exc:  # argparse's own errors exit from inside parse_args
        rc = exc.code
    err = capsys.readouterr().err
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert rc == 2, err
    assert len(lines) == 1, err
    assert lines[0].startswith("racemj: error: "), err
    assert "Traceback" not in err
    for w in words:
        assert w in lines[0], f"{w!r} not in {lines[0]!r}"
    assert _tree(workdir) == before, "left files behind"


def test_rerun_without_display(workdir, monkeypatch, capsys):
    monkeypatch.chdir(workdir)
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    before = _tree(workdir)
    assert main(["fly", "--rerun", "--out", "o"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "--rerun" in err and "--save" in err
    assert _tree(workdir) == before


def test_table_covers_sixty_inputs():
    assert len({c[0] for c in CASES}) == len(CASES) >= 60


def test_mujoco_gl_bogus(workdir):
    env = dict(os.environ, MUJOCO_GL="bogus", PYTHONPATH=str(Path(__file__).resolve().parents[1]))
    before = _tree(workdir)
    p = subprocess.run([sys.executable, "-m", "racemj", "inspect", "SY250"], cwd=workdir, env=env,
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 2, p.stderr
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1 and "MUJOCO_GL" in lines[0] and "bogus" in lines[0] and "egl" in lines[0], p.stderr
    assert _tree(workdir) == before


@pytest.mark.slow  # 10 s on the 2-core machine (the fast suite's budget)
def test_json_stdout_is_only_json(tmp_path, capsys, monkeypatch):
    """``--json`` keeps stdout clean: notices and bars go to stderr."""
    import json

    monkeypatch.chdir(tmp_path)
    assert main(["fly", "--json", "--out", "run"]) == 0
    out = capsys.readouterr().out
    assert json.loads(out)["status"] == "completed"
