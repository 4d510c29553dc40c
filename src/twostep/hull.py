"""The hull: strips, section contours, hydrostatics, mass and stiffness distributions.

The hull is described by offsets (read and checked by :mod:`twostep.offsets`): half-breadths at
given heights on a set of stations. The strip model divides the length between the aft and
forward ends of the offsets into ``n_strips`` equal strips; each strip carries the section
interpolated at its centre, and every longitudinal integral of the workflow is the sum over
strips of value times strip width (the midpoint rule). Hydrostatics, the mass distribution and
the strip theory all use that one quadrature, so that the mass balances the buoyancy of the strip
model exactly.

Interpolation between stations is linear in x at fixed height above the baseline; within a
station the contour is piecewise linear between the offset points. The sections are extended
from the top of the offsets to the deck by a rule (:func:`extend_half_breadth`), because the
bow flare above the given offsets matters for slamming.

This module is pure physics on numpy arrays: it reads and writes no files (the hull stage,
:mod:`twostep.stages.hull`, does).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping

import numpy as np

from twostep.offsets import KEEL_TOLERANCE_M, HullError, Station
from twostep.strips import COLUMNS as SECTION_COLUMNS
from twostep.strips import Strips

# numpy < 2.0 names the trapezoidal rule trapz (the same sum)
_trapezoid = getattr(np, "trapezoid", None) or np.trapz

__all__ = [
    "EXTENSION_STEP_M",
    "HullError",
    "SectionContours",
    "Station",
    "build_strips",
    "contour_table",
    "default_stiffness",
    "distribution_on_strips",
    "extend_half_breadth",
    "height_grid",
    "hydrostatics",
    "mass_properties",
    "section_at",
    "section_table",
    "solve_trapezoidal_mass",
    "trapezoidal_mass_basis",
]

#: Height step of the contour points added between the top of the offsets and the deck [m].
EXTENSION_STEP_M = 0.25


def _arrays(station: Station) -> tuple[np.ndarray, np.ndarray]:
    """Heights [m] and half-breadths [m] of a station as float arrays."""
    return np.asarray(station.z_m, dtype=float), np.asarray(station.half_breadth_m, dtype=float)


# ------------------------------------------------------------------------------ sections
def extend_half_breadth(
    station: Station, z_m: np.ndarray, *, rule: str, max_half_breadth_m: float
) -> np.ndarray:
    """Half-breadth of a station above the top of its offsets, by the flare extension rule.

    Parameters
    ----------
    station : Station
        The station to extend.
    z_m : ndarray
        Heights above the top of the offsets [m].
    rule : {"top_slope", "vertical"}
        ``top_slope`` continues the slope db/dz of the two highest offset points, capped at
        ``max_half_breadth_m`` and never below zero; ``vertical`` keeps the top half-breadth.
    max_half_breadth_m : float
        Cap on the half-breadth, half the moulded breadth [m].

    Returns
    -------
    ndarray
        Half-breadths at ``z_m`` [m].
    """
    z, yy = _arrays(station)
    y_top = float(yy[-1])
    if rule == "vertical":
        y = np.full_like(z_m, y_top, dtype=float)
    elif rule == "top_slope":
        # the highest two points at different heights
        j = np.flatnonzero(z < z[-1] - 1e-9)
        slope = 0.0 if j.size == 0 else (yy[-1] - yy[j[-1]]) / (z[-1] - z[j[-1]])
        y = y_top + slope * (np.asarray(z_m, float) - z[-1])
    else:
        raise ValueError(f"flare extension rule {rule!r}: expected 'top_slope' or 'vertical'")
    return np.clip(y, 0.0, max(max_half_breadth_m, y_top))


def _station_profile(station: Station, z_grid: np.ndarray, *, rule: str, max_half_breadth_m: float):
    """Half-breadth of a station on a height grid: 0 below its keel, extended above its top."""
    z, y = _arrays(station)
    # at a repeated height (a flat keel plate) take the outermost half-breadth
    zu, inv = np.unique(z, return_inverse=True)
    yu = np.zeros_like(zu)
    np.maximum.at(yu, inv, y)
    out = np.interp(z_grid, zu, yu)
    out[z_grid < station.keel_z_m] = 0.0
    above = z_grid > station.top_z_m
    if above.any():
        out[above] = extend_half_breadth(
            station, z_grid[above], rule=rule, max_half_breadth_m=max_half_breadth_m
        )
    return out, above


@dataclass(frozen=True)
class SectionContours:
    """The section contour of every strip, on one height grid.

    The per-strip scalars (position, breadth, area at the design draught) are in the
    :class:`~twostep.strips.Strips` that :func:`build_strips` returns beside this.

    Attributes
    ----------
    keel_z_m : ndarray, shape (n,)
        Height of the lowest point of each section, where its contour starts [m].
    z_grid_m : ndarray, shape (nz,)
        Common height grid, ascending, from the lowest keel to the deck [m].
    half_breadth_m : ndarray, shape (n, nz)
        Half-breadth of each strip's section on the grid, 0 below its keel [m].
    extended : ndarray of bool, shape (n, nz)
        True where the point comes from the flare extension rule.
    """

    keel_z_m: np.ndarray
    z_grid_m: np.ndarray
    half_breadth_m: np.ndarray
    extended: np.ndarray

    def __len__(self) -> int:
        return int(self.keel_z_m.size)

    def contour(self, i: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Heights [m], half-breadths [m] and extension flags of strip ``i`` from its keel to the deck.

        The contour starts on the centreline at the keel (half-breadth 0); at a flat keel the
        next point has the same height.
        """
        return _contour(self.z_grid_m, self.half_breadth_m[i], self.keel_z_m[i], self.extended[i])


def _contour(z_grid, half, keel_z, extended=None):
    """Contour from the keel (on the centreline) up, from a profile on the height grid."""
    extended = np.zeros(z_grid.shape, bool) if extended is None else extended
    keep = z_grid > keel_z + 1e-9
    y_keel = float(np.interp(keel_z, z_grid, half))
    z = np.concatenate([[keel_z], z_grid[keep]])
    y = np.concatenate([[0.0], half[keep]])
    ext = np.concatenate([[False], extended[keep]])
    if y_keel > KEEL_TOLERANCE_M:
        z = np.insert(z, 1, keel_z)
        y = np.insert(y, 1, y_keel)
        ext = np.insert(ext, 1, False)
    return z, y, ext


def _section_integrals(z: np.ndarray, y: np.ndarray, level_m: float) -> tuple[float, float, float]:
    """Breadth, area and first moment of area about the baseline of a contour cut at ``level_m``."""
    if level_m <= z[0]:
        return 0.0, 0.0, 0.0
    y_level = float(np.interp(level_m, z, y))
    below = z < level_m
    zc = np.concatenate([z[below], [level_m]])
    yc = np.concatenate([y[below], [y_level]])
    b = 2.0 * yc
    area = float(_trapezoid(b, zc))
    # exact first moment of a piecewise-linear breadth
    dz = np.diff(zc)
    moment = float(np.sum(dz * (b[:-1] * (2 * zc[:-1] + zc[1:]) + b[1:] * (zc[:-1] + 2 * zc[1:])) / 6.0))
    return 2.0 * y_level, area, moment


def height_grid(stations: list[Station], *, draught_m: float, depth_m: float) -> np.ndarray:
    """Common height grid of the sections [m]: every offset height, the design waterline, and
    steps of at most ``EXTENSION_STEP_M`` from the top of the offsets to the deck."""
    top = max(s.top_z_m for s in stations)
    levels = [np.asarray(s.z_m, dtype=float) for s in stations]
    if depth_m > top:
        n_ext = max(1, int(np.ceil((depth_m - top) / EXTENSION_STEP_M)))
        levels.append(np.linspace(top, depth_m, n_ext + 1))
    z_grid = np.unique(np.concatenate(levels + [[draught_m]]))
    return z_grid[z_grid <= max(depth_m, top) + 1e-12]


def build_strips(
    stations: list[Station],
    *,
    n_strips: int,
    draught_m: float,
    depth_m: float,
    breadth_m: float,
    flare_extension: str = "top_slope",
) -> tuple[Strips, SectionContours]:
    """Divide the hull into equal strips and interpolate each strip's section.

    Parameters
    ----------
    stations : list of Station
        Validated offsets, aft to forward (:func:`twostep.offsets.read_offsets`).
    n_strips : int
        Number of equal-width strips between the aft and forward ends of the offsets.
    draught_m, depth_m, breadth_m : float
        Design draught, moulded depth and moulded breadth [m]. The design waterline is always
        a point of the height grid; the sections are extended up to the deck.
    flare_extension : {"top_slope", "vertical"}
        Rule for the sections above the offsets, see :func:`extend_half_breadth`.

    Returns
    -------
    strips : Strips
        The strips with their sections at the design draught (the ``sections`` table).
    contours : SectionContours
        Every strip's contour from keel to deck (the ``contours`` table).
    """
    z_grid = height_grid(stations, draught_m=draught_m, depth_m=depth_m)
    profiles, flags = zip(
        *(_station_profile(s, z_grid, rule=flare_extension, max_half_breadth_m=breadth_m / 2) for s in stations)
    )
    profiles = np.array(profiles)
    flags = np.array(flags)
    xs = np.array([s.x_m for s in stations])
    keels = np.array([s.keel_z_m for s in stations])

    edges = np.linspace(xs[0], xs[-1], n_strips + 1)
    centres = 0.5 * (edges[:-1] + edges[1:])
    j = np.clip(np.searchsorted(xs, centres, side="right") - 1, 0, len(xs) - 2)
    w = ((centres - xs[j]) / (xs[j + 1] - xs[j]))[:, None]
    half = (1 - w) * profiles[j] + w * profiles[j + 1]
    keel = (1 - w[:, 0]) * keels[j] + w[:, 0] * keels[j + 1]
    half[z_grid[None, :] < keel[:, None] - 1e-12] = 0.0
    ext = flags[j] | flags[j + 1]
    contours = SectionContours(keel, z_grid, half, ext)
    return _strips(edges, centres, contours, draught_m=draught_m), contours


def _strips(edges: np.ndarray, centres: np.ndarray, contours: SectionContours, *, draught_m: float) -> Strips:
    """The strips between ``edges`` with their sections (from ``contours``) cut at the design draught."""
    n = centres.size
    breadth, area, deck = np.empty(n), np.empty(n), np.empty(n)
    for i in range(n):
        z, y, _ = contours.contour(i)
        breadth[i], area[i], _ = _section_integrals(z, y, draught_m)
        deck[i] = 2.0 * y[-1]
    strips = Strips(
        strip=np.arange(n),
        x_m=centres,
        x_aft_m=edges[:-1],
        x_fore_m=edges[1:],
        keel_z_m=contours.keel_z_m,
        breadth_m=breadth,
        draught_m=np.maximum(draught_m - contours.keel_z_m, 0.0),
        area_m2=area,
        deck_breadth_m=deck,
    )
    strips.check()
    return strips


def section_table(strips: Strips) -> dict[str, np.ndarray]:
    """The ``sections`` table (column -> array): strip geometry at the design draught."""
    return {c: getattr(strips, c) for c in SECTION_COLUMNS}


def contour_table(strips: Strips, contours: SectionContours) -> dict[str, np.ndarray]:
    """The ``contours`` table (column -> array): every strip's contour from keel to deck."""
    parts = [contours.contour(i) for i in range(len(strips))]
    sizes = [z.size for z, _, _ in parts]
    return {
        "strip": np.repeat(strips.strip, sizes),
        "x_m": np.repeat(strips.x_m, sizes),
        "z_m": np.concatenate([z for z, _, _ in parts]),
        "half_breadth_m": np.concatenate([y for _, y, _ in parts]),
        "extended": np.concatenate([ext for _, _, ext in parts]).astype(int),
    }


# ------------------------------------------------------------------------------ hydrostatics
def hydrostatics(
    strips: Strips,
    contours: SectionContours,
    *,
    length_m: float,
    breadth_m: float,
    draught_m: float,
    kg_m: float,
    water_density_kg_m3: float,
    midship_section: tuple[np.ndarray, np.ndarray],
) -> dict[str, tuple[float, str]]:
    """Hydrostatics of the strip model at the design draught.

    Parameters
    ----------
    strips : Strips
        The strips (positions and widths).
    contours : SectionContours
        Their section contours.
    length_m, breadth_m, draught_m : float
        Lpp, moulded breadth and design draught, the reference dimensions of the form
        coefficients [m].
    kg_m : float
        Height of the centre of gravity above the baseline [m].
    water_density_kg_m3 : float
        Water density [kg/m^3].
    midship_section : (ndarray, ndarray)
        Heights and half-breadths of the section at Lpp/2, for the midship coefficient.

    Returns
    -------
    dict
        quantity -> (value, unit): volume, displacement, lcb_from_ap, lcb_from_midship, kb,
        cb, cw, cm, waterplane_area, lcf_from_ap, bm_l, gm_l, kg.

    Raises
    ------
    HullError
        If the hull displaces no volume at the design draught.

    Notes
    -----
    Every longitudinal integral is the midpoint sum over the strips,
    :math:`\\int f\\,dx \\approx \\sum_i f(x_i)\\,\\Delta x_i`. The longitudinal second moment of
    the waterplane is taken about the LCF, :math:`I_L = \\sum b_i (x_i - x_F)^2 \\Delta x_i`,
    and :math:`BM_L = I_L/\\nabla`, :math:`GM_L = KB + BM_L - KG`.
    """
    x, w = strips.x_m, strips.width_m
    b = np.empty_like(x)
    a = np.empty_like(x)
    mz = np.empty_like(x)
    for i in range(len(x)):
        z, y, _ = contours.contour(i)
        b[i], a[i], mz[i] = _section_integrals(z, y, draught_m)
    volume = float(np.sum(a * w))
    if volume <= 0:
        raise HullError(f"the hull has no displaced volume at the design draught {draught_m} m")
    lcb = float(np.sum(a * x * w) / volume)
    kb = float(np.sum(mz * w) / volume)
    aw = float(np.sum(b * w))
    lcf = float(np.sum(b * x * w) / aw)
    i_l = float(np.sum(b * (x - lcf) ** 2 * w))
    bm_l = i_l / volume
    _, a_mid, _ = _section_integrals(*midship_section, draught_m)
    return {
        "volume": (volume, "m^3"),
        "displacement": (water_density_kg_m3 * volume, "kg"),
        "lcb_from_ap": (lcb, "m"),
        "lcb_from_midship": (lcb - length_m / 2, "m"),
        "kb": (kb, "m"),
        "cb": (volume / (length_m * breadth_m * draught_m), "-"),
        "cw": (aw / (length_m * breadth_m), "-"),
        "cm": (a_mid / (breadth_m * draught_m), "-"),
        "waterplane_area": (aw, "m^2"),
        "lcf_from_ap": (lcf, "m"),
        "bm_l": (bm_l, "m"),
        "gm_l": (kb + bm_l - kg_m, "m"),
        "kg": (kg_m, "m"),
    }


def section_at(
    stations: list[Station], x_m: float, *, draught_m: float, depth_m: float, breadth_m: float,
    flare_extension: str = "top_slope",
) -> tuple[np.ndarray, np.ndarray]:
    """Contour (heights [m], half-breadths [m]) of the hull interpolated at one position ``x_m`` [m], as for a strip."""
    z_grid = height_grid(stations, draught_m=draught_m, depth_m=depth_m)
    xs = np.array([s.x_m for s in stations])
    j = int(np.clip(np.searchsorted(xs, x_m, side="right") - 1, 0, len(xs) - 2))
    wgt = (x_m - xs[j]) / (xs[j + 1] - xs[j])
    p0, _ = _station_profile(stations[j], z_grid, rule=flare_extension, max_half_breadth_m=breadth_m / 2)
    p1, _ = _station_profile(stations[j + 1], z_grid, rule=flare_extension, max_half_breadth_m=breadth_m / 2)
    keel = (1 - wgt) * stations[j].keel_z_m + wgt * stations[j + 1].keel_z_m
    half = (1 - wgt) * p0 + wgt * p1
    half[z_grid < keel - 1e-12] = 0.0
    z, y, _ = _contour(z_grid, half, keel)
    return z, y


# ------------------------------------------------------------------------------ mass
def strip_model(stations: list[Station], ship: Mapping, *, n_strips: int, flare_extension: str):
    """The strips, contours and hydrostatics of a hull from its stations and the ``ship`` config section.

    Returns
    -------
    strips : Strips
    contours : SectionContours
    hydrostatics : dict
        :func:`hydrostatics` of the strip model at the design draught.
    """
    dims = dict(draught_m=ship["draught_m"], depth_m=ship["depth_m"], breadth_m=ship["breadth_m"])
    strips, contours = build_strips(stations, n_strips=n_strips, flare_extension=flare_extension, **dims)
    hs = hydrostatics(
        strips,
        contours,
        length_m=ship["length_m"],
        breadth_m=ship["breadth_m"],
        draught_m=ship["draught_m"],
        kg_m=ship["kg_m"],
        water_density_kg_m3=ship["water_density_kg_m3"],
        midship_section=section_at(stations, ship["length_m"] / 2, flare_extension=flare_extension, **dims),
    )
    return strips, contours, hs


def trapezoidal_mass_basis(x_m: np.ndarray, length_m: float, *, x_aft_m=None, x_fore_m=None) -> np.ndarray:
    """Basis functions of the study's weight distribution, shape (3, n).

    The distribution is constant from SS2.5 to SS7.5 and linear from there to an ordinate at
    the AP and one at the FP: m(x) = m_AP phi_AP(x) + m_mid phi_mid(x) + m_FP phi_FP(x), and,
    as the study's, zero outside the perpendiculars (no weight over the stern overhang).

    Parameters
    ----------
    x_m : ndarray
        Positions from the AP [m]: the functions' values there.
    length_m : float
        Lpp [m].
    x_aft_m, x_fore_m : ndarray, optional
        Strip boundaries [m]: the mean of each function over its strip instead (the integral over
        the part of the strip between AP and FP divided by the strip's width; exact, the
        functions being linear between 0, L/4, 3L/4 and L). A strip that reaches aft of the AP
        carries only the weight of its part forward of it.
    """
    if x_aft_m is not None:
        lo = np.maximum(np.asarray(x_aft_m, float), 0.0)
        hi = np.minimum(np.asarray(x_fore_m, float), length_m)
        kinks = np.array([0.25, 0.75]) * length_m
        out = np.zeros((3, lo.size))
        for i, (a, b) in enumerate(zip(lo, hi)):
            if b > a:
                pts = np.concatenate([[a], kinks[(kinks > a) & (kinks < b)], [b]])
                out[:, i] = _trapezoid(trapezoidal_mass_basis(pts, length_m), pts, axis=1)
        return out / (np.asarray(x_fore_m, float) - np.asarray(x_aft_m, float))
    a, f = 0.25 * length_m, 0.75 * length_m
    x = np.asarray(x_m, float)
    inside = (x >= 0.0) & (x <= length_m)
    phi_ap = np.where(inside & (x < a), 1.0 - x / a, 0.0)
    phi_fp = np.where(inside & (x > f), (x - f) / (length_m - f), 0.0)
    phi_mid = np.where(inside, 1.0 - phi_ap - phi_fp, 0.0)
    return np.vstack([phi_ap, phi_mid, phi_fp])


def solve_trapezoidal_mass(
    x_m: np.ndarray,
    width_m: np.ndarray,
    *,
    length_m: float,
    mass_kg: float,
    lcg_m: float,
    gyradius_m: float,
    x_aft_m=None,
    x_fore_m=None,
) -> np.ndarray:
    """Ordinates (m_AP, m_mid, m_FP) of the trapezoidal weight distribution [kg/m].

    With the strip boundaries ``x_aft_m``, ``x_fore_m`` the strips carry the mean of the
    distribution over their part between AP and FP (:func:`trapezoidal_mass_basis`), else its
    value at their centres.

    Solves the three linear conditions, in the strip quadrature,

    .. math::
        \\sum m_i \\Delta x_i = \\Delta,\\quad
        \\sum m_i x_i \\Delta x_i = \\Delta\\,x_G,\\quad
        \\sum m_i (x_i - x_G)^2 \\Delta x_i = \\Delta\\,k_{yy}^2

    Raises
    ------
    HullError
        If an ordinate comes out negative: no trapezoidal distribution has that LCG and
        gyradius.
    """
    phi = trapezoidal_mass_basis(x_m, length_m, x_aft_m=x_aft_m, x_fore_m=x_fore_m)
    a = np.vstack(
        [
            (phi * width_m).sum(axis=1),
            (phi * x_m * width_m).sum(axis=1),
            (phi * (x_m - lcg_m) ** 2 * width_m).sum(axis=1),
        ]
    )
    rhs = np.array([mass_kg, mass_kg * lcg_m, mass_kg * gyradius_m**2])
    ordinates = np.linalg.solve(a, rhs)
    m = ordinates @ phi
    if np.any(ordinates < 0) or np.any(m < 0):
        raise HullError(
            f"'ship.pitch_gyradius_over_length' = {gyradius_m / length_m:.4g}: the trapezoidal weight "
            f"distribution with that gyradius and LCG {lcg_m:.3f} m has negative ordinates "
            f"(AP, midbody, FP) = {np.round(ordinates / 1e3, 2)} t/m; expected a gyradius that gives "
            "non-negative ordinates"
        )
    return ordinates


def trapezoidal_mass(strips: Strips, *, length_m: float, mass_kg: float, lcg_m: float, gyradius_m: float):
    """The study's trapezoidal weight distribution on the strips: its ordinates (m_AP, m_mid, m_FP)
    and the mass per unit length of every strip [kg/m], the mean over the strip's part between AP
    and FP (:func:`solve_trapezoidal_mass` with the strip boundaries)."""
    edges = dict(x_aft_m=strips.x_aft_m, x_fore_m=strips.x_fore_m)
    ordinates = solve_trapezoidal_mass(strips.x_m, strips.width_m, length_m=length_m, mass_kg=mass_kg, lcg_m=lcg_m,
                                       gyradius_m=gyradius_m, **edges)
    return ordinates, ordinates @ trapezoidal_mass_basis(strips.x_m, length_m, **edges)


def mass_properties(x_m: np.ndarray, width_m: np.ndarray, mass_kg_m: np.ndarray) -> dict[str, float]:
    """Total mass [kg], LCG from AP [m] and pitch gyradius about the CG [m] in the strip quadrature."""
    total = float(np.sum(mass_kg_m * width_m))
    lcg = float(np.sum(mass_kg_m * x_m * width_m) / total)
    k = float(np.sqrt(np.sum(mass_kg_m * (x_m - lcg) ** 2 * width_m) / total))
    return {"mass": total, "lcg": lcg, "gyradius": k}


def distribution_on_strips(
    distribution: Mapping[str, object], x_m: np.ndarray, *, source: str
) -> dict[str, np.ndarray]:
    """A distribution along the hull interpolated linearly at the strip centres.

    Parameters
    ----------
    distribution : mapping
        ``x_m`` [m], increasing, and value columns (as :func:`twostep.offsets.read_distribution`
        gives them).
    x_m : ndarray
        Strip centres [m]; the distribution must cover them.
    source : str
        Where the distribution comes from (``mass file ...``), for the message.

    Returns
    -------
    dict
        ``x_m`` (the strip centres) and each value column at the strip centres.

    Raises
    ------
    HullError
        If the distribution does not cover the strip centres.
    """
    xd = np.asarray(distribution["x_m"], dtype=float)
    lo, hi = xd[0], xd[-1]
    if lo > x_m.min() + 1e-9 or hi < x_m.max() - 1e-9:
        raise HullError(
            f"{source}: x_m covers {lo} to {hi} m; expected it to cover the strip centres "
            f"{x_m.min():.3f} to {x_m.max():.3f} m"
        )
    out = {"x_m": x_m}
    for c, values in distribution.items():
        if c != "x_m":
            out[c] = np.interp(x_m, xd, np.asarray(values, dtype=float))
    return out


# ------------------------------------------------------------------------------ stiffness
def default_stiffness(
    x_m: np.ndarray,
    *,
    length_m: float,
    youngs_modulus_pa: float,
    midship_inertia_m4: float,
    midship_shear_area_m2: float,
    stiffness_end_fraction: float,
    stiffness_parallel_from_x_over_l: float,
    stiffness_parallel_to_x_over_l: float,
) -> tuple[np.ndarray, np.ndarray]:
    """Parametric hull-girder stiffness: EI(x) [N m^2] and effective shear area (kappa A)(x) [m^2].

    Both are constant over the midbody ``[from, to] * L`` and fall linearly to
    ``stiffness_end_fraction`` of the midship value at the AP and at the FP (held constant
    beyond them).
    """
    xi = np.asarray(x_m, float) / length_m
    a, f, e = stiffness_parallel_from_x_over_l, stiffness_parallel_to_x_over_l, stiffness_end_fraction
    shape = np.ones_like(xi)
    aft = xi < a
    fore = xi > f
    shape[aft] = e + (1 - e) * np.clip(xi[aft], 0, None) / a if a > 0 else 1.0
    shape[fore] = e + (1 - e) * np.clip(1 - xi[fore], 0, None) / (1 - f) if f < 1 else 1.0
    return youngs_modulus_pa * midship_inertia_m4 * shape, midship_shear_area_m2 * shape
