"""Saving and reading runs: a columnar trace (Parquet) and a JSON summary, written atomically."""

from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path

import numpy as np

from .errors import RacemjError
from .sim.runner import Episode


def _atomic_write_bytes(path: Path, data: bytes) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        os.chmod(tmp, 0o644)  # mkstemp makes it private; results are ordinary files
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def write_json(path: Path, obj) -> None:
    """Write ``obj`` as indented JSON, atomically."""
    _atomic_write_bytes(Path(path), (json.dumps(obj, indent=2) + "\n").encode())


def write_trace(path: Path, trace: np.ndarray, columns) -> None:
    """Write a trace (rows × columns) as a Parquet table, atomically."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    table = pa.table({name: trace[:, i] for i, name in enumerate(columns)})
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    os.close(fd)
    try:
        pq.write_table(table, tmp)
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def read_trace(path: Path) -> dict[str, np.ndarray]:
    """Read a saved trace back as ``{column: array}``."""
    import pyarrow.parquet as pq

    table = pq.read_table(path)
    return {name: table.column(name).to_numpy() for name in table.column_names}


def check_output_dir(out_dir: str | Path, flag: str = "--out") -> Path:
    """Create ``out_dir`` (and parents) or fail with a clear error naming the flag."""
    out = Path(out_dir)
    try:
        out.mkdir(parents=True, exist_ok=True)
        probe = out / ".racemj-write-test"
        probe.write_text("")
        probe.unlink()
    except OSError as exc:
        raise RacemjError(f"{flag} = {str(out)!r}: cannot write there ({exc.strerror})") from None
    return out


def save_episode(episode: Episode, out_dir: str | Path) -> dict[str, Path]:
    """Write ``trace.parquet`` and ``summary.json`` of a run into ``out_dir``; returns their paths."""
    out = check_output_dir(out_dir)
    paths = {"trace": out / "trace.parquet", "summary": out / "summary.json"}
    write_trace(paths["trace"], episode.trace, episode.columns)
    write_json(paths["summary"], episode.result.as_dict())
    return paths
