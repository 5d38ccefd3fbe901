"""Ctrl-C that no library can swallow: :func:`deferred_interrupt` holds SIGINT over a block and raises it after.

For imports of libraries that catch ``BaseException`` around their own optional imports (trimesh does, for scipy,
networkx, PIL and its own subpackages): a Ctrl-C landing there is silently dropped, so the command runs on as if
it had never come, or leaves half-initialised extension modules whose next import fails with a traceback
(scipy's HiGHS: ``generic_type: type "ObjSense" is already registered!``). Held, it costs the import's time.
"""

from __future__ import annotations

import contextlib
import signal
import threading
from collections.abc import Iterator


@contextlib.contextmanager
def deferred_interrupt() -> Iterator[None]:
    """Hold SIGINT during the block; one that came meanwhile goes to the previous handler after it.

    Only in the main thread and where SIGINT has a Python handler (a pool worker ignores it: left alone)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = signal.getsignal(signal.SIGINT)
    if not callable(previous):
        yield
        return
    held = []
    signal.signal(signal.SIGINT, lambda signum, frame: held.append(frame))
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)
    if held:
        previous(signal.SIGINT, held[0])  # Python's own raises KeyboardInterrupt here
