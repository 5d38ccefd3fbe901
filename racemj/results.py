"""Saving and reading runs: a columnar trace (Parquet) and a JSON summary, written atomically."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from .errors import RacemjError

if TYPE_CHECKING:  # the simulator is not needed to read or write results
    from .sim.runner import Episode


def write_json(path: Path, obj) -> None:
    """Write ``obj`` as indented JSON, atomically."""
    from .io import write_json as _write_json

    _write_json(Path(path), obj)


def write_trace(path: Path, trace: np.ndarray, columns) -> None:
    """Write a trace (rows × columns) as a Parquet table, atomically."""
    import pyarrow as pa

    from .io import write_parquet

    write_parquet(Path(path), pa.table({name: trace[:, i] for i, name in enumerate(columns)}))


def read_trace(path: Path) -> dict[str, np.ndarray]:
    """Read a saved trace back as ``{column: array}``."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    try:
        table = pq.read_table(path)
    except (OSError, pa.ArrowException) as exc:
        raise RacemjError(f"{path}: not a readable trace ({_first_line(exc)})") from None
    return {name: table.column(name).to_numpy() for name in table.column_names}


def trace_rows(path: Path) -> int:
    """Number of rows of a saved trace, from its Parquet footer (cheap); a broken file raises RacemjError."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    try:
        return int(pq.read_metadata(path).num_rows)
    except (OSError, pa.ArrowException) as exc:
        raise RacemjError(f"{path}: not a readable trace ({_first_line(exc)})") from None


def _first_line(exc: BaseException) -> str:
    text = str(exc).strip()
    return text.splitlines()[0] if text else type(exc).__name__


def check_output_dir(out_dir: str | Path, flag: str = "--out") -> Path:
    """Create ``out_dir`` (and parents, remembered for clean-up on failure) or fail naming the flag."""
    from .io import probe_dir

    return probe_dir(out_dir, flag)


def save_episode(episode: Episode, out_dir: str | Path) -> dict[str, Path]:
    """Write ``trace.parquet`` and ``summary.json`` of a run into ``out_dir``; returns their paths."""
    out = check_output_dir(out_dir)
    paths = {"trace": out / "trace.parquet", "summary": out / "summary.json"}
    write_trace(paths["trace"], episode.trace, episode.columns)
    write_json(paths["summary"], episode.result.as_dict())
    return paths
