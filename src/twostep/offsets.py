"""Reading and checking the hull's input files: the offsets, and the user mass and stiffness CSVs.

The Snakefile calls these readers when it is parsed (through :mod:`twostep.checks`), before any
job, so that a bad hull stops the workflow with a message naming the station and the file line.
The module imports neither numpy nor pandas (the standard :mod:`csv` module reads the files): a
:class:`Station` holds tuples of floats, and :mod:`twostep.hull` turns them into arrays.

Every file is a CSV with one header line naming exactly its columns (a column missing, unknown or
given twice is an error); lines starting with ``#`` (and the rest of a line after a ``#``) are
comments, blank lines are skipped. Every error lists each problem with its file line, column and
value. :func:`offsets_against_ship` checks the offsets against the ship's dimensions in the config
(length, breadth, baseline), before any strip is made of them.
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

#: How far the offsets may run aft of the AP and forward of the FP (overhangs), as a fraction of Lpp [-].
OVERHANG_OVER_LENGTH = 0.10

#: How close to the AP and the FP the offsets must reach, as a fraction of Lpp [-].
REACH_OVER_LENGTH = 0.02

#: The widest half-breadth of the offsets must lie within these fractions of half the moulded breadth:
#: the moulded breadth is the hull's widest (2 % for rounding), and offsets narrower by more than
#: 10 % do not describe the ship the config states [-].
BREADTH_TOLERANCE = (0.90, 1.02)

#: The lowest keel point must lie within this fraction of the draught of the baseline z = 0 [-].
BASELINE_OVER_DRAUGHT = 0.05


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


#: Problems listed in one message at most; the rest are counted.
MAX_LISTED = 12


def listing(head: str, problems: list[str]) -> str:
    """``head`` and the problems, one per line (the first :data:`MAX_LISTED`, then how many more)."""
    shown = problems[:MAX_LISTED]
    if len(problems) > MAX_LISTED:
        shown.append(f"... and {len(problems) - MAX_LISTED} more of these")
    return head + "\n  - " + "\n  - ".join(shown)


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
    twice = sorted({c for c in header if header.count(c) > 1})
    unknown = [c for c in header if c not in names]
    if twice or unknown:
        found = f"column(s) {twice} given twice" if twice else f"unknown column(s) {unknown}"
        raise HullError(f"{what} file {path}: {found} in the header line; expected exactly {expected}")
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
        raise HullError(listing(f"{what} file {path}:", problems))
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
    for zi, line in zip(z, lines):
        if zi < 0:
            problems.append(
                f"station {number:g}, line {line}: z_above_base_m = {zi}: expected a height >= 0 above the baseline"
            )
            break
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
        raise HullError(listing(f"offsets file {path}:", problems))
    return stations


def half_breadth_at(station: Station, z_m: float) -> float:
    """Half-breadth of ``station`` at height ``z_m`` within its offsets, linear between the points [m]
    (the outermost one at a repeated height; 0 below the keel, the top value above the top)."""
    z, y = station.z_m, station.half_breadth_m
    if z_m < z[0]:
        return 0.0
    for i in range(len(z) - 1, 0, -1):
        if z[i - 1] <= z_m <= z[i]:
            if z[i] == z[i - 1]:
                return max(y[i], y[i - 1])
            return y[i - 1] + (y[i] - y[i - 1]) * (z_m - z[i - 1]) / (z[i] - z[i - 1])
    return float(y[-1])


def _extent_problems(stations: list[Station], length_m: float) -> list[str]:
    """The offsets must run from the AP (x = 0) to the FP (x = Lpp), overhangs allowed."""
    x0, x1 = stations[0].x_m, stations[-1].x_m
    lo, hi = -OVERHANG_OVER_LENGTH * length_m, (1 + OVERHANG_OVER_LENGTH) * length_m
    reach = REACH_OVER_LENGTH * length_m
    if lo <= x0 <= reach and length_m - reach <= x1 <= hi:
        return []
    return [
        f"stations {stations[0].station:g} to {stations[-1].station:g} run from x = {x0:g} to {x1:g} m "
        f"({x1 - x0:g} m); expected them to span the perpendiculars x = 0 (AP) to 'ship.length_m' = "
        f"{length_m:g} m (FP) within {REACH_OVER_LENGTH:.0%} of it, with overhangs of at most "
        f"{OVERHANG_OVER_LENGTH:.0%} ({lo:g} <= first x <= {reach:g} m, {length_m - reach:g} <= last x <= {hi:g} m): "
        "x_from_ap_m is measured from the AP, positive forward, in metres"
    ]


def offsets_against_ship(
    stations: list[Station], *, length_m: float, breadth_m: float, draught_m: float
) -> list[str]:
    """The problems of the offsets against the ship's dimensions in the config (empty if none).

    Parameters
    ----------
    stations : list of Station
        The offsets (:func:`read_offsets`).
    length_m, breadth_m, draught_m : float
        ``ship.length_m`` (Lpp), ``ship.breadth_m`` and ``ship.draught_m`` [m].

    Returns
    -------
    list of str
        One message per problem: the stations do not span the perpendiculars x = 0 to Lpp
        (within :data:`REACH_OVER_LENGTH`, overhangs up to :data:`OVERHANG_OVER_LENGTH`: offsets
        of half or twice the length, or shifted in x); the widest half-breadth is not half the
        moulded breadth (within :data:`BREADTH_TOLERANCE`); the lowest keel is not on the
        baseline (within :data:`BASELINE_OVER_DRAUGHT` of the draught).
    """
    problems = _extent_problems(stations, length_m)
    widest = max(stations, key=lambda s: max(s.half_breadth_m))
    y_max = max(widest.half_breadth_m)
    lo, hi = BREADTH_TOLERANCE
    if not lo * breadth_m / 2 <= y_max <= hi * breadth_m / 2:
        y_wl = max(half_breadth_at(s, draught_m) for s in stations)
        problems.append(
            f"the widest half-breadth is {y_max:g} m (station {widest.station:g}; {y_wl:g} m at the waterline); "
            f"expected half of 'ship.breadth_m' = {breadth_m:g} m, {breadth_m / 2:g} m, within "
            f"{lo * breadth_m / 2:g} to {hi * breadth_m / 2:g} m (half-breadths in metres)"
        )
    keel = min(stations, key=lambda s: s.keel_z_m)
    if keel.keel_z_m > BASELINE_OVER_DRAUGHT * draught_m:
        problems.append(
            f"the lowest keel point is at z = {keel.keel_z_m:g} m (station {keel.station:g}); expected it on the "
            f"baseline z = 0, from which z_above_base_m and 'ship.draught_m' = {draught_m:g} m are measured "
            f"(within {BASELINE_OVER_DRAUGHT * draught_m:g} m)"
        )
    return problems


# ------------------------------------------------------------------------------ mass and stiffness
def read_distribution(
    path: str | Path, columns: list[str], *, what: str, positive: bool = False
) -> dict[str, list[float]]:
    """Read a user distribution along the hull: a CSV with ``x_m`` and ``columns``.

    Parameters
    ----------
    path : str or Path
        The CSV; ``x_m`` [m] from the AP, increasing strictly from row to row.
    columns : list of str
        The value columns, each >= 0 (> 0 with ``positive``).
    what : str
        What the file holds (``mass``, ``stiffness``), for the messages.
    positive : bool
        Whether every value must be > 0 (a stiffness), not only >= 0 (a mass).

    Returns
    -------
    dict
        ``x_m`` and each of ``columns`` -> list of the file's values, in file order.

    Raises
    ------
    HullError
        Listing every problem with its line, column and value: a column missing, unknown or given
        twice, a value that is not a finite number, a negative (or, with ``positive``, zero) value,
        a column that is zero everywhere, ``x_m`` not increasing, fewer than 2 rows. Whether the
        file covers the strips is checked by :func:`twostep.hull.distribution_on_strips`.
    """
    path = Path(path)
    values, lines = _read_numbers(path, what, ["x_m", *columns], f"x_m and {list(columns)}")
    problems = []
    bound = "> 0" if positive else ">= 0"
    for col in columns:
        problems += [
            f"line {line}: column {col} = {v!r}: expected a value {bound}"
            for line, v in zip(lines, values[col])
            if v < 0 or (positive and v == 0)
        ]
        if values[col] and not positive and all(v == 0 for v in values[col]):
            problems.append(f"column {col} is 0 on every line; expected a distribution with some value > 0")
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
        raise HullError(listing(f"{what} file {path}:", problems))
    return values


def read_mass_csv(path: str | Path) -> dict[str, list[float]]:
    """The user mass distribution (``hull.mass_csv``): ``x_m`` [m] and ``mass_kg_m`` [kg/m], see :func:`read_distribution`."""
    return read_distribution(path, MASS_COLUMNS, what="mass")


def read_stiffness_csv(path: str | Path) -> dict[str, list[float]]:
    """The user stiffness distribution (``hull.stiffness_csv``): ``x_m`` [m], ``ei_nm2`` [N m^2] and
    ``shear_area_m2`` [m^2], each > 0, see :func:`read_distribution`."""
    return read_distribution(path, STIFFNESS_COLUMNS, what="stiffness", positive=True)
