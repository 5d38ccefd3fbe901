"""``mj_step`` as an external C function that numba-compiled code calls directly.

The MuJoCo Python package ships ``libmujoco``; the address of its ``mj_step(const mjModel*, mjData*)``
is registered with LLVM under its own name, and numba code declares it as an external function.
Compiled code then calls it like any C function, and — unlike a ctypes pointer baked into the code —
the compiled loop can be cached on disk, because the symbol is resolved by name each time a
process loads it. Pointers (``MjModel._address``, ``MjData._address``) are passed as 64-bit
integers, which is what they are in the C ABI of every platform MuJoCo wheels support.
"""

from __future__ import annotations

import ctypes
import glob
import os

import llvmlite.binding as llvm
import mujoco
from numba import types


def _load_library() -> ctypes.CDLL:
    here = os.path.dirname(mujoco.__file__)
    for pattern in ("libmujoco.so*", "libmujoco*.dylib", "mujoco.dll"):
        found = sorted(glob.glob(os.path.join(here, pattern)))
        if found:
            return ctypes.CDLL(found[0])
    raise ImportError(f"cannot find the MuJoCo shared library next to {mujoco.__file__}")


_LIB = _load_library()
llvm.add_symbol("mj_step", ctypes.cast(_LIB.mj_step, ctypes.c_void_p).value)
mj_step_c = types.ExternalFunction("mj_step", types.void(types.uint64, types.uint64))
"""``mj_step(m, d)`` callable from numba with ``model._address`` and ``data._address``."""
