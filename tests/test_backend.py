"""The one parallel backend (racemj.backends) of sweeps and the optimiser: a dead worker's job is retried once
and then failed with its reason, a job that raises is failed at once, Ctrl-C stops every worker and the
caller resumes; the same on the local process pool and on Ray.

Jobs here are tiny functions of this module that count their attempts with marker files in ``tmp_path``
(so a Ray cluster at ``RAY_ADDRESS`` must share this machine's file system, as ``ray start --head`` on
the CI machine does). The :func:`ray_session` fixture is the one Ray of the whole test session; the sweep
and optimiser tests import it from here.
"""

from __future__ import annotations

import json
import os
import signal
import sys
import threading
import time
from pathlib import Path

import pytest

from racemj.backends import Backend, JobFailed
from racemj.errors import RacemjError

RAY_MISSING = "Ray is not installed (pip install -c constraints.txt -e '.[cluster]')"


@pytest.fixture(scope="session")
def ray_session():
    """One Ray for the whole session: the cluster at ``RAY_ADDRESS`` if set, else a local instance of 2 CPUs."""
    ray = pytest.importorskip("ray", reason=RAY_MISSING)
    from ray import cloudpickle

    # Ray workers cannot import this test module: its job functions travel by value
    cloudpickle.register_pickle_by_value(sys.modules[__name__])
    started = not ray.is_initialized()
    if started:
        address = os.environ.get("RAY_ADDRESS")
        os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")
        ray.init(address=address, include_dashboard=False, log_to_driver=False,
                 **({} if address else {"num_cpus": 2, "_node_ip_address": "127.0.0.1"}))
    yield ray
    if started:
        ray.shutdown()


# ---- job functions (module level: a spawned worker imports them by name) --------------------------------------------

def attempt_number(folder: str, name: str) -> int:
    """Count this attempt of job ``name``: 1 on its first start, 2 on its second, …"""
    n = 1
    while True:
        try:
            with open(os.path.join(folder, f"{name}.attempt{n}"), "x"):
                return n
        except FileExistsError:
            n += 1


def attempts(folder: Path, name: str) -> int:
    return len(list(Path(folder).glob(f"{name}.attempt*")))


def square_or_die(item: tuple[int, str, int]) -> int:
    """``(x, folder, deaths)``: kill this worker on the first ``deaths`` attempts; raise if ``deaths < 0``; else x²."""
    x, folder, deaths = item
    n = attempt_number(folder, str(x))
    if n <= deaths:
        os.kill(os.getpid(), signal.SIGKILL)
    if deaths < 0:
        raise ValueError(f"no square for {x}")
    return x * x


def slow_square(item: tuple[int, str, float]) -> tuple[int, int]:
    """``(x, folder, seconds)``: x² after ``seconds``, with this worker's pid."""
    x, folder, seconds = item
    attempt_number(folder, str(x))
    time.sleep(seconds)
    return x * x, os.getpid()


def pool_workers() -> set[int]:
    """Pids of this process's spawned pool workers (not multiprocessing's resource tracker, which lives as long
    as this process does, nor a session Ray's processes)."""
    import psutil

    pids = set()
    for child in psutil.Process().children():
        try:
            if "spawn_main" in " ".join(child.cmdline()) and child.status() != psutil.STATUS_ZOMBIE:
                pids.add(child.pid)
        except psutil.NoSuchProcess:
            pass
    return pids


# ---- retries and failures ------------------------------------------------------------------------------------------

def _run(backend: Backend, fn, items) -> dict:
    out: dict = {}
    backend.run(fn, items, lambda item, outcome: out.__setitem__(item[0], outcome))
    return out


@pytest.mark.parametrize("kind", ["local", "ray"])
def test_dead_worker_is_retried_once_then_failed_with_its_reason(kind, tmp_path, request):
    if kind == "ray":
        request.getfixturevalue("ray_session")
    deaths = {2: 1, 4: 9, 5: -1}  # 2 dies once, 4 always, 5 raises
    items = [(x, str(tmp_path), deaths.get(x, 0)) for x in range(7)]
    with Backend(kind, 2) as backend:
        out = _run(backend, square_or_die, items)
    assert sorted(out) == list(range(7))  # every job has an outcome
    assert {x: out[x] for x in (0, 1, 2, 3, 6)} == {0: 0, 1: 1, 2: 4, 3: 9, 6: 36}  # 2 succeeded on its retry
    died = out[4]
    assert isinstance(died, JobFailed) and died.worker_died and died.attempts == 2
    assert died.reason.startswith("worker died on each of its 2 attempts")
    assert ("SIGKILL" if kind == "local" else "WorkerCrashedError") in died.reason
    assert out[5] == JobFailed("ValueError: no square for 5", 1)  # raising is the job's fault: not retried
    assert {x: attempts(tmp_path, str(x)) for x in range(7)} == {0: 1, 1: 1, 2: 2, 3: 1, 4: 2, 5: 1, 6: 1}


def test_in_process_records_a_raising_job_and_lets_ctrl_c_through(tmp_path):
    out = _run(Backend("local", 1), square_or_die, [(3, str(tmp_path), 0), (5, str(tmp_path), -1)])
    assert out == {3: 9, 5: JobFailed("ValueError: no square for 5", 1)}

    def interrupt(item):
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        _run(Backend("local", 1), interrupt, [(1,)])


def test_bad_options_are_one_line_errors():
    with pytest.raises(RacemjError, match=r"^--backend = 'dask': one of local, ray$"):
        Backend("dask", 2)
    with pytest.raises(RacemjError, match=r"^--jobs = 0: an integer ≥ 1$"):
        Backend("local", 0)


# ---- Ctrl-C --------------------------------------------------------------------------------------------------------

def test_ctrl_c_stops_every_worker_and_the_rerun_does_only_the_rest(tmp_path):
    """SIGINT to the workers is ignored (they go on); SIGINT to the driver stops the pool at once — it does not
    wait for the jobs in flight — leaves no child process, keeps what was stored, and a second call with the
    jobs not stored runs exactly those."""
    pytest.importorskip("psutil", reason="psutil is not installed (it comes with the cluster extra)")
    assert not pool_workers()
    store = tmp_path / "store"
    store.mkdir()
    items = [(x, str(tmp_path), 0.2 if x < 4 else 5.0) for x in range(8)]  # 4 quick jobs, then long ones
    pids: set[int] = set()
    sigint_at: list[float] = []

    def interrupt():
        sigint_at.append(time.perf_counter())
        os.kill(os.getpid(), signal.SIGINT)

    def done(item, outcome):
        value, pid = outcome
        pids.add(pid)
        tmp = store / f"{item[0]}.json.tmp"
        tmp.write_text(json.dumps(value))
        tmp.replace(store / f"{item[0]}.json")  # stored atomically, as sweep and optimize do
        n = len(list(store.glob("*.json")))
        if n == 1:
            for worker in pool_workers():
                os.kill(worker, signal.SIGINT)  # a terminal's Ctrl-C reaches the workers too: they ignore it
        if n == 4:
            threading.Timer(0.2, interrupt).start()  # lands while the driver waits on the two long jobs

    with pytest.raises(KeyboardInterrupt):
        with Backend("local", 2) as backend:
            backend.run(slow_square, items, done)
    stop_s = time.perf_counter() - sigint_at[0]
    assert stop_s < 2.0, f"{stop_s:.1f} s from Ctrl-C to the driver's return: it waited for the long jobs"
    stored = sorted(int(p.stem.split(".")[0]) for p in store.glob("*.json"))
    assert stored == [0, 1, 2, 3] and not list(store.glob("*.tmp"))
    assert len(pids) == 2  # the SIGINT'ed workers lived on: no job was started twice
    assert {x: attempts(tmp_path, str(x)) for x in range(4)} == {0: 1, 1: 1, 2: 1, 3: 1}
    assert not pool_workers(), "workers left after Ctrl-C"
    # the rerun: only what is not stored (quick this time)
    started = {x: attempts(tmp_path, str(x)) for x in range(8)}
    missing = [(x, str(tmp_path), 0.05) for x in range(8) if x not in stored]
    with Backend("local", 2) as again:
        out = _run(again, slow_square, missing)
    assert {x: v for x, (v, _) in out.items()} == {x: x * x for x in range(4, 8)}
    assert {x: attempts(tmp_path, str(x)) - started[x] for x in range(8)} == {x: int(x >= 4) for x in range(8)}
    assert not pool_workers()  # close() let the workers go


# ---- job functions that wrap the real ones (for the sweep and optimiser tests) -------------------------------------
# The tests patch these over the real entries in the driver only: a worker imports the real modules afresh.

def die_once_then_fly(folder: str, victim: str, spec):
    """A sweep's ``compute_run`` whose worker is killed the first time it gets run ``victim``."""
    from racemj.batch import sweep

    if spec.run_id == victim and attempt_number(folder, victim) == 1:
        os.kill(os.getpid(), signal.SIGKILL)
    return sweep.compute_run(spec)


def always_die_for_one(folder: str, job: dict) -> dict:
    """The optimiser's ``evaluate_job``, except that every worker given the first job to arrive is killed."""
    from racemj.optimize import store

    victim = Path(folder) / "victim"
    try:
        with open(victim, "x") as f:
            f.write(job["key"])
    except FileExistsError:
        pass
    if victim.read_text() == job["key"]:
        attempt_number(folder, job["key"])
        os.kill(os.getpid(), signal.SIGKILL)
    return store.evaluate_job(job)
