"""The result store (one JSON per candidate under ``OUT/candidates/``) and the evaluation backends.

A record is written atomically (:func:`racemj.io.write_json`) as soon as its evaluation returns, named by
the candidate's content hash (:func:`racemj.optimize.encoding.candidate_key`), so an interrupted run
resumes: every candidate already on disk is read back instead of flown again, and the optimiser, which is
seeded, asks for the same candidates in the same order — a re-run gives the identical front.

Backends: ``local`` — a pool of ``spawn``-ed processes (``concurrent.futures.ProcessPoolExecutor``), kept
for the whole run; ``ray`` — Ray tasks (``pip install 'racemj[cluster]'``); ``jobs == 1`` — in this process.
"""

from __future__ import annotations

import json
import traceback
from collections.abc import Callable, Iterable
from pathlib import Path

from ..errors import RacemjError


class Store:
    """Candidate records under ``OUT/candidates/<key>.json``."""

    def __init__(self, out: Path) -> None:
        from ..io import make_dirs, remove_stale_tmp

        self.dir = make_dirs(Path(out) / "candidates", "--out")
        remove_stale_tmp(self.dir)

    def path(self, key: str) -> Path:
        return self.dir / f"{key}.json"

    def get(self, key: str) -> dict | None:
        """The stored record, or None (absent, or unreadable: then it is evaluated again)."""
        p = self.path(key)
        if not p.is_file():
            return None
        try:
            rec = json.loads(p.read_text())
        except (OSError, ValueError):
            return None
        return rec if isinstance(rec, dict) and rec.get("key") == key else None

    def put(self, rec: dict) -> None:
        from ..io import write_json

        write_json(self.path(rec["key"]), rec, "--out")


def _evaluate_job(job: dict) -> dict:
    """Worker entry: evaluate one job ``{"key", "vehicle", "config", ...}``; a crash becomes a record."""
    from .evaluate import evaluate_vehicle

    try:
        rec = evaluate_vehicle(job["vehicle"], job["config"])
    except Exception as exc:  # a bug or a numerical failure in one candidate must not stop the run
        rec = {"name": job["vehicle"].get("name"), "feasible": False, "stage": "error", "violation": 1.0,
               "reason": f"{type(exc).__name__}: {exc}", "checks": {}, "gains": {}, "flights": {}, "metrics": {},
               "seconds": {}, "traceback": traceback.format_exc(limit=5)}
    return {**{k: v for k, v in job.items() if k != "config"}, **rec}


def _worker_init() -> None:
    import signal

    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the driver's: workers finish their candidate


class Backend:
    """Runs evaluation jobs and calls ``done(record)`` for each as it finishes (in completion order)."""

    def __init__(self, kind: str = "local", jobs: int = 1, address: str | None = None) -> None:
        if kind not in ("local", "ray"):
            raise RacemjError(f"--backend = {kind!r}: one of local, ray")
        self.kind, self.jobs, self.address = kind, max(1, int(jobs)), address
        self._pool = None
        self._ray_started = False

    def run(self, jobs: Iterable[dict], done: Callable[[dict], None]) -> None:
        jobs = list(jobs)
        if not jobs:
            return
        if self.kind == "ray":
            self._run_ray(jobs, done)
        elif self.jobs == 1:
            for job in jobs:
                done(_evaluate_job(job))
        else:
            self._run_local(jobs, done)

    def _run_local(self, jobs: list[dict], done) -> None:
        import multiprocessing as mp
        from concurrent.futures import ProcessPoolExecutor, as_completed

        if self._pool is None:
            self._pool = ProcessPoolExecutor(max_workers=self.jobs, mp_context=mp.get_context("spawn"),
                                             initializer=_worker_init)
        futures = [self._pool.submit(_evaluate_job, job) for job in jobs]
        try:
            for fut in as_completed(futures):
                done(fut.result())
        except KeyboardInterrupt:
            for fut in futures:
                fut.cancel()
            raise

    def _run_ray(self, jobs: list[dict], done) -> None:
        try:
            import ray
        except ImportError:
            raise RacemjError("--backend ray needs Ray: pip install 'racemj[cluster]'") from None
        if not ray.is_initialized():
            kwargs = {"address": self.address or None, "include_dashboard": False, "log_to_driver": False}
            if not self.address:
                kwargs["num_cpus"] = self.jobs
            ray.init(**kwargs)
            self._ray_started = True
        task = ray.remote(num_cpus=1, max_retries=0)(_evaluate_job)
        pending = [task.remote(job) for job in jobs]
        try:
            while pending:
                ready, pending = ray.wait(pending, num_returns=1)
                for ref in ready:
                    done(ray.get(ref))
        except KeyboardInterrupt:
            for ref in pending:
                ray.cancel(ref, force=True)
            raise

    def close(self) -> None:
        if self._pool is not None:
            self._pool.shutdown(wait=True, cancel_futures=True)
            self._pool = None
        if self._ray_started:
            import ray

            ray.shutdown()
            self._ray_started = False


__all__ = ["Backend", "Store"]
