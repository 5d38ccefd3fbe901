"""How racemj compiles the per-step path: :func:`hot`, ``numba.njit`` cached on disk and without reference counting.

Every function that :func:`racemj.sim.kernel.run_steps` runs per physics step is decorated with :func:`hot` (the
physical laws, the cascade, the pilot, the kernel's wiring). They allocate nothing: they read and write
preallocated arrays and records. With numba's runtime (NRT) on, each array view (``qpos[3:7]``, a gains row, a
record's array field) and each tuple of arrays unpacked costs an atomic increment and decrement of the array's
reference count; numba's pruning pass removes such pairs only where they meet in one basic block, not across the
branches of a controller (numba issue #2350). Counted on the SY250 lap (gdb breakpoints on ``NRT_incref`` and
``NRT_decref``): 143 of these atomic operations per physics step. Compiled without NRT (numba's ``_nrt=False`` flag,
which numba's own developers use to measure exactly this), the same code runs with none and gives bit-identical
laps; the full stack went from 188 k to 217 k steps/s (``racemj bench``, 2-core development machine). Any
allocation in a ``hot`` function is a compile error, so the "allocates nothing" rule of the hot path is enforced
by the compiler.

Functions that are called per step but allocate (none today) must use plain ``numba.njit``.
"""

from __future__ import annotations

from numba import njit

HOT_OPTIONS = {"cache": True, "_nrt": False}
"""numba options of every per-step function (see the module docstring)."""


def hot(fn=None, *, nogil: bool = False):
    """Decorate a per-step function: ``numba.njit(cache=True, _nrt=False)``, optionally releasing the GIL.

    Use as ``@hot`` or ``@hot(nogil=True)``.
    """
    options = dict(HOT_OPTIONS, nogil=nogil) if nogil else HOT_OPTIONS
    if fn is None:
        return njit(**options)
    return njit(**options)(fn)
