"""The optimisation driver: pymoo NSGA-II over the mixed design variables, ask–evaluate–tell.

Mixed variables are pymoo's own (``pymoo.core.variable``): the shape is a :class:`~pymoo.core.variable.Choice`
(crossed over uniformly, mutated by a random other choice), the cells an
:class:`~pymoo.core.variable.Integer` (SBX/PM on floats, then rounded), the rest
:class:`~pymoo.core.variable.Real` (SBX/PM); ``MixedVariableMating`` applies each operator to its group,
with NSGA-II's binary tournament (dominance, then crowding) for the parents and pymoo's duplicate
elimination on the variable dictionaries. A categorical shape is not ordered, so no integer coding of it
with rounding (which would make NSY "between" SY and HS) is used.

Constraints: one inequality ``G = violation`` (≤ 0 feasible; see :mod:`racemj.optimize.evaluate`), so
NSGA-II's constrained domination ranks every feasible candidate before every infeasible one, and
infeasible ones by how far they miss. The algorithm's random generator is seeded (pymoo 0.6's
``random_state``); evaluation is deterministic and cached, so the same seed gives the same candidates,
generation after generation, and the same front.

The front is the non-dominated set of *every* feasible candidate the run evaluated (not only the last
population), de-duplicated by content hash.
"""

from __future__ import annotations

import math
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .problem import Problem

INFEASIBLE_F = 1e9
"""Objective value handed to pymoo for infeasible candidates (constrained domination never compares it)."""


@dataclass
class OptimizeResult:
    """What :func:`run_optimization` produced: every record of the run, the front, the seeds, timings."""

    out_dir: Path
    problem: Problem
    seed: int
    records: list = field(default_factory=list)      # in evaluation order, unique keys
    front: list = field(default_factory=list)        # feasible, non-dominated records
    seeds: list = field(default_factory=list)        # the 15 seed frames' records
    pilot: str = ""
    computed: int = 0      # design candidates evaluated in this run (not read from the store)
    cached: int = 0        # design candidates read from the store
    seeds_computed: int = 0
    wall_s: float = 0.0


def pymoo_variables(problem: Problem) -> dict:
    """pymoo variables of the free design variables (fixed ones are filled in by the encoding)."""
    from pymoo.core.variable import Choice, Integer, Real

    out = {}
    for v in problem.free_variables():
        if v.kind == "choice":
            out[v.key] = Choice(options=list(v.choices))
        elif v.kind == "integer":
            out[v.key] = Integer(bounds=v.bounds)
        else:
            out[v.key] = Real(bounds=v.bounds)
    return out


def make_algorithm(problem: Problem, pop: int):
    from pymoo.algorithms.moo.nsga2 import NSGA2, binary_tournament
    from pymoo.core.mixed import MixedVariableDuplicateElimination, MixedVariableMating, MixedVariableSampling
    from pymoo.operators.selection.tournament import TournamentSelection

    dedup = MixedVariableDuplicateElimination()
    return NSGA2(pop_size=pop, sampling=MixedVariableSampling(),
                 mating=MixedVariableMating(selection=TournamentSelection(func_comp=binary_tournament),
                                            eliminate_duplicates=dedup),
                 eliminate_duplicates=dedup)


def eval_config(problem: Problem) -> dict:
    from .evaluate import resolve_pilot

    return {"tracks": list(problem.tracks), "laps": problem.laps, "pilot": resolve_pilot(problem.pilot),
            "constraints": dict(problem.constraints.__dict__)}


def non_dominated(F: np.ndarray) -> np.ndarray:
    """Indices of the non-dominated rows of ``F`` (n, k), all minimised (first of exact duplicates kept)."""
    keep = []
    for i in range(len(F)):
        dominated = False
        for j in range(len(F)):
            if j != i and np.all(F[j] <= F[i]) and (np.any(F[j] < F[i]) or j < i):
                dominated = True
                break
        if not dominated:
            keep.append(i)
    return np.array(keep, dtype=int)


def _jobs_for(items, settings, config, store, bar, records, kind):
    """Split ``items`` ``(values, vehicle)`` into cached records and jobs to run; de-duplicate by key."""
    from .encoding import candidate_key

    keys, jobs = [], []
    seen = set()
    for values, vehicle in items:
        key = candidate_key(vehicle, settings)
        keys.append(key)
        if key in records or key in seen:  # evaluated earlier in the run, or twice in this batch
            bar.update(1)
            continue
        rec = store.get(key)
        if rec is not None:
            records[key] = rec
            bar.update(1)
            continue
        seen.add(key)
        jobs.append({"key": key, "kind": kind, "values": values, "vehicle": vehicle, "config": config})
    return keys, jobs


def run_optimization(problem: Problem, out: str | Path, *, seed: int = 0, jobs: int = 1, backend: str = "local",
                     address: str | None = None, pop: int | None = None, gen: int | None = None,
                     seeds: bool = True, progress: bool = True) -> OptimizeResult:
    """Optimise ``problem`` into ``out`` (see the module docstring); then evaluate the 15 seed frames.

    Args:
        problem: the loaded problem.  out: output folder (the result store lives in ``out/candidates``).
        seed: the optimiser's random seed.  jobs: parallel evaluations.
        backend: ``local`` or ``ray`` (:mod:`racemj.backends`).  address: Ray cluster address.
        pop, gen: override the problem's population size and generations.
        seeds: evaluate the shipped seed frames with the same objectives (for the report).
        progress: a tqdm bar on stderr.
    """
    from pymoo.core.evaluator import Evaluator
    from pymoo.core.problem import Problem as PymooProblem
    from pymoo.problems.static import StaticProblem
    from tqdm import tqdm

    from ..backends import Backend, JobFailed
    from ..errors import RacemjError
    from .encoding import encode
    from .evaluate import objective_values
    from .store import Store, evaluate_job, failed_record

    t0 = time.perf_counter()
    out = Path(out)
    pop = pop or problem.pop
    gen = gen or problem.gen
    store = Store(out)
    settings = problem.settings_key()
    config = eval_config(problem)
    n_obj = len(problem.objectives)
    mp = PymooProblem(vars=pymoo_variables(problem), n_obj=n_obj, n_ieq_constr=1)
    algorithm = make_algorithm(problem, pop)
    algorithm.setup(mp, termination=("n_gen", gen), seed=seed, verbose=False)
    seed_names = _seed_names() if seeds else []
    bar = tqdm(total=pop * gen + len(seed_names), desc="optimize", unit="cand", disable=not progress,
               file=sys.stderr, dynamic_ncols=True)
    records: dict = {}
    order: list = []
    result = OptimizeResult(out_dir=out, problem=problem, seed=seed, pilot=config["pilot"])
    backend_ = Backend(backend, jobs, address)

    def done(job, rec):
        if isinstance(rec, JobFailed) and not rec.worker_died:  # the job never ran (evaluate_job catches its own)
            raise RacemjError(f"--backend {backend}: candidate {job['key']}: {rec.reason}")
        if isinstance(rec, JobFailed):  # its worker died twice: a failed candidate, stored like one that raised
            rec = failed_record(job, rec.reason)
        rec = {k: v for k, v in rec.items()}
        store.put(rec)
        records[rec["key"]] = rec
        if rec.get("kind") == "seed":
            result.seeds_computed += 1
        else:
            result.computed += 1
        bar.update(1)

    try:
        g = 0
        while algorithm.has_next():
            g += 1
            pop_ = algorithm.ask()
            X = pop_.get("X")
            items = [encode(dict(x), problem) for x in X]
            keys, todo = _jobs_for(items, settings, config, store, bar, records, "candidate")
            backend_.run(evaluate_job, todo, done)
            F = np.full((len(keys), n_obj), INFEASIBLE_F)
            G = np.zeros((len(keys), 1))
            for i, key in enumerate(keys):
                rec = records[key]
                if key not in order:
                    order.append(key)
                if rec["feasible"]:
                    F[i] = objective_values(rec, problem.objectives, problem.lap_time_mode)
                else:
                    G[i, 0] = max(float(rec["violation"]), 1e-6)
            Evaluator().eval(StaticProblem(mp, F=F, G=G), pop_)
            algorithm.tell(infills=pop_)
            bar.set_postfix_str(f"gen {g}/{gen}, feasible {sum(records[k]['feasible'] for k in order)}/{len(order)}")
        if seed_names:
            items = [(None, v) for v in _seed_vehicles(seed_names)]
            keys, todo = _jobs_for(items, settings, config, store, bar, records, "seed")
            backend_.run(evaluate_job, todo, done)
            result.seeds = [records[k] for k in keys]
    finally:
        backend_.close()
        bar.close()
    result.records = [records[k] for k in order]
    result.cached = len(result.records) - result.computed
    feas = [r for r in result.records if r["feasible"]]
    if feas:
        F = np.array([objective_values(r, problem.objectives, problem.lap_time_mode) for r in feas])
        result.front = [feas[i] for i in non_dominated(F)]
        result.front.sort(key=lambda r: objective_values(r, problem.objectives, problem.lap_time_mode))
    result.wall_s = time.perf_counter() - t0
    return result


def _seed_names() -> list[str]:
    from ..airframe.spec import seed_airframe_names

    return seed_airframe_names()


def _seed_vehicles(names) -> list[dict]:
    from ..airframe.spec import seed_airframe_path
    from ..yamlio import load_yaml

    return [dict(load_yaml(seed_airframe_path(n))) for n in names]


def knee_and_utopia(F: np.ndarray) -> tuple[int, int]:
    """Indices of the knee point and of the utopia-point pick of a front ``F`` (n, k), all minimised.

    Objectives are normalised over the front to [0, 1] (ideal 0, nadir 1). Utopia pick: the member
    closest (Euclidean) to the utopia point 0 — the rule of Castiblanco Quintero et al. (2026). Knee: the
    member farthest below the hyperplane through the front's k anchor points (each objective's best) (Das 1999; Deb & Gupta 2011),
    i.e. the one whose trade-off bulges most; when the anchors are degenerate (fewer than k distinct) or
    span a plane that does not face the utopia point (a normal with a component ≤ 0), the plane Σ f = 1 is used
    (the knee is then the member with the smallest sum of normalised objectives).
    """
    n, k = F.shape
    if n == 1:
        return 0, 0
    lo, hi = F.min(axis=0), F.max(axis=0)
    span = np.where(hi - lo > 0, hi - lo, 1.0)
    Z = (F - lo) / span
    utopia = int(np.argmin(np.linalg.norm(Z, axis=1)))
    ext = np.array([int(np.argmin(Z[:, j])) for j in range(k)])  # anchor points: each objective's best
    P = Z[ext]
    normal, offset = None, None
    if len(set(ext.tolist())) == k and k > 1:
        try:
            w = np.linalg.solve(P, np.ones(k))  # plane w·z = 1 through the extremes
            if np.all(np.isfinite(w)) and np.all(w > 0):  # a plane facing the utopia point
                normal, offset = w / np.linalg.norm(w), 1.0 / np.linalg.norm(w)
        except np.linalg.LinAlgError:
            pass
    if normal is None:
        normal, offset = np.ones(k) / math.sqrt(k), 1.0 / math.sqrt(k)
    dist = offset - Z @ normal  # > 0: below the plane (towards the utopia point)
    knee = int(np.argmax(dist))
    return knee, utopia


__all__ = ["OptimizeResult", "knee_and_utopia", "make_algorithm", "non_dominated", "pymoo_variables",
           "run_optimization"]
