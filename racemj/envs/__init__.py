"""Gymnasium environments on the racemj simulator; ``import racemj.envs`` registers them.

* ``racemj/Race-v0`` — :class:`racemj.envs.race.RaceEnv`, one drone; ``gymnasium.make_vec("racemj/Race-v0",
  num_envs=N, vectorization_mode="vector_entry_point")`` gives :class:`racemj.envs.vector.RaceVecEnv`.
* ``racemj/RaceVec-v0`` — the vector env directly (``gymnasium.make_vec("racemj/RaceVec-v0", num_envs=N)``).

The batched stepper of many simulators is :mod:`racemj.envs.batch`.
"""

from __future__ import annotations

import gymnasium

_ENTRY = "racemj.envs.race:RaceEnv"
_VECTOR_ENTRY = "racemj.envs.vector:RaceVecEnv"

for _id, _entry in (("racemj/Race-v0", _ENTRY), ("racemj/RaceVec-v0", None)):
    if _id not in gymnasium.registry:
        gymnasium.register(id=_id, entry_point=_entry, vector_entry_point=_VECTOR_ENTRY, disable_env_checker=False)
