"""Learn to fly `square` through its gates in body-rate mode: cross-entropy method on a linear policy.

    PYTHONPATH=$PWD python scripts/learn_square.py [--iterations 60] [--population 16] [--seed 0] [--out DIR]

Dependency-free (numpy + the vector env, racemj.envs.learn). Writes OUT/learning_curve.png and
OUT/learning_curve.csv (per iteration: env steps, wall time, population mean, best and elite-mean return)
and prints the wall time, the random-action baseline and the learned policy's gates and return. OUT is
``runs/learn_square`` of the working directory (ignored by git); ``--out docs`` regenerates the README's
tracked figure on purpose.
`--sb3` instead trains stable-baselines3 PPO (the optional extra `rl`; skipped when it is not installed).
"""

from __future__ import annotations

import argparse
import csv
import io
from pathlib import Path

import gymnasium as gym

import racemj.envs  # noqa: F401 - registers racemj/Race-v0
from racemj.envs.learn import cem, evaluate, random_policy_return
from racemj.io import save_figure, write_text

DEFAULT_OUT = Path("runs") / "learn_square"
"""Where the curve goes without ``--out``: outside the tracked files (``docs/`` holds the README's copy)."""


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--iterations", type=int, default=60)
    ap.add_argument("--population", type=int, default=16)
    ap.add_argument("--elite", type=int, default=4)
    ap.add_argument("--episode-s", type=float, default=8.0)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--out", type=Path, default=DEFAULT_OUT,
                    help=f"folder for learning_curve.csv/.png (default ./{DEFAULT_OUT}; `--out docs` rewrites the "
                         "README's tracked figure)")
    ap.add_argument("--sb3", action="store_true", help="train SB3 PPO instead (needs the `rl` extra)")
    args = ap.parse_args()
    if args.sb3:
        try:
            from stable_baselines3 import PPO
        except ImportError:
            print("stable-baselines3 is not installed (pip install -e '.[rl]'): skipped")
            return
        from gymnasium.wrappers import FlattenObservation

        env = FlattenObservation(gym.make("racemj/Race-v0", action_mode="rates", max_episode_s=args.episode_s))
        model = PPO("MlpPolicy", env, seed=args.seed, verbose=1)
        model.learn(total_timesteps=200_000)
        return
    venv = gym.make_vec("racemj/Race-v0", num_envs=args.population, vectorization_mode="vector_entry_point",
                        action_mode="rates", max_episode_s=args.episode_s)
    steps = round(args.episode_s / 0.01)
    baseline = random_policy_return(venv, args.seed, steps)
    print(f"random actions: mean return {baseline:.2f}")
    res = cem(venv, iterations=args.iterations, elite=args.elite, seed=args.seed, episode_s=args.episode_s,
              log=lambda r: print(f"iter {r['iteration']:3d}  {r['env_steps']:8d} env-steps  {r['wall_s']:6.1f} s  "
                                  f"mean {r['mean']:7.2f}  elite {r['elite']:7.2f}  best {r['best']:7.2f}"))
    ret, gates = evaluate(venv, res.mean, 1000 + args.seed, args.episode_s)
    print(f"wall {res.wall_s:.1f} s; learned mean policy from 16 new seeded starts: return {ret:.2f}, "
          f"gates passed {gates.tolist()}")
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=list(res.curve[0]))
    w.writeheader()
    w.writerows(res.curve)
    write_text(args.out / "learning_curve.csv", buf.getvalue())
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    it = [r["env_steps"] for r in res.curve]
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot(it, [r["mean"] for r in res.curve], label="population mean")
    ax.plot(it, [r["elite"] for r in res.curve], label=f"elite mean (best {args.elite})")
    ax.plot(it, [r["best"] for r in res.curve], label="best", alpha=0.6)
    ax.axhline(baseline, color="grey", ls="--", label="random actions")
    ax.set_xlabel("env steps (10 ms each)")
    ax.set_ylabel(f"episode return ({args.episode_s:g} s)")
    ax.set_title(f"CEM, linear policy, SY250 on square (rates mode), seed {args.seed}: {res.wall_s:.0f} s wall")
    ax.legend()
    ax.grid(alpha=0.3)
    save_figure(fig, args.out / "learning_curve.png", dpi=110)
    print(f"wrote {args.out / 'learning_curve.png'}, {args.out / 'learning_curve.csv'}")


if __name__ == "__main__":
    main()
