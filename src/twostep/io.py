"""Reading and writing the workflow's tables, each checked against its entry in :data:`TABLES`.

One reader (:func:`read_table`) and one writer (:func:`write_tables`) for every stage. A table is
held as :class:`Columns`, an ordered mapping of column name to numpy array, so that the per-case
stages run without pandas (its import alone costs more than a case's physics); the stages that
want a DataFrame call :meth:`Columns.to_pandas`, and :func:`write_tables` takes either.

Every table is written through a temporary file that is renamed, after every table of the call
has been checked (exactly the documented columns, every number finite), so that a failed stage
never leaves a partial or silently wrong CSV behind. CSV rows are written by pyarrow's C++ writer,
numbers as the shortest text that reads back exactly (rounded first to ``Table.digits``
significant digits where the table says so); a ``.csv.gz`` path is gzip-compressed.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path
from typing import Mapping

import numpy as np
import pyarrow as pa
import pyarrow.csv as pa_csv

from twostep.tables import TABLES, Table

__all__ = ["TABLES", "Table", "Columns", "columns", "read_table", "write_tables", "round_significant"]


class Columns(dict):
    """A table as an ordered mapping of column name to a 1-D numpy array (text columns as object arrays)."""

    @property
    def n_rows(self) -> int:
        """Number of rows."""
        return len(next(iter(self.values()))) if self else 0

    def to_pandas(self):
        """The table as a pandas DataFrame (pandas is imported here, not before)."""
        import pandas as pd

        return pd.DataFrame(dict(self))

    def where(self, mask) -> "Columns":
        """The rows where ``mask`` is true."""
        return Columns({k: v[mask] for k, v in self.items()})


def columns(key: str) -> list[str]:
    """Column names of the table ``key`` in file order."""
    return list(TABLES[key].columns)


def round_significant(values, digits: int) -> np.ndarray:
    """``values`` rounded to ``digits`` significant digits (finite non-zero values; others as they are).

    The result is the double nearest to the rounded decimal, so that its shortest text has at most
    ``digits`` significant digits.
    """
    x = np.asarray(values, dtype=float)
    out = x.copy()
    nz = np.isfinite(x) & (x != 0.0)
    if not nz.any():
        return out
    v = x[nz]
    k = digits - 1 - np.floor(np.log10(np.abs(v))).astype(int)  # decimal places kept
    p = 10.0 ** np.abs(k)
    out[nz] = np.where(k >= 0, np.round(v * p) / p, np.round(v / p) * p)
    return out


def _as_columns(table, key: str) -> Columns:
    """``table`` (a DataFrame or a mapping of arrays) as :class:`Columns` in the documented order, checked."""
    names = list(table.columns) if hasattr(table, "columns") and not isinstance(table, Mapping) else list(table)
    expected = columns(key)
    if names != expected:
        raise ValueError(f"table {key!r}: columns {names} differ from the documented {expected}")
    cols = Columns((c, np.asarray(table[c])) for c in names)
    n = {len(v) for v in cols.values()}
    if len(n) > 1:
        raise ValueError(f"table {key!r}: columns of different lengths {sorted(n)}")
    optional = TABLES[key].optional
    for c, v in cols.items():
        if c in optional or v.dtype.kind not in "biuf":
            continue
        bad = ~np.isfinite(v.astype(float))
        if bad.any():
            row = int(np.argmax(bad))
            raise ValueError(f"table {key!r}: column {c!r} row {row} is {v[row]!r}; every value must be finite")
    return cols


def _arrow_table(cols: Columns, digits: int | None) -> pa.Table:
    arrays = {}
    for c, v in cols.items():
        if v.dtype.kind == "f" and digits is not None:
            v = round_significant(v, digits)
        elif v.dtype.kind in "OUS":
            v = np.array(["" if x is None else str(x) for x in v], dtype=object)
        arrays[c] = pa.array(v)
    return pa.table(arrays)


def _write_atomic(cols: Columns, path: Path, table: Table) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as raw:
            sink = pa.CompressedOutputStream(raw, "gzip") if path.name.endswith(".gz") else pa.PythonFile(raw, mode="w")
            # the header by hand (pyarrow would quote it), the rows by pyarrow's C++ writer
            sink.write((",".join(cols) + "\n").encode())
            options = pa_csv.WriteOptions(include_header=False, quoting_style="needed")
            pa_csv.write_csv(_arrow_table(cols, table.digits), sink, options)
            sink.close()
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def write_tables(tables: Mapping[str, tuple]) -> None:
    """Check every table, then write them all: one bad table writes none.

    Parameters
    ----------
    tables : mapping
        Table key (of :data:`TABLES`) -> (table, path); the table is a pandas DataFrame or a mapping
        of column name to array, with exactly the documented columns.
    """
    checked = [(_as_columns(t, key), Path(p), TABLES[key]) for key, (t, p) in tables.items()]
    for cols, path, table in checked:
        _write_atomic(cols, path, table)


def write_table(table, path: str | os.PathLike, key: str) -> None:
    """Check and write one table, see :func:`write_tables`."""
    write_tables({key: (table, path)})


def read_table(path: str | os.PathLike, key: str) -> Columns:
    """Read the table ``key`` from ``path`` and check that its columns are the documented ones.

    Raises
    ------
    ValueError
        If the file's columns differ from those of ``TABLES[key]``.
    """
    expected = columns(key)
    text_columns = {c: pa.string() for c in expected if c in _TEXT_COLUMNS}
    data = pa_csv.read_csv(
        str(path),
        convert_options=pa_csv.ConvertOptions(column_types=text_columns, strings_can_be_null=False),
    )
    if data.column_names != expected:
        raise ValueError(f"{path}: columns {data.column_names} differ from the documented {expected} of table {key!r}")
    out = Columns()
    for name, col in zip(data.column_names, data.columns):
        if pa.types.is_null(col.type):
            out[name] = np.full(len(col), np.nan)
        elif pa.types.is_string(col.type) or pa.types.is_large_string(col.type):
            out[name] = np.asarray(col.to_pylist(), dtype=object)
        else:
            out[name] = col.to_numpy()
    return out


def read_frame(path: str | os.PathLike, key: str):
    """:func:`read_table` as a pandas DataFrame."""
    return read_table(path, key).to_pandas()


#: Columns read as text whatever they hold (names, units, kinds, reasons).
_TEXT_COLUMNS = {"quantity", "unit", "name", "kind", "item", "case", "reason", "two_step_vs_elastic", "vbm_unit_of_study"}
