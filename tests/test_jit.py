"""The per-step path is compiled without numba's reference counting (racemj.jit.hot), and that is safe.

Why it matters: with NRT on, the SY250 lap executed 143 atomic reference-count operations per physics step
(counted with gdb breakpoints on NRT_incref/NRT_decref); without them the full stack is 15 % faster. These tests
pin the three properties the speed rests on: every compiled function of the hot modules is a ``hot`` one (so none
can bring the runtime back through the call tree), a ``hot`` function really emits no reference counting for the
patterns the kernel uses (views, rows, record array fields, tuples of arrays), and allocation in one is a compile
error.
"""

from __future__ import annotations

import importlib
import re

import numba
import numpy as np
import pytest
from numba.core.caching import FunctionCache
from numba.core.registry import CPUDispatcher

from racemj.jit import HOT_OPTIONS

HOT_MODULES = [
    "racemj.physics.battery", "racemj.physics.drag", "racemj.physics.esc", "racemj.physics.motor",
    "racemj.physics.powertrain", "racemj.physics.propeller", "racemj.physics.steady",
    "racemj.control.allocation", "racemj.control.attitude", "racemj.control.cascade", "racemj.control.pid",
    "racemj.control.rates", "racemj.guidance.laws", "racemj.guidance.pilot", "racemj.guidance.tracking",
    "racemj.sim.kernel", "racemj.envs.progress", "racemj.envs.sticks",
]
ALLOCATING = {"racemj.guidance.pilot.pilot_update"}  # convenience wrapper for tests and notebooks, not per step


def _dispatchers(module_name):
    module = importlib.import_module(module_name)
    for name, obj in vars(module).items():
        if isinstance(obj, CPUDispatcher) and obj.py_func.__module__ == module_name:
            yield f"{module_name}.{name}", obj


@pytest.mark.parametrize("module_name", HOT_MODULES)
def test_every_compiled_function_of_the_hot_modules_is_hot(module_name):
    found = list(_dispatchers(module_name))
    assert found, f"{module_name} defines no compiled function: update HOT_MODULES"
    for qualname, dispatcher in found:
        if qualname in ALLOCATING:
            continue
        assert dispatcher.targetoptions.get("_nrt") is False, f"{qualname} is compiled with reference counting"
        assert isinstance(dispatcher._cache, FunctionCache), f"{qualname} is not cached on disk"


_REC = np.dtype([("v", "f8", (4,)), ("x", "f8")])


def _kernel_like(P, tup, q):
    """The kernel's patterns: a record's array field, a row of a 2-D array, a slice, a tuple of arrays unpacked,
    and branches between their uses (where numba's pruning of reference counts gives up)."""
    s = P[0]
    gains, state = tup
    total = 0.0
    for k in range(8):
        row = gains[k % 2]
        quat = q[3:7]
        if k % 3 == 0:
            total += row[0] * quat[0] + s.v[k % 4]
        elif k % 3 == 1:
            state[0] += row[1] * quat[1]
        else:
            s.x += quat[2] + state[0]
    return total


def _nrt_calls(options):
    fn = numba.njit(**{k: v for k, v in options.items() if k != "cache"})(_kernel_like)
    P = np.zeros(1, _REC)
    args = (P, (np.ones((2, 3)), np.zeros(2)), np.arange(11.0))
    fn(*args)
    ir = fn.inspect_llvm(fn.signatures[0])
    return len(re.findall(r"call void @NRT_(?:incref|decref)", ir)), fn(*args)


def test_hot_options_emit_no_reference_counting_for_the_kernel_patterns():
    with_nrt, value_nrt = _nrt_calls({})
    without, value = _nrt_calls(HOT_OPTIONS)
    assert with_nrt > 0, "numba now prunes these itself: the _nrt flag may no longer be needed (see racemj.jit)"
    assert without == 0
    assert value == value_nrt  # same arithmetic, bit for bit


def test_a_hot_function_that_allocates_does_not_compile():
    options = {k: v for k, v in HOT_OPTIONS.items() if k != "cache"}

    @numba.njit(**options)
    def allocates(n):
        return np.zeros(n).sum()

    with pytest.raises(numba.core.errors.TypingError):
        allocates(3)
