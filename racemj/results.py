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


def save_episode(episode: Episode, out_dir: str | Path, *, trace: bool = True) -> dict[str, Path]:
    """Write ``trace.parquet`` (unless a :class:`TraceStream` wrote it already: ``trace=False``) and
    ``summary.json`` of a run into ``out_dir``; returns their paths."""
    out = check_output_dir(out_dir)
    paths = {"trace": out / "trace.parquet", "summary": out / "summary.json"}
    if trace:
        write_trace(paths["trace"], episode.trace, episode.columns)
    write_json(paths["summary"], episode.result.as_dict())
    return paths


class TraceStream:
    """Runner observer that writes the trace to ``path`` (Parquet) chunk by chunk, as the run goes.

    A long run then holds one chunk of trace in memory instead of all of it (fly with ``keep_trace=False``).
    The file is written under a temporary name and renamed when the run ends (:func:`racemj.io.atomic_path`),
    so an interrupted run leaves the previous file intact. Use it as a context manager around the run.
    """

    def __init__(self, path: str | Path, flag: str = "--out") -> None:
        self.path = Path(path)
        self.flag = flag
        self.rows = 0
        self._writer = None
        self._ctx = None

    def __enter__(self) -> TraceStream:
        from .io import atomic_path

        self._ctx = atomic_path(self.path, self.flag)
        self._tmp = self._ctx.__enter__()
        return self

    def __exit__(self, *exc) -> bool:
        if self._writer is not None:
            self._writer.close()
        return bool(self._ctx.__exit__(*exc))

    def on_reset(self, sim) -> None:
        pass

    def on_chunk(self, sim, rows: np.ndarray) -> None:
        import pyarrow as pa
        import pyarrow.parquet as pq

        from .sim.state import TRACE_COLUMNS, trace_matrix

        m = trace_matrix(rows)
        table = pa.table({name: m[:, i] for i, name in enumerate(TRACE_COLUMNS)})
        if self._writer is None:
            self._writer = pq.ParquetWriter(self._tmp, table.schema)
        self._writer.write_table(table)
        self.rows += len(rows)

    def on_end(self, sim, result) -> None:
        if self._writer is None:  # a run that ended before its first chunk still leaves a readable trace
            self.on_chunk(sim, sim.trace_records[:0])
