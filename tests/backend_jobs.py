"""Jobs for the backend tests (tests/test_backend.py, test_sweep.py, test_optimize.py): tiny functions that count
their attempts with marker files in a folder and kill their own worker on cue, and the pool-worker census.

A Ray cluster at ``RAY_ADDRESS`` must share this machine's file system for the marker files (``ray start --head``
on the CI machine does); the ``ray_session`` fixture (conftest.py) ships this module to Ray workers by value.
"""

from __future__ import annotations

import os
import signal
import time
from pathlib import Path


# ---- job functions (module level: a spawned worker imports them by name; Ray gets them by value) --------------------------------------------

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
    """Pids of this process's pool workers (their command line carries ``racemj.backends.WORKER_MARK``; not a
    session Ray's processes)."""
    import psutil

    from racemj.backends import WORKER_MARK

    pids = set()
    for child in psutil.Process().children():
        try:
            if WORKER_MARK in child.cmdline() and child.status() != psutil.STATUS_ZOMBIE:
                pids.add(child.pid)
        except psutil.NoSuchProcess:
            pass
    return pids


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
