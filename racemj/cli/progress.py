"""Feedback on long work, on stderr (stdout stays clean for ``--json``): tqdm bars and one-line notices.

* :class:`FlightProgress` — a runner observer (called between compiled chunks, never in the step)
  that shows a bar of gates passed, with ETA, once a flight has taken more than
  :data:`SHOW_AFTER_S` of wall time; a short lap shows nothing.
* :func:`compile_notice` — says once that the simulator is being compiled (the first run in a
  fresh install or after a code change) and about how long that takes.
"""

from __future__ import annotations

import sys
import time

SHOW_AFTER_S = 2.0
"""A flight shows a progress bar only once it has run this long (wall time, s)."""
COMPILE_S = "10"
"""First-run compile time of the kernel, s (measured 9 s for `racemj fly` with a cold cache on the 2-core dev machine)."""


class FlightProgress:
    """Observer: a tqdm bar of gates passed (``laps × waypoints + 1``), shown after :data:`SHOW_AFTER_S`."""

    def __init__(self, timeout_s: float, disable: bool = False, desc: str = "fly", quiet: bool = False) -> None:
        self.disable = disable
        self.quiet = quiet
        self.desc = desc
        self.timeout_s = timeout_s
        self.bar = None

    def on_reset(self, sim) -> None:
        # every input and output has been checked by now: the compile notice cannot precede an error line
        compile_notice(self.quiet)
        self.t0 = time.perf_counter()
        self.total = len(sim.splits)
        self.bar = None

    def on_chunk(self, sim, trace) -> None:
        if self.disable:
            return
        import numpy as np

        if self.bar is None:
            if time.perf_counter() - self.t0 < SHOW_AFTER_S:
                return
            from tqdm import tqdm

            self.bar = tqdm(total=self.total, unit="gate", desc=self.desc, file=sys.stderr, dynamic_ncols=True,
                            leave=False)
        passed = int(np.isfinite(sim.splits).sum())
        self.bar.set_postfix_str(f"{sim.data.time:.0f} s simulated", refresh=False)
        self.bar.update(passed - self.bar.n)

    def on_end(self, sim, result) -> None:
        if self.bar is not None:
            self.bar.close()
            self.bar = None


def kernel_needs_compiling() -> bool:
    """True if numba has no on-disk cache yet for some compiled function of the simulator kernel."""
    try:
        from numba.core.registry import CPUDispatcher

        from ..sim import kernel
    except ImportError:  # pragma: no cover
        return False
    for obj in vars(kernel).values():
        if isinstance(obj, CPUDispatcher) and getattr(obj, "_cache", None) is not None:
            try:
                index = obj._cache._cache_file._index_path  # numba's cache index file of this function
            except AttributeError:
                return False
            import os

            if not os.path.exists(index):
                return True
    return False


def compile_notice(quiet: bool = False) -> None:
    """Print, once, that the simulator is compiled now (only when its cache is missing)."""
    if not quiet and kernel_needs_compiling():
        print(f"racemj: compiling the simulator once, about {COMPILE_S} s (later runs start at once)",
              file=sys.stderr, flush=True)
