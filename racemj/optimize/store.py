"""The result store (one JSON per candidate under ``OUT/candidates/``) and the worker's job.

A record is written atomically (:func:`racemj.io.write_json`) as soon as its evaluation returns, named by
the candidate's content hash (:func:`racemj.optimize.encoding.candidate_key`), so an interrupted run
resumes: every candidate already on disk is read back instead of flown again, and the optimiser, which is
seeded, asks for the same candidates in the same order — a re-run gives the identical front.

Jobs run on :class:`racemj.backends.Backend` (in this process, a local process pool kept for the whole
run, or Ray tasks): a candidate whose worker dies is evaluated once more, and if that worker dies too it is
stored as a failed record (:func:`failed_record`, stage ``error``), like one whose evaluation raised, so a
resumed run reads it back and asks pymoo the same questions.
"""

from __future__ import annotations

import json
import traceback
from pathlib import Path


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


def failed_record(job: dict, reason: str, tb: str = "") -> dict:
    """The record of a candidate whose evaluation raised, or whose worker died twice: infeasible, stage ``error``."""
    rec = {"name": job["vehicle"].get("name"), "feasible": False, "stage": "error", "violation": 1.0,
           "reason": reason, "checks": {}, "gains": {}, "flights": {}, "metrics": {}, "seconds": {}, "traceback": tb}
    return {**{k: v for k, v in job.items() if k != "config"}, **rec}


def evaluate_job(job: dict) -> dict:
    """Worker entry: evaluate one job ``{"key", "vehicle", "config", ...}``; a crash becomes a record."""
    from .evaluate import evaluate_vehicle

    try:
        rec = evaluate_vehicle(job["vehicle"], job["config"])
    except Exception as exc:  # a bug or a numerical failure in one candidate must not stop the run
        return failed_record(job, f"{type(exc).__name__}: {exc}", traceback.format_exc(limit=5))
    return {**{k: v for k, v in job.items() if k != "config"}, **rec}


__all__ = ["Store", "evaluate_job", "failed_record"]
