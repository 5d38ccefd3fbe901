"""One way to run independent jobs in parallel, for sweeps and the optimiser alike.

:class:`Backend` runs ``fn(item)`` for every item and hands each outcome to the caller's ``done(item,
outcome)`` as it arrives (completion order), in the driver process, so the caller alone writes its store.
Three ways, one behaviour:

* ``local`` with ``jobs == 1`` — in this process;
* ``local`` — a pool of ``jobs`` worker processes, each a fresh interpreter (no fork after numba/tqdm threads)
  started as needed and kept until :meth:`Backend.close`, each flying many jobs;
* ``ray`` — Ray tasks of 1 CPU on ``ray.init(address=...)``; without an address (nor ``RAY_ADDRESS``) a
  local Ray instance of ``jobs`` CPUs. A Ray the caller initialised is used and left running.

A worker that dies under a job (killed, segfault, out of memory; Ray's ``WorkerCrashedError``, a lost
node) has the job started once more; if it dies again the job is handed to ``done`` as a
:class:`JobFailed` with the reason, and the run goes on. A job that raises is a :class:`JobFailed` at once
(the same input would raise again). Ctrl-C (``KeyboardInterrupt``) in the driver — or any error out of
``done`` — stops every worker (processes terminated, Ray tasks cancelled with force) before it goes on up:
what ``done`` stored stays, the jobs in flight are lost, and a rerun of the caller does only those.

Workers ignore SIGINT (:func:`worker_init`): a Ctrl-C at the terminal reaches the whole process group, and
it is the driver's to handle. Workers die with their driver, even one killed by SIGKILL: on Linux each asks the
kernel for SIGKILL when its parent dies (``prctl(PR_SET_PDEATHSIG)``), and everywhere a watchdog thread exits
the worker once its parent is gone. A worker whose driver has gone (its pipe closed) exits quietly, never with
a traceback. A pool worker is a plain ``subprocess`` with one socket to the driver — not a ``multiprocessing``
process, whose start would also leave a ``resource_tracker`` process behind a killed driver. Callers pass
module-level functions (picklable by reference) and picklable items. This module imports nothing but
:mod:`racemj.errors`: it sits below every layer, so ``batch`` and ``optimize`` both use it without a circle, and
a worker starts in well under a second before its first job imports what it needs.
"""

from __future__ import annotations

import numbers
import os
import pickle
import signal
import subprocess
import sys
import threading
import time
from collections import deque
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Any, Callable, Iterable

from .errors import RacemjError

KINDS = ("local", "ray")
STOP_TIMEOUT_S = 5.0  # how long a stopping worker may take before it is killed, s
WATCHDOG_S = 0.5  # how often a worker looks whether its driver is still there, s
WORKER_MARK = "racemj-worker"  # in every pool worker's command line (so a census can find them)
RAY_MISSING = "--backend ray needs Ray: pip install -c constraints.txt -e '.[cluster]'"


@dataclass(frozen=True)
class BackendOptions:
    """Where jobs run.

    Attributes:
        kind: ``local`` (this process or a process pool) or ``ray``.
        jobs: parallel workers, ≥ 1 (``ray``: the CPUs of a local Ray instance; a cluster brings its own).
        address: Ray cluster address (``ray`` only), e.g. ``ray://head:10001`` or ``auto``; None: ``RAY_ADDRESS``
            if set, else a local Ray instance.
        retries: times a job whose worker died is started again before it is failed, ≥ 0.
    """

    kind: str = "local"
    jobs: int = 1
    address: str | None = None
    retries: int = 1

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise RacemjError(f"--backend = {self.kind!r}: one of {', '.join(KINDS)}")
        for name, flag, low in (("jobs", "--jobs", 1), ("retries", "retries", 0)):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, numbers.Integral) or value < low:
                raise RacemjError(f"{flag} = {value!r}: an integer ≥ {low}")
            object.__setattr__(self, name, int(value))  # a numpy integer becomes a plain one
        if self.kind == "ray":
            import importlib.util

            if importlib.util.find_spec("ray") is None:  # said before any work, not at the first job
                raise RacemjError(RAY_MISSING)


@dataclass(frozen=True)
class JobFailed:
    """The outcome of a job that gave no result.

    Attributes:
        reason: one line, e.g. ``ValueError: …`` or ``worker died on each of its 2 attempts (last: killed by
            SIGKILL)``.
        attempts: how many times the job was started.
        worker_died: True when its worker died (rather than the job raising).
    """

    reason: str
    attempts: int
    worker_died: bool = False


def worker_init() -> None:
    """Make this process ignore Ctrl-C (SIGINT): the driver handles it and stops the workers itself."""
    if threading.current_thread() is not threading.main_thread():
        return  # signal dispositions can only be set from the main thread
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    if hasattr(signal, "pthread_sigmask"):
        signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})  # blocked by the driver while it started us


def _describe(exc: BaseException) -> str:
    return f"{type(exc).__name__}: {exc}"


def _attempt(fn: Callable, item: Any) -> tuple[str, Any]:
    """``("ok", fn(item))`` or ``("raised", reason)``; anything else (a dead worker) is the caller's to see."""
    try:
        return "ok", fn(item)
    except Exception as exc:  # the job's own failure; a KeyboardInterrupt goes on up
        return "raised", _describe(exc)


def _ray_attempt(fn: Callable, item: Any) -> tuple[str, Any]:
    worker_init()
    return _attempt(fn, item)


class Backend:
    """Runs ``fn`` over items on a :class:`BackendOptions` backend; see the module docstring.

    Use as a context manager (or call :meth:`close`) so the pool or the Ray instance it started is stopped.
    """

    def __init__(self, kind: str = "local", jobs: int = 1, address: str | None = None, *, retries: int = 1) -> None:
        self.options = BackendOptions(kind, jobs, address or None, retries)
        self._executor: _Pool | _RayTasks | None = None

    @property
    def in_process(self) -> bool:
        return self.options.kind == "local" and self.options.jobs == 1

    def run(self, fn: Callable[[Any], Any], items: Iterable, done: Callable[[Any, Any], None]) -> None:
        """Run ``fn(item)`` for each item; ``done(item, result_or_JobFailed)`` as each finishes.

        Raises:
            KeyboardInterrupt: after stopping every worker (finished jobs have been through ``done``).
            RacemjError: Ray not installed, or its cluster not reachable.
        """
        items = list(items)
        if not items:
            return
        if self.in_process:
            for item in items:
                kind, value = _attempt(fn, item)
                done(item, value if kind == "ok" else JobFailed(value, 1))
            return
        if self._executor is None:
            self._executor = _RayTasks(self.options) if self.options.kind == "ray" else _Pool(self.options.jobs)
        ex = self._executor
        attempts = [0] * len(items)
        queue = deque(range(len(items)))
        try:
            while queue or ex.busy():
                while queue and ex.has_room():
                    i = queue.popleft()
                    attempts[i] += 1
                    ex.submit(i, fn, items[i])
                for i, kind, value in ex.wait():
                    if kind == "ok":
                        done(items[i], value)
                    elif kind == "died" and attempts[i] <= self.options.retries:
                        queue.append(i)  # a dead worker may be the machine's fault, not the job's: once more
                    elif kind == "died":
                        done(items[i], JobFailed(f"worker died on each of its {attempts[i]} attempts (last: {value})",
                                                 attempts[i], worker_died=True))
                    else:
                        done(items[i], JobFailed(value, attempts[i]))
        except BaseException:  # Ctrl-C, or the caller's done() failed: no worker may outlive the run
            self._executor = None
            try:
                ex.abort()
            except Exception:  # noqa: BLE001 - stopping is best effort; the interrupt is what goes on up
                pass
            raise

    def close(self) -> None:
        """Stop the workers (and a Ray instance this backend started)."""
        if self._executor is not None:
            self._executor.close()
            self._executor = None

    def __enter__(self) -> Backend:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


# ---- the local process pool ----------------------------------------------------------------------------------------

def _worker_main(conn) -> None:
    """A pool worker: say it is ready, then read ``(fn, item)`` and send back :func:`_attempt`'s pair, until told
    to stop (None or EOF). A pipe that breaks under it (the driver is gone or stopping) ends it quietly."""
    worker_init()
    try:
        conn.send(("ready", os.getpid()))
        while True:
            data = conn.recv_bytes()
            try:
                msg = pickle.loads(data)
            except Exception as exc:  # e.g. fn not importable here: the job's failure, not the worker's
                conn.send(("raised", f"cannot load the job in the worker: {_describe(exc)}"))
                continue
            if msg is None:
                return
            out = _attempt(*msg)
            try:
                conn.send(out)
            except (pickle.PicklingError, TypeError, AttributeError) as exc:  # nothing was sent: say why instead
                conn.send(("raised", f"cannot send the result back: {_describe(exc)}"))
    except (EOFError, OSError):  # the driver closed the pipe (gone, or stopping the pool): nothing to report
        return


def _die_with_parent(parent: int, pdeathsig: bool) -> None:
    """Make this worker end when process ``parent`` (the driver that started it) does, however it ends.

    ``pdeathsig``: also ask Linux for SIGKILL at the parent's death — only for a worker started from the driver's
    main thread, since the kernel sends it when the starting *thread* ends."""
    if pdeathsig and sys.platform.startswith("linux"):
        import ctypes

        try:
            libc = ctypes.CDLL(None, use_errno=True)
            PR_SET_PDEATHSIG = 1
            libc.prctl(PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
        except (OSError, AttributeError):  # no prctl: the watchdog below still ends it
            pass
    if os.getppid() != parent:  # the driver died before the request above took hold
        os._exit(0)

    def watch() -> None:  # where there is no parent-death signal (and as a second guard where there is)
        while os.getppid() == parent:
            time.sleep(WATCHDOG_S)
        os._exit(0)

    threading.Thread(target=watch, name="racemj-watchdog", daemon=True).start()


def worker_entry(fd: int, parent: int, pdeathsig: bool = True) -> None:
    """The start of a pool worker process (``python -c … racemj-worker FD PARENT PATH MAIN``): tie its life to the
    driver's, then serve jobs on the socket ``fd``."""
    from multiprocessing.connection import Connection

    _die_with_parent(parent, pdeathsig)
    _worker_main(Connection(fd))


# the worker's command: the driver's import path first (as multiprocessing's spawn does), then the entry
_WORKER_CODE = ("import sys, json; sys.path[:] = json.loads(sys.argv[4]); from racemj.backends import worker_entry; "
                "worker_entry(int(sys.argv[2]), int(sys.argv[3]), sys.argv[5] == '1')")


class _Process:
    """A pool worker process (a :class:`subprocess.Popen`) with the few calls the pool uses."""

    def __init__(self, popen: subprocess.Popen) -> None:
        self.popen = popen
        self.pid = popen.pid

    def is_alive(self) -> bool:
        return self.popen.poll() is None

    @property
    def exitcode(self) -> int | None:
        return self.popen.poll()  # negative: killed by that signal, as multiprocessing reports it

    def join(self, timeout: float | None = None) -> None:
        try:
            self.popen.wait(timeout)
        except subprocess.TimeoutExpired:
            pass

    def terminate(self) -> None:
        if self.is_alive():
            self.popen.terminate()

    def kill(self) -> None:
        if self.is_alive():
            self.popen.kill()


def _start_worker() -> tuple[_Process, Any]:
    """A new pool worker and the driver's end of its socket."""
    import json
    from multiprocessing import Pipe

    here, there = Pipe()  # a socket pair: no semaphore, no resource tracker
    main = threading.current_thread() is threading.main_thread()
    argv = [sys.executable, "-c", _WORKER_CODE, WORKER_MARK, str(there.fileno()), str(os.getpid()),
            json.dumps(sys.path), "1" if main else "0"]
    try:
        with _sigint_blocked():
            popen = subprocess.Popen(argv, stdin=subprocess.DEVNULL, pass_fds=(there.fileno(),))
    finally:
        there.close()
    return _Process(popen), here


@contextmanager
def _sigint_blocked():
    # A child inherits the signal mask across exec: with SIGINT blocked it cannot die of a Ctrl-C (and print
    # a traceback) while it imports, before worker_init; the driver gets a pending Ctrl-C when it unblocks.
    if not hasattr(signal, "pthread_sigmask"):
        yield
        return
    old = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, old)


def _exit_detail(code: int | None) -> str:
    if code is not None and code < 0:
        try:
            return f"killed by {signal.Signals(-code).name}"
        except ValueError:
            return f"killed by signal {-code}"
    return f"exit code {code}"


class _Worker:
    def __init__(self, process, conn) -> None:
        self.process, self.conn = process, conn
        self.task: int | None = None  # the item index it is running
        self.ready = False  # it has started up (so a death from now on is a job's, not the set-up's)


class _Pool:
    """``size`` spawned processes, each with its own pipe, so a dead worker names the job it was running."""

    def __init__(self, size: int) -> None:
        self.size = size
        self.workers: list[_Worker] = []

    def busy(self) -> bool:
        return any(w.task is not None for w in self.workers)

    def has_room(self) -> bool:
        return sum(w.task is not None for w in self.workers) < self.size

    def _idle_worker(self) -> _Worker:
        for w in list(self.workers):
            if w.task is None:
                if w.process.is_alive():
                    return w
                self._drop(w)
        process, here = _start_worker()
        w = _Worker(process, here)
        self.workers.append(w)
        return w

    def submit(self, i: int, fn: Callable, item: Any) -> None:
        w = self._idle_worker()
        w.task = i
        try:
            w.conn.send((fn, item))
        except (BrokenPipeError, ConnectionResetError):  # it died just now: wait() reports it
            pass

    def wait(self) -> list[tuple[int, str, Any]]:
        from multiprocessing.connection import wait

        busy = [w for w in self.workers if w.task is not None]
        ready = set(wait([w.conn for w in busy]))  # a dead worker's socket reads as EOF: readable
        out = []
        for w in busy:
            if w.conn not in ready:
                continue
            i, got = w.task, self._read(w)
            if got is None:
                continue
            if got[0] != "died":
                w.task = None
                out.append((i, *got))
                continue
            w.process.join(STOP_TIMEOUT_S)
            detail = _exit_detail(w.process.exitcode)
            self._drop(w)
            if not w.ready:  # e.g. the package is not importable there: every job would fail the same way
                raise RacemjError(f"a worker process failed to start ({detail}); its error is printed above")
            out.append((i, "died", detail))
        return out

    @staticmethod
    def _read(w: _Worker) -> tuple[str, Any] | None:
        """The worker's result pair, ``("died", None)``, or None when it only said that it is ready."""
        try:
            while w.conn.poll():
                kind, value = w.conn.recv()
                if kind != "ready":
                    return kind, value
                w.ready = True
        except (EOFError, OSError):  # the pipe closed under it
            return "died", None
        except Exception as exc:  # noqa: BLE001 - a result that does not unpickle here
            return "raised", f"cannot read the result: {_describe(exc)}"
        return None if w.process.is_alive() else ("died", None)

    def _drop(self, w: _Worker) -> None:
        if w.process.is_alive():
            w.process.kill()
        w.process.join()
        w.conn.close()
        self.workers.remove(w)

    def abort(self) -> None:
        """Terminate every worker now (they never write, so nothing is left half-done) and reap them."""
        for w in self.workers:
            w.process.terminate()
        for w in list(self.workers):
            w.process.join(STOP_TIMEOUT_S)
            self._drop(w)

    def close(self) -> None:
        """Let idle workers exit on their own; terminate the rest."""
        for w in self.workers:
            if w.task is None:
                try:
                    w.conn.send(None)
                except OSError:
                    pass
            else:
                w.process.terminate()
        for w in list(self.workers):
            w.process.join(STOP_TIMEOUT_S)
            self._drop(w)


# ---- Ray -----------------------------------------------------------------------------------------------------------

class _RayTasks:
    """Every job a Ray task (1 CPU, no Ray-side retries: the retry is :class:`Backend`'s, as for the pool)."""

    def __init__(self, options: BackendOptions) -> None:
        try:
            import ray
        except ImportError:
            raise RacemjError(RAY_MISSING) from None
        self.ray = ray
        self.started = not ray.is_initialized()
        if self.started:
            address = options.address or os.environ.get("RAY_ADDRESS") or None
            kwargs: dict = {"address": address, "include_dashboard": False, "log_to_driver": False}
            if not address:
                # a local Ray instance: this machine's loopback only; a cluster brings its own CPUs
                kwargs.update(num_cpus=options.jobs, _node_ip_address="127.0.0.1")
            os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")  # racemj reports nothing anywhere
            try:
                ray.init(**kwargs)
            except (ConnectionError, ValueError, RuntimeError) as exc:
                first = (str(exc).strip().splitlines() or [type(exc).__name__])[0]
                raise RacemjError(f"--address = {address!r}: cannot start or reach Ray ({first})") from None
        self.task = ray.remote(num_cpus=1, max_retries=0)(_ray_attempt)
        self.refs: dict = {}  # object ref → item index

    def busy(self) -> bool:
        return bool(self.refs)

    def has_room(self) -> bool:
        return True  # Ray queues the tasks itself

    def submit(self, i: int, fn: Callable, item: Any) -> None:
        self.refs[self.task.remote(fn, item)] = i

    def wait(self) -> list[tuple[int, str, Any]]:
        ray = self.ray
        # a timeout so that a Ctrl-C is seen within a second even while Ray waits in C++
        ready, _ = ray.wait(list(self.refs), num_returns=1, timeout=1.0)
        out = []
        for ref in ready:
            i = self.refs.pop(ref)
            try:
                kind, value = ray.get(ref)
            except ray.exceptions.RayTaskError as exc:  # raised outside the job (e.g. unpickling it)
                cause = getattr(exc, "cause", None) or exc
                kind, value = "raised", _describe(cause).splitlines()[0]
            except ray.exceptions.RayError as exc:  # worker or node died, out of memory, object lost
                kind, value = "died", (_describe(exc).strip().splitlines() or [type(exc).__name__])[0]
            out.append((i, kind, value))
        return out

    def abort(self) -> None:
        for ref in self.refs:
            self.ray.cancel(ref, force=True)  # kills the worker processes running them
        self.refs.clear()
        self.close()

    def close(self) -> None:
        if self.started and self.ray.is_initialized():
            self.ray.shutdown()
        self.started = False


__all__ = ["Backend", "BackendOptions", "JobFailed", "KINDS", "WORKER_MARK", "worker_entry", "worker_init"]
