"""Writing recordings: Parquet (pyarrow) and CSV, one column per component.

Columns: ``time`` (s from the start) then ``<variable>[k]`` for every recorded component,
e.g. ``tug.composite_body.ang_vel[2]`` (SI units; `dynbody docs scenarios`).
"""

from __future__ import annotations

import json
import pathlib

FORMATS = ("parquet", "csv")


def check_writer(path: str | pathlib.Path, fmt: str) -> None:
    """Raises (RuntimeError, ValueError, OSError) if a recording could not be written to
    ``path`` as ``fmt``: an unknown format, a missing pyarrow for Parquet, a directory that
    cannot be created. Called before a run, so that no run ends with its results lost."""
    if fmt not in FORMATS:
        raise ValueError(f"unknown format {fmt!r}: use one of {', '.join(FORMATS)}")
    if fmt == "parquet":
        try:
            import pyarrow.parquet  # noqa: F401
        except ImportError as err:
            raise RuntimeError(
                "writing Parquet needs pyarrow (pip install pyarrow, a dependency of dynbody), or use --format csv"
            ) from err
    pathlib.Path(path).parent.mkdir(parents=True, exist_ok=True)


def write(recording, path: str | pathlib.Path, fmt: str) -> pathlib.Path:
    """Writes ``recording`` to ``path`` as ``fmt`` ("parquet" or "csv"); returns the path."""
    path = pathlib.Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    if fmt == "csv":
        recording.to_csv(path)
    elif fmt == "parquet":
        try:
            import pyarrow as pa
            import pyarrow.parquet as pq
        except ImportError as err:  # pragma: no cover - pyarrow is a dev requirement
            raise RuntimeError("writing Parquet needs pyarrow (pip install pyarrow), or use --format csv") from err
        values = recording.values
        columns = {"time": recording.times}
        for k, name in enumerate(recording.columns):
            columns[name] = values[:, k]
        table = pa.table(columns)
        # Each variable's reference frame (and when it changed): see Recording.reference_frames.
        frames = json.dumps(recording.reference_frames, sort_keys=True)
        table = table.replace_schema_metadata({"dynbody.reference_frames": frames})
        pq.write_table(table, path)
    else:
        raise ValueError(f"unknown format {fmt!r}: use one of {', '.join(FORMATS)}")
    return path
