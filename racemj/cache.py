"""The one format of every per-user cache entry (designed gains, planned runs): provenance and checksums.

An entry is one or more payload files plus a provenance record written last, ``<stem>.entry.json``::

    {"format": 1, "kind": "gains", "stem": "F150_3IN-695ed25bb873a070",
     "inputs": "<sha256 of what it was made from>", "code": "design v2", "racemj": "0.1.0",
     "made_by": "first use", "files": {"F150_3IN-695ed25bb873a070.yaml": {"sha256": "…", "bytes": 1234}}}

``inputs`` is the digest of what the entry was made from (the caller's key data), ``code`` the version of the
code that made it (the maker's own version string: a new design or planner formulation invalidates its old
entries), ``files`` each payload file's SHA-256. :func:`read_entry` accepts an entry only if all of that matches
what the reader would make now; anything else — no record beside a payload, a record that does not parse,
other inputs, other code, a missing file, a checksum mismatch — is reported in one warning line on stderr
(``racemj: warning: FILE: corrupt cache entry (checksum mismatch); rebuilding``) and treated as a miss, so the
caller makes the entry again and overwrites it. An entry with no file at all is a silent miss.

The folder is :func:`cache_root` (``$RACEMJ_CACHE_DIR``, else ``$XDG_CACHE_HOME/racemj``, else
``~/.cache/racemj``), never inside the package. :func:`locked` serialises the making of one entry across
processes (``fcntl.flock`` on ``<stem>.lock``), so parallel workers that need the same entry make it once.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import os
import sys
from collections.abc import Iterator, Mapping
from pathlib import Path

FORMAT = 1
"""Version of the provenance record itself (bump when its fields change)."""
RECORD_SUFFIX = ".entry.json"
ENV = "RACEMJ_CACHE_DIR"


def cache_root() -> Path:
    """The per-user cache folder (see the module docstring); not created here."""
    env = os.environ.get(ENV)
    if env:
        return Path(env)
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "racemj"


def cache_flag() -> str:
    """How an error names the cache folder: the variable the user set, else what it is."""
    return ENV if os.environ.get(ENV) else "the per-user cache folder"


def digest(data: object) -> str:
    """SHA-256 (hex) of ``data``: bytes as they are, anything else as canonical JSON."""
    if not isinstance(data, bytes):
        data = json.dumps(data, sort_keys=True, default=repr).encode()
    return hashlib.sha256(data).hexdigest()


def record_path(folder: Path, stem: str) -> Path:
    return Path(folder) / f"{stem}{RECORD_SUFFIX}"


def unseal(folder: Path, stem: str) -> None:
    """Remove an entry's record before its payload is rewritten: the old record must not vouch for new files."""
    with contextlib.suppress(OSError):  # none there (or no folder yet): nothing vouches
        record_path(folder, stem).unlink()


def warn(path: Path, reason: str) -> None:
    """The one warning line of an entry that is not used."""
    print(f"racemj: warning: {path}: {reason}; rebuilding", file=sys.stderr, flush=True)


def _racemj_version() -> str:
    from . import __version__

    return __version__


def write_entry(folder: Path, stem: str, *, kind: str, inputs: object, code: str, files: Mapping[str, bytes],
                made_by: str = "") -> Path:
    """Write the payload ``files`` (name → bytes, names inside ``folder``) atomically, then their record
    (:func:`seal_entry`); returns the record's path."""
    from .io import write_bytes

    unseal(folder, stem)
    for name, data in files.items():
        write_bytes(Path(folder) / name, data)
    return seal_entry(folder, stem, kind=kind, inputs=inputs, code=code, payload=tuple(files), made_by=made_by)


def seal_entry(folder: Path, stem: str, *, kind: str, inputs: object, code: str, payload: tuple[str, ...],
               made_by: str = "") -> Path:
    """Write the record of an entry whose payload files are already in ``folder`` (written atomically, last).

    Args:
        folder: the entry's folder.
        stem: the entry's name, also the record's (``<stem>.entry.json``).
        kind: what the entry holds, e.g. ``gains`` or ``plan``.
        inputs: what it was made from (hashed with :func:`digest`; the reader passes the same data).
        code: the version of the code that made it.
        payload: the payload file names; each file's SHA-256 goes into the record.
        made_by: who wrote it, for people reading the record (``first use``, ``racemj design FILE --save``).
    """
    from .io import write_json

    listed = {}
    for name in payload:
        data = (Path(folder) / name).read_bytes()
        listed[name] = {"sha256": digest(data), "bytes": len(data)}
    record = {"format": FORMAT, "kind": kind, "stem": stem, "inputs": digest(inputs), "code": code,
              "racemj": _racemj_version(), "made_by": made_by, "files": listed}
    return write_json(record_path(folder, stem), record)


def read_entry(folder: Path, stem: str, *, kind: str, inputs: object, code: str,
               payload: tuple[str, ...], report: bool = True) -> dict[str, Path] | None:
    """The payload files (name → path) of a valid entry, else None (after one warning if something was there).

    Args:
        folder, stem, kind, inputs, code: as given to :func:`write_entry` by the maker the reader would run now.
        payload: the payload file names the entry must have.
        report: warn about an entry that is there but not usable (False: a caller that has said so already).
    """
    folder = Path(folder)
    rec_path = record_path(folder, stem)
    if not rec_path.exists():
        present = [folder / name for name in payload if (folder / name).exists()]
        if not present:
            return None  # no entry: a plain miss
        problem = present[0], "cache entry without its provenance record (made by an older racemj, or cut short)"
    else:
        problem = _check(folder, rec_path, kind=kind, inputs=inputs, code=code, payload=payload)
    if problem:
        if report:
            warn(*problem)
        return None
    return {name: folder / name for name in payload}


def _check(folder: Path, rec_path: Path, *, kind, inputs, code, payload) -> tuple[Path, str] | None:
    """``(path, reason)`` of the first thing wrong with an entry, or None."""
    try:
        rec = json.loads(rec_path.read_bytes())
    except (OSError, ValueError) as exc:
        return rec_path, f"corrupt cache entry (unreadable provenance record: {type(exc).__name__})"
    if not isinstance(rec, dict) or rec.get("format") != FORMAT or rec.get("kind") != kind:
        return rec_path, f"corrupt cache entry (not a racemj {kind} cache record of format {FORMAT})"
    if rec.get("inputs") != digest(inputs):
        return rec_path, "cache entry made from other inputs"
    if rec.get("code") != code:
        return rec_path, f"cache entry made by other code ({rec.get('code')!r}, now {code!r})"
    files = rec.get("files")
    if not isinstance(files, dict) or set(files) != set(payload):
        return rec_path, "corrupt cache entry (its record lists other files)"
    for name in payload:
        path = folder / name
        try:
            data = path.read_bytes()
        except OSError:
            return path, "corrupt cache entry (payload file missing or unreadable)"
        want = files[name]
        if not isinstance(want, dict) or want.get("sha256") != digest(data):
            return path, "corrupt cache entry (checksum mismatch)"
    return None


@contextlib.contextmanager
def locked(folder: Path, stem: str) -> Iterator[None]:
    """Hold an exclusive lock on entry ``stem`` (``fcntl.flock`` on ``<stem>.lock``) while making it.

    Parallel processes that need the same entry wait here; the first makes it and the others then find it.
    The lock file is left in place (removing it would let a third process lock a file the second has open).
    Where ``fcntl`` does not exist the lock is a no-op.
    """
    try:
        import fcntl
    except ImportError:  # pragma: no cover - not POSIX
        yield
        return
    from .io import make_dirs

    make_dirs(folder)
    fd = os.open(Path(folder) / f"{stem}.lock", os.O_RDWR | os.O_CREAT, 0o644)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX)
        yield
    finally:
        os.close(fd)  # closing the descriptor releases the lock


__all__ = ["cache_flag", "cache_root", "digest", "locked", "read_entry", "record_path", "seal_entry", "unseal",
           "warn", "write_entry"]
