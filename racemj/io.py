"""The one atomic writer: every output of racemj goes through here.

A file is written to a temporary name in its target folder (``.<name>.<random>.tmp<suffix>``,
so a writer that picks its format from the suffix still sees ``.mp4``/``.png``) and renamed
over the target only when it is complete; an exception, Ctrl-C or a full disk removes the
temporary file and leaves the previous file (if any) untouched.

Folders are created with :func:`make_dirs`, which remembers the folders it created; the CLI
calls :func:`remove_created_dirs` when a command fails or is interrupted, so a failed command
leaves no empty folders behind (folders that received a finished file stay).

Write failures of the machine (full disk, read-only file system, a file where a folder
should be) become a :class:`~racemj.errors.RacemjError` naming the path and what to do.
"""

from __future__ import annotations

import contextlib
import errno
import json
import os
import tempfile
from collections.abc import Callable, Iterator
from pathlib import Path

from .errors import RacemjError

_CREATED: list[Path] = []
"""Folders created by :func:`make_dirs` in this process, oldest first."""

TMP_MARK = ".tmp"


def _os_error(path: Path, exc: OSError, flag: str | None = None) -> RacemjError:
    what = f"{flag} = {str(path)!r}" if flag else str(path)
    reason = exc.strerror or str(exc)
    hint = {errno.ENOSPC: "free some disk space or write elsewhere",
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
    so a read-only or full file system, or a file where a folder should be, fails here.
    """
    path = Path(path)
    if suffixes and path.suffix.lower() not in suffixes:
        raise RacemjError(f"{flag} = {str(path)!r}: a file ending in {' or '.join(suffixes)}")
    if path.is_dir():
        raise RacemjError(f"{flag} = {str(path)!r}: is a folder; name a file")
    probe_dir(path.parent if str(path.parent) else Path("."), flag, shown=path)
    return path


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
        os.close(fd)
    except OSError as exc:
        raise _os_error(path, exc, flag) from None
    tmp = Path(tmp_name)
    try:
        yield tmp
        os.chmod(tmp, 0o644)  # mkstemp makes it private; outputs are ordinary files
        os.replace(tmp, path)
    except OSError as exc:
        tmp.unlink(missing_ok=True)
        raise _os_error(path, exc, flag) from None
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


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


def remove_stale_tmp(folder: str | Path) -> None:
    """Delete temporary files (``.*.tmp*``) a killed process left in ``folder``."""
    folder = Path(folder)
    if folder.is_dir():
        for tmp in folder.glob(f".*{TMP_MARK}*"):
            with contextlib.suppress(OSError):
                tmp.unlink()
