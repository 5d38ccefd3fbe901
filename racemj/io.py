"""The one atomic writer: every output of racemj goes through here.

A file is written to a temporary name in its target folder (``.<name>.<random>.tmp<suffix>``,
so a writer that picks its format from the suffix still sees ``.mp4``/``.png``) and renamed
over the target only when it is complete; an exception, Ctrl-C or a full disk removes the
temporary file and leaves the previous file (if any) untouched. A writer holds an ``flock`` on its
temporary while it writes, so the temporary of a writer killed by SIGKILL (the lock dies with it) is told from
one being written now, and removed by the next command that writes there (:func:`remove_stale_tmp`).

Folders are created with :func:`make_dirs`, which remembers the folders it created; the CLI
calls :func:`remove_created_dirs` when a command fails or is interrupted, so a failed command
leaves no empty folders behind (folders that received a finished file stay).

Write failures of the machine (full disk, read-only file system, a file where a folder
should be) become a :class:`~racemj.errors.RacemjError` naming the path and what to do.

Every command checks all its output locations (output folder, ``--save`` file, cache folder) with
:func:`preflight` before its work starts, so a bad one costs one line and no work.

A run folder holds one run's outputs (:func:`begin_run`): a run that writes into a folder first removes the
files the previous racemj run listed in the folder's manifest (:data:`RUN_MANIFEST`), and every file this run
writes there is listed before it appears. Files racemj did not write are never touched. The folder is locked
for the command, so a second command that would write into it at the same time is refused in one line.
"""

from __future__ import annotations

import contextlib
import errno
import json
import os
import re
import tempfile
from collections.abc import Callable, Iterator
from pathlib import Path

from .errors import RacemjError

try:
    import fcntl
except ImportError:  # pragma: no cover - not on Windows: no locks, temporaries are removed as before
    fcntl = None

_CREATED: list[Path] = []
"""Folders created by :func:`make_dirs` in this process, oldest first."""

TMP_MARK = ".tmp"
_TMP_NAME = re.compile(r"\..+\.[a-z0-9_]{8}\.tmp(\.[^.]+)?")
"""A temporary's name as :func:`atomic_path` and :func:`probe_dir` make it (``.<name>.<8 random>.tmp<suffix>``):
only those are ever removed as stale, never a user's own ``notes.tmp``."""
RUN_MANIFEST = ".racemj-run.json"
"""The file in a run folder that lists (relative paths) what the last racemj run wrote there."""


def _os_error(path: Path, exc: OSError, flag: str | None = None) -> RacemjError:
    what = f"{flag} = {str(path)!r}" if flag else str(path)
    # the C library's text for a known errno: a library's own wording (pyarrow: "Error writing bytes to file.
    # Detail: [errno 27] File too large") says the same at three times the length
    reason = os.strerror(exc.errno) if isinstance(exc.errno, int) and exc.errno > 0 else (exc.strerror or str(exc))
    hint = {errno.ENOSPC: "free some disk space or write elsewhere",
            errno.EFBIG: "over the file-size limit (ulimit -f) or the file system's: write elsewhere",
            errno.EDQUOT: "over your disk quota: free some space or write elsewhere",
            errno.EROFS: "a read-only file system: write elsewhere",
            errno.EACCES: "no permission: write elsewhere",
            errno.EPERM: "no permission: write elsewhere",
            errno.ENOTDIR: "a file is in the way of that folder",
            errno.EISDIR: "that is a folder: name a file",
            errno.EEXIST: "a file is in the way of that folder"}.get(exc.errno, "choose another path")
    return RacemjError(f"{what}: cannot write there ({reason}; {hint})")


def make_dirs(path: str | Path, flag: str | None = None) -> Path:
    """Create folder ``path`` and its missing parents, remembering which ones this call created."""
    path = Path(path)
    missing = []
    p = path
    while not p.exists() and p != p.parent:
        missing.append(p)
        p = p.parent
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise _os_error(path, exc, flag) from None
    _CREATED.extend(reversed(missing))
    return path


def remove_created_dirs() -> None:
    """Remove the folders :func:`make_dirs` created that are still empty (newest first)."""
    for p in reversed(_CREATED):
        with contextlib.suppress(OSError):
            p.rmdir()  # only succeeds when empty
    _CREATED.clear()


def forget_created_dirs() -> None:
    """Keep the folders created so far (a command finished)."""
    _CREATED.clear()


def check_output_file(path: str | Path, flag: str, suffixes: tuple[str, ...] | None = None) -> Path:
    """Check, before any long work, that ``path`` can be written: suffix, folder, permission.

    The folder is created (and remembered for clean-up) and a probe file is written and removed,
    so a read-only or full file system, or a file where a folder should be, fails here. Temporaries of
    ``path`` that a killed writer left are removed (:func:`remove_stale_tmp`).
    """
    path = Path(path)
    if suffixes and path.suffix.lower() not in suffixes:
        raise RacemjError(f"{flag} = {str(path)!r}: a file ending in {' or '.join(suffixes)}")
    if path.is_dir():
        raise RacemjError(f"{flag} = {str(path)!r}: is a folder; name a file")
    folder = probe_dir(path.parent if str(path.parent) else Path("."), flag, shown=path)
    remove_stale_tmp(folder, of=path.name)
    return path


def preflight(dirs=(), files=()) -> None:
    """Check every output location of a command before its work starts (one line, exit 2, no work lost).

    Args:
        dirs: ``(folder, flag)`` pairs: output folders and cache folders, each created and probed
            (:func:`probe_dir`).
        files: ``(path, flag, suffixes)`` triples: output files (:func:`check_output_file`; ``suffixes`` may be
            None).
    """
    for path, flag, suffixes in files:
        check_output_file(path, flag, suffixes)
    for folder, flag in dirs:
        probe_dir(folder, flag)


def probe_dir(folder: str | Path, flag: str, shown: str | Path | None = None) -> Path:
    """Create ``folder`` (remembered) and check that a file can be written into it."""
    folder = Path(folder)
    shown = Path(shown) if shown is not None else folder
    if folder.exists() and not folder.is_dir():
        raise RacemjError(f"{flag} = {str(shown)!r}: cannot write there ({folder} is a file, not a folder)")
    make_dirs(folder, flag)
    try:
        fd, tmp = tempfile.mkstemp(dir=folder, prefix=".racemj-probe.", suffix=TMP_MARK)
        os.close(fd)
        os.unlink(tmp)
    except OSError as exc:
        raise _os_error(shown, exc, flag) from None
    return folder


@contextlib.contextmanager
def atomic_path(path: str | Path, flag: str | None = None) -> Iterator[Path]:
    """Yield a temporary path beside ``path``; on success rename it to ``path``, else delete it.

    The temporary name keeps ``path``'s suffix, so format-by-extension writers work unchanged.
    """
    path = Path(path)
    folder = path.parent if str(path.parent) else Path(".")
    make_dirs(folder, flag)
    try:
        fd, tmp_name = tempfile.mkstemp(dir=folder, prefix=f".{path.name}.", suffix=TMP_MARK + path.suffix)
    except OSError as exc:
        raise _os_error(path, exc, flag) from None
    # held while the file is written: the lock dies with this process, even by SIGKILL, which is how a later
    # command tells a killed writer's temporary (removed) from one being written now (left alone)
    _try_lock(fd)
    tmp = Path(tmp_name)
    try:
        try:
            yield tmp
            os.chmod(tmp, 0o644)  # mkstemp makes it private; outputs are ordinary files
            _record_output(path)  # listed before it appears: a kill between the two leaves nothing unlisted
            os.replace(tmp, path)
        except OSError as exc:
            tmp.unlink(missing_ok=True)
            raise _os_error(path, exc, flag) from None
        except BaseException:
            tmp.unlink(missing_ok=True)
            raise
    finally:
        os.close(fd)  # after the rename or the removal


def write_with(path: str | Path, write: Callable[[Path], None], flag: str | None = None) -> Path:
    """``write(tmp)`` fills a temporary file, which then replaces ``path`` atomically."""
    with atomic_path(path, flag) as tmp:
        write(tmp)
    return Path(path)


def write_bytes(path: str | Path, data: bytes, flag: str | None = None) -> Path:
    """Write ``data`` to ``path`` atomically."""
    return write_with(path, lambda tmp: tmp.write_bytes(data), flag)


def write_text(path: str | Path, text: str, flag: str | None = None) -> Path:
    """Write ``text`` (UTF-8) to ``path`` atomically."""
    return write_bytes(path, text.encode(), flag)


def write_json(path: str | Path, obj, flag: str | None = None) -> Path:
    """Write ``obj`` as indented JSON (with a final newline) atomically."""
    return write_text(path, json.dumps(obj, indent=2) + "\n", flag)


def save_figure(fig, path: str | Path, flag: str | None = None, **savefig_kw) -> Path:
    """Save a matplotlib figure as PNG atomically (``savefig_kw`` go to ``Figure.savefig``)."""
    savefig_kw.setdefault("format", "png")
    return write_with(path, lambda tmp: fig.savefig(tmp, **savefig_kw), flag)


def write_parquet(path: str | Path, table, flag: str | None = None) -> Path:
    """Write a pyarrow table as Parquet atomically."""
    import pyarrow.parquet as pq

    return write_with(path, lambda tmp: pq.write_table(table, tmp), flag)


# ---- run folders: one run's outputs ------------------------------------------------------------------------------

class _RunFolder:
    def __init__(self, folder: Path, keep: tuple[str, ...], lock: int | None) -> None:
        self.folder, self.keep, self.lock = folder, keep, lock
        self.files: list[str] = []


_RUNS: list[_RunFolder] = []
"""Run folders of the command now running (:func:`begin_run`)."""


def _listed(folder: Path) -> list[str]:
    """The relative paths the manifest of ``folder`` lists (only plain relative paths inside it)."""
    try:
        data = json.loads((folder / RUN_MANIFEST).read_text())
    except (OSError, ValueError):
        return []
    files = data.get("files") if isinstance(data, dict) else None
    if not isinstance(files, list):
        return []
    out = []
    for rel in files:
        if isinstance(rel, str) and rel and not Path(rel).is_absolute() and ".." not in Path(rel).parts:
            out.append(rel)
    return out


def begin_run(folder: str | Path, flag: str, keep: tuple[str, ...] = ()) -> Path:
    """Make ``folder`` (created, probed) hold this run's outputs alone.

    The files a previous racemj run listed in the folder's :data:`RUN_MANIFEST` are removed (and the
    subfolders they leave empty); from now on every file this process writes into the folder (through
    :func:`atomic_path`) is listed there, before it appears. Files not listed — the user's own, or a
    resumable store named in ``keep`` (top-level names, e.g. ``("candidates",)``) — are left alone.

    The folder is locked for the command (:func:`end_runs` unlocks it): a second racemj command that begins a
    run in it meanwhile is refused in one line, instead of the two mixing (and removing) each other's files.
    Under the lock, the temporaries a killed run left anywhere in the folder (but in ``keep``) are removed.
    """
    folder = probe_dir(folder, flag)
    root = folder.resolve()
    lock = None if any(run.folder == root for run in _RUNS) else _lock_run_folder(folder, flag)
    remove_stale_tmp(folder, recursive=True, skip=tuple(keep))
    dirs = set()
    for rel in _listed(folder):
        target = folder / rel
        with contextlib.suppress(OSError):
            if target.parent.resolve().is_relative_to(root) and (target.is_file() or target.is_symlink()):
                target.unlink()
                dirs.update(p for p in Path(rel).parents if str(p) != ".")
    for d in sorted(dirs, key=lambda p: len(p.parts), reverse=True):
        with contextlib.suppress(OSError):
            (folder / d).rmdir()  # only when empty: the user's files in it stay
    (folder / RUN_MANIFEST).unlink(missing_ok=True)
    _RUNS.append(_RunFolder(root, tuple(keep), lock))
    return folder


def _lock_run_folder(folder: Path, flag: str) -> int | None:
    """An exclusive ``flock`` on the folder itself (no lock file left behind), or None where the file system has
    no such locks; refuses, in one line, a folder another live racemj command holds."""
    if fcntl is None:
        return None
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:
        return None
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        os.close(fd)
        busy = {folder, *folder.parents}  # the other command writes there: not ours to remove when we fail
        _CREATED[:] = [p for p in _CREATED if p not in busy]
        raise RacemjError(f"{flag} = {str(folder)!r}: another racemj command is writing into this folder now; "
                          "wait for it to end or choose another folder") from None
    except OSError:  # e.g. a network file system without flock: go on unlocked, as before
        os.close(fd)
        return None
    return fd


def end_runs() -> None:
    """Stop listing outputs and unlock the run folders (the command has ended)."""
    for run in _RUNS:
        if run.lock is not None:
            with contextlib.suppress(OSError):
                os.close(run.lock)  # closing the descriptor releases the lock
    _RUNS.clear()


def _record_output(path: Path) -> None:
    if not _RUNS:
        return
    p = path.parent.resolve() / path.name
    for run in _RUNS:
        if not p.is_relative_to(run.folder):
            continue
        rel = p.relative_to(run.folder)
        if rel.name == RUN_MANIFEST or rel.parts[0] in run.keep or str(rel) in run.files:
            continue
        run.files.append(str(rel))
        from . import __version__

        data = json.dumps({"racemj": __version__, "files": run.files}, indent=1) + "\n"
        write_text(run.folder / RUN_MANIFEST, data)


def _try_lock(fd: int) -> bool:
    """Take ``fd``'s exclusive ``flock`` without waiting; False when another open file holds it (or no locks)."""
    if fcntl is None:
        return False
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        return False
    return True


def _is_stale(tmp: Path) -> bool:
    """True when no live writer holds temporary ``tmp`` (:func:`atomic_path` locks it while writing)."""
    if fcntl is None:
        return True  # no locks to tell by: as before, every temporary counts as left behind
    try:
        fd = os.open(tmp, os.O_RDONLY | os.O_NOFOLLOW)
    except OSError:
        return False
    try:
        return _try_lock(fd)
    finally:
        os.close(fd)


def remove_stale_tmp(folder: str | Path, *, of: str | None = None, recursive: bool = False,
                     skip: tuple[str, ...] = ()) -> None:
    """Delete the temporary files (``.<name>.<random>.tmp<suffix>``) that killed processes left in ``folder``.

    A temporary whose writer is still running (it holds its lock) stays, so this is safe while another command
    writes there. ``of``: only temporaries of the file named so; ``recursive``: also in subfolders, but not in the
    top-level ones named in ``skip`` (a store that cleans itself).
    """
    folder = Path(folder)
    if not folder.is_dir():
        return
    for base, dirs, names in os.walk(folder):  # does not follow links to folders
        if not recursive:
            dirs.clear()
        elif Path(base) == folder:
            dirs[:] = [d for d in dirs if d not in skip]
        for name in names:
            if not _TMP_NAME.fullmatch(name) or (of is not None and not name.startswith(f".{of}.")):
                continue
            tmp = Path(base, name)
            if not tmp.is_symlink() and _is_stale(tmp):
                with contextlib.suppress(OSError):
                    tmp.unlink()
