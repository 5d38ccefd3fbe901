"""A small, dependency-free learner for ``racemj/Race-v0`` in ``rates`` mode: the cross-entropy method on a
linear policy, in numpy, evaluated on the vector env (one sub-environment per candidate).

Policy (``LinearPolicy``): features ``φ`` (:func:`features`, 13 values) of the observation, all in W except
the body rates::

    φ = [clip(g − p, 4 m)/4, v/10, roll, pitch, yaw − yaw_0, ω_B/10, 1]

(``g`` the target gate's centre, ``p`` the position, ``v`` the velocity, ZYX angles from ``quat``), and
``u = W φ`` (W: 4 × 13) mapped to the action ``[m g (1 + 0.5 tanh u_0), 6 tanh u_1, 6 tanh u_2, 6 tanh u_3]``
(collective N around the weight, body rates rad/s). ``W = 0`` hovers; a cascade of P terms (tilt toward
the gate, rate against the tilt) is a point in this space.

Cross-entropy method: a Gaussian over the 52 weights; each iteration draws ``population`` candidates
(antithetic pairs), flies each for one episode from the same seeded start (the episode return is summed up
to the first termination or truncation; later steps of an auto-reset env are ignored), keeps the best
``elite`` and refits mean and standard deviation (plus a decaying noise floor). Deterministic for a seed.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np

from ..conventions import GRAVITY

N_FEATURES = 13
N_ACTIONS = 4
RATE_SCALE = 6.0
REL_CLIP_M = 4.0
"""Distance to the target gate beyond which only its direction is seen, m."""
"""Largest body rate the policy commands, rad/s."""


def _rpy(q: np.ndarray) -> np.ndarray:
    """ZYX roll, pitch, yaw of quaternions [w, x, y, z], shape (n, 4) → (n, 3)."""
    w, x, y, z = q[:, 0], q[:, 1], q[:, 2], q[:, 3]
    roll = np.arctan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    pitch = np.arcsin(np.clip(2 * (w * y - z * x), -1.0, 1.0))
    yaw = np.arctan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
    return np.stack([roll, pitch, yaw], axis=1)


def features(obs: dict, yaw0: float) -> np.ndarray:
    """The policy features (n, N_FEATURES) of a batched observation (see the module docstring)."""
    pos = obs["pos"].astype(np.float64)
    n = len(pos)
    target = np.asarray(obs["target_gate"]).reshape(n)
    gates = obs["gates_pos"].astype(np.float64)
    g = gates[np.arange(n), np.maximum(target, 0)]
    rel = g - pos
    dist = np.linalg.norm(rel, axis=1, keepdims=True)
    rel = rel * np.minimum(1.0, REL_CLIP_M / np.maximum(dist, 1e-9)) / REL_CLIP_M
    rpy = _rpy(obs["quat"].astype(np.float64))
    rpy[:, 2] = np.remainder(rpy[:, 2] - yaw0 + math.pi, 2 * math.pi) - math.pi
    return np.concatenate([rel, obs["vel"] / 10.0, rpy, obs["ang_vel"] / 10.0, np.ones((n, 1))], axis=1)


def actions(weights: np.ndarray, phi: np.ndarray, weight_n: float) -> np.ndarray:
    """Actions (n, 4) of per-env weight matrices ``weights`` (n, 4, N_FEATURES) on features ``phi`` (n, F)."""
    u = np.einsum("naf,nf->na", weights, phi)
    a = np.empty_like(u)
    a[:, 0] = weight_n * (1.0 + 0.5 * np.tanh(u[:, 0]))
    a[:, 1:] = RATE_SCALE * np.tanh(u[:, 1:])
    return a.astype(np.float32)


def rollout(venv, weights: np.ndarray, seed: int, max_steps: int, weight_n: float, yaw0: float) -> np.ndarray:
    """Episode return of each sub-environment i flown by ``weights[i]`` (n, 4, F), all from seed ``seed``."""
    n = venv.num_envs
    obs, _ = venv.reset(seed=[seed] * n)
    ret = np.zeros(n)
    alive = np.ones(n, dtype=bool)
    for _ in range(max_steps):
        obs, r, term, trunc, _ = venv.step(actions(weights, features(obs, yaw0), weight_n))
        ret += np.where(alive, r, 0.0)
        alive &= ~(term | trunc)
        if not alive.any():
            break
    return ret


def random_policy_return(venv, seed: int, max_steps: int) -> float:
    """Mean episode return of uniformly random actions (``action_space.sample()``), the baseline."""
    n = venv.num_envs
    venv.reset(seed=[seed] * n)
    venv.action_space.seed(seed)
    ret = np.zeros(n)
    alive = np.ones(n, dtype=bool)
    for _ in range(max_steps):
        _, r, term, trunc, _ = venv.step(venv.action_space.sample())
        ret += np.where(alive, r, 0.0)
        alive &= ~(term | trunc)
        if not alive.any():
            break
    return float(ret.mean())


@dataclass
class CEMResult:
    mean: np.ndarray                      # final mean weights (4, F)
    curve: list[dict] = field(default_factory=list)   # per iteration: iteration, env_steps, wall_s, mean, best, elite
    wall_s: float = 0.0


def cem(venv, *, iterations: int = 30, elite: int = 4, seed: int = 0, episode_s: float = 8.0, sigma0: float = 0.5,
        noise_floor: float = 0.05, log=None) -> CEMResult:
    """Cross-entropy method on the linear policy; ``venv.num_envs`` candidates per iteration (even)."""
    core = venv.cores[0]
    weight_n = core.sim.geometry.mass * GRAVITY
    yaw0 = core.track.start_yaw
    max_steps = round(episode_s / (core.control_steps * core.sim.dt))
    n = venv.num_envs
    rng = np.random.default_rng(seed)
    mu = np.zeros((N_ACTIONS, N_FEATURES))
    sd = np.full_like(mu, sigma0)
    res = CEMResult(mean=mu)
    t0 = time.perf_counter()
    steps = 0
    for it in range(iterations):
        half = rng.standard_normal((n // 2, N_ACTIONS, N_FEATURES))
        eps = np.concatenate([half, -half])[:n]
        cand = mu + sd * eps
        ret = rollout(venv, cand, seed + it, max_steps, weight_n, yaw0)
        steps += n * max_steps
        order = np.argsort(-ret)
        best = cand[order[:elite]]
        mu = best.mean(axis=0)
        sd = best.std(axis=0) + noise_floor * (1.0 - it / iterations)
        row = {"iteration": it + 1, "env_steps": steps, "wall_s": time.perf_counter() - t0,
               "mean": float(ret.mean()), "best": float(ret[order[0]]), "elite": float(ret[order[:elite]].mean())}
        res.curve.append(row)
        if log:
            log(row)
    res.mean = mu
    res.wall_s = time.perf_counter() - t0
    return res


def evaluate(venv, weights: np.ndarray, seed: int, episode_s: float) -> tuple[float, np.ndarray]:
    """Mean return and gates passed per sub-environment of one policy ``weights`` (4, F) from seeds seed + i."""
    core = venv.cores[0]
    weight_n = core.sim.geometry.mass * GRAVITY
    max_steps = round(episode_s / (core.control_steps * core.sim.dt))
    n = venv.num_envs
    obs, _ = venv.reset(seed=seed)
    w = np.broadcast_to(weights, (n,) + weights.shape)
    ret = np.zeros(n)
    gates = np.zeros(n, dtype=int)
    alive = np.ones(n, dtype=bool)
    for _ in range(max_steps):
        obs, r, term, trunc, info = venv.step(actions(w, features(obs, core.track.start_yaw), weight_n))
        ret += np.where(alive, r, 0.0)
        gates = np.where(alive, info["gates_passed"], gates)
        alive &= ~(term | trunc)
        if not alive.any():
            break
    return float(ret.mean()), gates
