"""Sweeps: stable run ids, resume, interruption (in process and in the pool), a killed worker, corrupt results,
failures, bad input, report, Ray identity."""

from __future__ import annotations

import functools
import json
import shutil
from pathlib import Path

import numpy as np
import pytest

import racemj.batch.sweep as sweep_mod
from racemj.batch import build_report, expand_runs, run_sweep
from racemj.cli import main
from racemj.errors import RacemjError
from backend_jobs import attempts, die_once_then_fly, pool_workers

FRAMES = ["SY250", "HS200"]
TRACKS = ["square", "i"]


@pytest.fixture(scope="module")
def runs():
    return expand_runs(FRAMES, TRACKS)


@pytest.fixture(scope="module")
def reference(tmp_path_factory, runs):
    """One uninterrupted sweep with a process pool of 2 (the reference table)."""
    out = tmp_path_factory.mktemp("ref")
    res = run_sweep(runs, out, jobs=2, progress=False)
    return out, res


def _table(out: Path) -> str:
    return (out / "results.csv").read_text()


def test_run_ids_stable_distinct_and_safe(runs):
    again = expand_runs(["sy250,hs200"], ["square,i"])  # names are case-insensitive, comma lists allowed
    assert [r.run_id for r in again] == [r.run_id for r in runs]  # same configuration → same id
    ids = [r.run_id for r in runs] + [r.run_id for r in expand_runs(FRAMES, TRACKS, laps=2, seeds=2)]
    assert len(set(ids)) == 4 + 8  # 4 one-lap runs + 8 two-lap × 2-seed runs, all distinct
    assert all("/" not in i and not i.startswith(".") for i in ids)
    assert runs[0].run_id.startswith("SY250__square__l1__s0__")
    assert len(expand_runs(["all"], ["all"])) == 15 * 5


def test_seed_offsets():
    assert not sweep_mod.start_offset(0).any()  # seed 0 = nominal start
    off = sweep_mod.start_offset(3)
    assert (abs(off) <= 0.1).all() and abs(off).max() > 0  # ±0.1 m box, not zero
    assert (off == sweep_mod.start_offset(3)).all()  # reproducible


def test_sweep_writes_results_and_resume_skips(reference, runs, monkeypatch):
    out, res = reference
    assert res.computed == 4 and res.skipped == 0 and not res.failed
    rows = res.rows
    assert [r["run_id"] for r in rows] == [r.run_id for r in runs]
    for r in rows:
        assert r["status"] == "completed" and 5 < r["lap_time_s"] < 60  # square ~10 s, i ~20 s at ~10 m/s
        assert (out / "runs" / r["run_id"] / "trace.parquet").is_file()
        # the peak thrust is hover thrust plus the largest deviation (its definition)
        assert r["peak_thrust_n"] == pytest.approx(r["hover_thrust_n"] + r["thrust_dev_n_max"], rel=1e-12)
    assert {r["shape"] for r in rows} == {"SY", "HS"} and {r["wheelbase_front_mm"] for r in rows} == {250.0, 200.0}
    before = _table(out)
    calls = []
    monkeypatch.setattr(sweep_mod, "compute_run", lambda spec: calls.append(spec) or pytest.fail("recomputed"))
    again = run_sweep(runs, out, jobs=1, progress=False)
    assert calls == [] and again.skipped == 4 and again.computed == 0
    assert _table(out) == before


def test_inline_equals_pool(reference, runs, tmp_path):
    out, _ = reference
    run_sweep(runs, tmp_path, jobs=1, progress=False)  # same runs flown in this process
    assert _table(tmp_path) == _table(out)  # deterministic: identical tables


def test_interrupted_sweep_resumes_to_the_same_table(reference, runs, tmp_path, monkeypatch):
    out, _ = reference
    real = sweep_mod.compute_run
    n = {"calls": 0}

    def flaky(spec):
        n["calls"] += 1
        if n["calls"] == 3:
            raise KeyboardInterrupt  # Ctrl-C during the third run
        return real(spec)

    monkeypatch.setattr(sweep_mod, "compute_run", flaky)
    with pytest.raises(KeyboardInterrupt):
        run_sweep(runs, tmp_path, jobs=1, progress=False)
    done = [p.name for p in (tmp_path / "runs").iterdir() if (p / "summary.json").exists()]
    assert len(done) == 2  # the two finished runs are intact
    assert len(_table(tmp_path).splitlines()) == 1 + 2  # and tabled
    monkeypatch.setattr(sweep_mod, "compute_run", real)
    res = run_sweep(runs, tmp_path, jobs=2, progress=False)
    assert res.skipped == 2 and res.computed == 2
    assert _table(tmp_path) == _table(out)


def test_corrupt_summary_is_reported_and_recomputed(reference, runs, tmp_path):
    out, _ = reference
    shutil.copytree(out / "runs", tmp_path / "runs")
    victim = tmp_path / "runs" / runs[1].run_id / "summary.json"
    victim.write_text('{"status": "completed", "lap_ti')  # truncated file
    other = tmp_path / "runs" / runs[2].run_id / "summary.json"
    data = json.loads(other.read_text())
    data["run"]["run_id"] = "someone-else"
    other.write_text(json.dumps(data))
    res = run_sweep(runs, tmp_path, jobs=1, progress=False)
    assert res.computed == 2 and res.skipped == 2
    assert len(res.warnings) == 2 and "unreadable" in res.warnings[0] and "belongs to" in res.warnings[1]
    assert _table(tmp_path) == _table(out)


def test_failed_run_is_recorded_and_sweep_goes_on(tmp_path, monkeypatch):
    runs = expand_runs(["SY250"], TRACKS)

    def fly_or_fail(vehicle, track, **kw):
        if track.name == "square":
            raise RuntimeError("motor on fire")
        return real_fly(vehicle, track, **kw)

    real_fly = sweep_mod.fly
    monkeypatch.setattr(sweep_mod, "fly", fly_or_fail)
    res = run_sweep(runs, tmp_path, jobs=1, progress=False)
    assert [r["status"] for r in res.rows] == ["error", "completed"]
    assert res.failed == [{"run_id": runs[0].run_id, "status": "error", "error": "RuntimeError: motor on fire"}]
    # a failed run is tried again on the next sweep (and now succeeds)
    monkeypatch.setattr(sweep_mod, "fly", real_fly)
    res = run_sweep(runs, tmp_path, jobs=1, progress=False)
    assert res.computed == 1 and res.skipped == 1 and not res.failed


def test_frame_that_cannot_hover_fails_in_the_pool(tmp_path):
    heavy = tmp_path / "brick.yaml"
    heavy.write_text("name: brick\nshape: SY\nwheelbase_front_mm: 250\nwheelbase_rear_mm: 250\nalpha_deg: 90\n"
                     "beta_deg: 90\ncomponents:\n  battery:\n    mass_g: 5000\n")  # thrust-to-weight well below 1
    runs = expand_runs([str(heavy), "SY250"], ["square"])
    assert runs[0].airframe_label == "brick"  # user airframes go by their YAML name everywhere
    res = run_sweep(runs, tmp_path / "out", jobs=2, progress=False)
    assert res.rows[0]["status"] != "completed" and res.rows[1]["status"] == "completed"
    assert len(res.failed) == 1


def test_bad_input(tmp_path):
    with pytest.raises(RacemjError, match="unknown airframe 'XY999'.*SY250"):
        expand_runs(["XY999"], ["square"])
    with pytest.raises(RacemjError, match="square"):
        expand_runs(["SY250"], ["nowhere"])
    with pytest.raises(RacemjError, match="empty selection"):
        expand_runs([","], ["square"])
    with pytest.raises(RacemjError, match="--laps"):
        expand_runs(["SY250"], ["square"], laps=0)
    blocker = tmp_path / "file"
    blocker.write_text("")
    with pytest.raises(RacemjError, match="cannot write"):
        run_sweep(expand_runs(["SY250"], ["square"]), blocker / "out", progress=False)
    assert main(["sweep", "--airframes", "XY999", "--out", str(tmp_path / "o")]) == 2
    assert main(["sweep", "--tracks", "square", "-j", "0", "--out", str(tmp_path / "o")]) == 2
    assert main(["report", str(tmp_path)]) == 2  # no sweep table there


def test_report(reference):
    out, _ = reference
    path = build_report(out)
    text = path.read_text()
    for section in ("Table 12 analogue", "Table 13 analogue", "Table 14 analogue", "The paper's claims",
                    "SY frames lap fastest", "Turn thrust peaks near 7.5–9.3 N", "tight turns"):
        assert section in text
    for png in ("lap_time_heatmap.png", "shape_wheelbase.png", "fig17_effort_square.png", "fig17_thrust_square.png",
                "topview_square.png"):
        assert (out / png).stat().st_size > 1000
    assert (out / "tables" / "table14_i.csv").read_text().count("\n") == 1 + 2 * 12 * 4  # frames × legs × motors


@pytest.mark.slow  # 7 s on the 2-core machine (the fast suite's budget)
def test_report_folds_seeds_into_mean_spread_and_n(tmp_path):
    import csv

    runs = expand_runs(["SY250", "HS200"], ["square"], seeds=3)
    run_sweep(runs, tmp_path, jobs=2, progress=False)
    text = build_report(tmp_path).read_text()
    assert "3 seeds each, shown as their mean" in text
    laps = {}
    with open(tmp_path / "results.csv") as fh:
        for r in csv.DictReader(fh):
            laps.setdefault(r["airframe"], []).append(float(r["lap_time_s"]))
    for name, values in laps.items():
        assert len(values) == 3 and len(set(values)) > 1  # the seeds' starts differ, so do their laps
        cell = f"{np.mean(values):.2f} ± {np.std(values, ddof=1):.2f} (n 3/3)"
        assert cell in text, (name, cell)  # the lap table shows mean ± std and n


def test_cli_sweep(reference, tmp_path, capsys):
    out, _ = reference
    shutil.copytree(out / "runs", tmp_path / "runs")
    rc = main(["sweep", "--airframes", "SY250,HS200", "--tracks", "square", "i", "--out", str(tmp_path), "-q"])
    assert rc == 0
    assert "0 flown, 4 already done" in capsys.readouterr().out
    assert _table(tmp_path) == _table(out) and (tmp_path / "report.md").is_file()


def test_ray_backend_gives_the_same_table(reference, runs, tmp_path, ray_session):
    out, _ = reference  # flown by the local process pool
    res = run_sweep(runs, tmp_path, jobs=2, backend="ray", progress=False)
    assert res.computed == len(runs) == 4 and not res.failed
    assert _table(tmp_path) == _table(out)  # bit-identical numbers (floats written with repr)
    assert ray_session.is_initialized()  # the caller's Ray is used, not shut down


@pytest.mark.slow  # 7 s (local) on the 2-core machine; tests/test_faults_suite.py SIGKILLs a sweep in the fast suite
@pytest.mark.parametrize("kind", ["local", "ray"])
def test_worker_killed_mid_sweep_is_flown_again(kind, reference, runs, tmp_path, monkeypatch, request):
    """The worker flying the third run is killed (SIGKILL) the first time: that run is flown again and the
    sweep ends with every run, the same table as the uninterrupted one."""
    if kind == "ray":
        request.getfixturevalue("ray_session")
    out, _ = reference
    victim = runs[2].run_id
    monkeypatch.setattr(sweep_mod, "compute_run", functools.partial(die_once_then_fly, str(tmp_path), victim))
    res = run_sweep(runs, tmp_path / "sw", jobs=2, backend=kind, progress=False)
    assert attempts(tmp_path, victim) == 2
    assert res.computed == 4 and not res.failed
    assert _table(tmp_path / "sw") == _table(out)


def test_ctrl_c_stops_the_pool_and_the_sweep_resumes(reference, runs, tmp_path, monkeypatch):
    """Ctrl-C in the driver as it is about to store the third run: no worker outlives the sweep, two runs are on
    disk and tabled, and the next sweep flies only the other two, to the reference table."""
    pytest.importorskip("psutil", reason="psutil is not installed (it comes with the cluster extra)")
    out, _ = reference
    real_store = sweep_mod.store
    workers = set()

    def interrupt_at_the_third(out_dir, spec, outcome):
        if len(list((Path(out_dir) / "runs").glob("*/summary.json"))) == 2:
            workers.update(pool_workers())  # the one whose run came back, and the one flying the fourth
            raise KeyboardInterrupt
        return real_store(out_dir, spec, outcome)

    monkeypatch.setattr(sweep_mod, "store", interrupt_at_the_third)
    with pytest.raises(KeyboardInterrupt):
        run_sweep(runs, tmp_path, jobs=2, progress=False)
    assert len(workers) == 2 and not pool_workers()
    assert len(_table(tmp_path).splitlines()) == 1 + 2
    monkeypatch.setattr(sweep_mod, "store", real_store)
    res = run_sweep(runs, tmp_path, jobs=1, progress=False)
    assert res.skipped == 2 and res.computed == 2
    assert _table(tmp_path) == _table(out)
