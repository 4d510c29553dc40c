"""Reading and checking the hull's input files: the offsets, and the user mass and stiffness CSVs.

The Snakefile calls :func:`read_offsets` when it is parsed, before any job, so that a bad hull
stops the workflow with a message naming the station and the file line. This module therefore
imports neither numpy nor pandas (the standard :mod:`csv` module reads the files): a
:class:`Station` holds tuples of floats, and :mod:`twostep.hull` turns them into arrays.

Every file is a CSV with one header line; lines starting with ``#`` (and the rest of a line after
a ``#``) are comments, blank lines are skipped. Every error lists each problem with its file line,
column and value.
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass
from pathlib import Path

#: Columns of an offsets CSV.
OFFSET_COLUMNS = ["station", "x_from_ap_m", "z_above_base_m", "half_breadth_m"]

#: Tolerance on the keel half-breadth: the lowest point of a section must be on the centreline [m].
KEEL_TOLERANCE_M = 1e-6

#: Columns of the user mass CSV (``hull.mass_csv``) besides ``x_m``.
MASS_COLUMNS = ["mass_kg_m"]

#: Columns of the user stiffness CSV (``hull.stiffness_csv``) besides ``x_m``.
STIFFNESS_COLUMNS = ["ei_nm2", "shear_area_m2"]


class HullError(ValueError):
    """An offsets, mass or stiffness file that cannot describe a hull."""


@dataclass(frozen=True)
class Station:
    """One offset station: heights ascending, half-breadths at those heights.

    Attributes
    ----------
    station : float
        Station number [-].
    x_m : float
        Position from the AP, positive forward [m].
    z_m : tuple of float
        Heights above the baseline, ascending [m].
    half_breadth_m : tuple of float
        Half-breadths at those heights [m].
    """

    station: float
    x_m: float
    z_m: tuple[float, ...]
    half_breadth_m: tuple[float, ...]

    @property
    def keel_z_m(self) -> float:
        """Height of the lowest point [m]."""
        return float(self.z_m[0])

    @property
    def top_z_m(self) -> float:
        """Height of the highest point [m]."""
        return float(self.z_m[-1])


# ------------------------------------------------------------------------------ CSV
def _csv_rows(path: Path, what: str) -> tuple[list[str], list[tuple[int, list[str]]]]:
    """Header and data rows (each with its 1-based file line) of a CSV with ``#`` comments."""
    try:
        text = path.read_text()
    except (OSError, UnicodeDecodeError) as exc:
        raise HullError(f"{what} file {path}: cannot be read as CSV ({exc})") from exc
    header: list[str] | None = None
    rows = []
    for number, line in enumerate(text.split("\n"), start=1):
        line = line.split("#", 1)[0]
        if not line.strip():
            continue
        fields = [f.strip() for f in next(csv.reader([line]))]
        if header is None:
            header = fields
        else:
            rows.append((number, fields))
    if header is None:
        raise HullError(f"{what} file {path}: cannot be read as CSV (no header line)")
    return header, rows


def _number(text: str) -> float | None:
    """The finite number that ``text`` holds, or None."""
    if "_" in text:  # float() would read "1_0" as 10
        return None
    try:
        value = float(text)
    except ValueError:
        return None
    return value if math.isfinite(value) else None


def _read_numbers(path: Path, what: str, names: list[str], expected: str) -> tuple[dict[str, list[float]], list[int]]:
    """The columns ``names`` of a CSV as floats and the file line of every row.

    Raises
    ------
    HullError
        If a column is missing (``expected`` says which columns the file needs), a row has more
        fields than the header, or a value is not a finite number; every problem is listed with
        its line, column and value.
    """
    header, rows = _csv_rows(path, what)
    missing = [c for c in names if c not in header]
    if missing:
        raise HullError(f"{what} file {path}: missing column(s) {missing}; expected {expected}")
    where = {c: header.index(c) for c in names}
    problems = [
        f"line {line}: {len(fields)} fields; expected at most {len(header)}, one per column of the header"
        for line, fields in rows
        if len(fields) > len(header)
    ]
    values: dict[str, list[float]] = {}
    for col in names:
        out = values[col] = []
        for line, fields in rows:
            text = fields[where[col]] if where[col] < len(fields) else ""
            value = _number(text)
            if value is None:
                problems.append(f"line {line}: column {col} = {text!r}: expected a finite number")
            out.append(value)
    if problems:
        raise HullError(f"{what} file {path}:\n  - " + "\n  - ".join(problems))
    return values, [line for line, _ in rows]


# ------------------------------------------------------------------------------ offsets
def _station(
    number: float, xs: list[float], z: list[float], y: list[float], lines: list[int], *,
    previous: Station | None, draught_m: float, problems: list[str],
) -> Station | None:
    """One run of rows of the offsets as a :class:`Station`; its problems appended to ``problems``.

    Returns None (the station is left out) when its points cannot be ordered into a section.
    """
    where = f"station {number:g} (lines {lines[0]}-{lines[-1]})"
    if max(xs) - min(xs) > 1e-9:
        problems.append(f"{where}: x_from_ap_m varies within the station ({min(xs)} to {max(xs)})")
    x = xs[0]
    if previous is not None and (number <= previous.station or x <= previous.x_m):
        problems.append(
            f"{where}: station {number:g} at x = {x} m follows station {previous.station:g} at "
            f"x = {previous.x_m} m; expected stations in increasing order of number and x"
        )
    for yi, line in zip(y, lines):
        if yi < 0:
            problems.append(f"station {number:g}, line {line}: half_breadth_m = {yi}: expected a value >= 0")
    if len(z) < 3:
        problems.append(f"{where}: {len(z)} point(s); expected at least 3 per section")
        return None
    dz = [b - a for a, b in zip(z, z[1:])]
    down = all(d <= 0 for d in dz)
    if not (down or all(d >= 0 for d in dz)):
        problems.append(
            f"{where}: heights z_above_base_m go up and down; expected them to run "
            "monotonically from the top to the keel (or from the keel up)"
        )
        return None
    # top-down: reversed, so that the keel-most point of a repeated height comes first
    order = range(len(z) - 1, -1, -1) if down else range(len(z))
    z, y = [z[i] for i in order], [y[i] for i in order]
    if y[0] > KEEL_TOLERANCE_M:
        problems.append(
            f"station {number:g}, line {lines[order[0]]}: lowest point has half_breadth_m = {y[0]}; "
            "expected 0 (each section must reach the keel on the centreline)"
        )
    if z[-1] < draught_m:
        problems.append(
            f"{where}: top point at z = {z[-1]} m is below the design draught {draught_m} m; "
            "expected each section to reach the waterline"
        )
    return Station(number, x, tuple(z), tuple(y))


def read_offsets(path: str | Path, *, draught_m: float) -> list[Station]:
    """Read and validate a hull offsets CSV.

    Parameters
    ----------
    path : str or Path
        CSV with columns ``station, x_from_ap_m, z_above_base_m, half_breadth_m``; lines
        starting with ``#`` are comments. Within a section the points may run top-down or
        bottom-up; a section is a run of rows with the same station number.
    draught_m : float
        Design draught [m]: every section must reach it.

    Returns
    -------
    list of Station
        The sections, aft to forward, heights ascending.

    Raises
    ------
    HullError
        Listing every problem with its station and file line: missing columns, non-numeric
        values, stations out of order, negative half-breadths, fewer than three points in a
        section, a section that does not close on the centreline at its keel or does not
        reach the waterline.
    """
    path = Path(path)
    values, lines = _read_numbers(path, "offsets", OFFSET_COLUMNS, f"the columns {OFFSET_COLUMNS}")
    numbers = values["station"]
    starts = [i for i in range(len(numbers)) if i == 0 or numbers[i] != numbers[i - 1]]
    problems: list[str] = []
    stations: list[Station] = []
    previous = None
    seen = set()
    for a, b in zip(starts, starts[1:] + [len(numbers)]):
        number = numbers[a]
        if number in seen:
            problems.append(
                f"station {number:g} (lines {lines[a]}-{lines[b - 1]}): the station appears twice, not in one run of rows"
            )
        seen.add(number)
        station = _station(
            number, values["x_from_ap_m"][a:b], values["z_above_base_m"][a:b], values["half_breadth_m"][a:b],
            lines[a:b], previous=previous, draught_m=draught_m, problems=problems,
        )
        if station is not None:
            previous = station
            stations.append(station)
    if len(stations) < 2 and not problems:
        problems.append(f"{len(stations)} station(s); expected at least 2")
    if problems:
        raise HullError(f"offsets file {path}:\n  - " + "\n  - ".join(problems))
    return stations


# ------------------------------------------------------------------------------ mass and stiffness
def read_distribution(path: str | Path, columns: list[str], *, what: str) -> dict[str, list[float]]:
    """Read a user distribution along the hull: a CSV with ``x_m`` and ``columns``.

    Parameters
    ----------
    path : str or Path
        The CSV; ``x_m`` [m] from the AP, increasing strictly from row to row.
    columns : list of str
        The value columns, each >= 0.
    what : str
        What the file holds (``mass``, ``stiffness``), for the messages.

    Returns
    -------
    dict
        ``x_m`` and each of ``columns`` -> list of the file's values, in file order.

    Raises
    ------
    HullError
        Listing every problem with its line, column and value: a missing column, a value that
        is not a finite number, a negative value, ``x_m`` not increasing, fewer than 2 rows.
        Whether the file covers the strips is checked by :func:`twostep.hull.distribution_on_strips`.
    """
    path = Path(path)
    values, lines = _read_numbers(path, what, ["x_m", *columns], f"x_m and {list(columns)}")
    problems = []
    for col in columns:
        problems += [
            f"line {line}: column {col} = {v!r}: expected a value >= 0" for line, v in zip(lines, values[col]) if v < 0
        ]
    x = values["x_m"]
    problems += [
        f"line {lines[i]}: x_m = {x[i]!r} after x_m = {x[i - 1]!r} on line {lines[i - 1]}; "
        "expected x_m to increase strictly from row to row"
        for i in range(1, len(x))
        if not x[i] > x[i - 1]
    ]
    if len(x) < 2:
        problems.append(f"{len(x)} data row(s); expected at least 2")
    if problems:
        raise HullError(f"{what} file {path}:\n  - " + "\n  - ".join(problems))
    return values


def read_mass_csv(path: str | Path) -> dict[str, list[float]]:
    """The user mass distribution (``hull.mass_csv``): ``x_m`` [m] and ``mass_kg_m`` [kg/m], see :func:`read_distribution`."""
    return read_distribution(path, MASS_COLUMNS, what="mass")


def read_stiffness_csv(path: str | Path) -> dict[str, list[float]]:
    """The user stiffness distribution (``hull.stiffness_csv``): ``x_m`` [m], ``ei_nm2`` [N m^2] and
    ``shear_area_m2`` [m^2], see :func:`read_distribution`."""
    return read_distribution(path, STIFFNESS_COLUMNS, what="stiffness")
