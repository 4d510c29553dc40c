"""The hydro stage: sectional heave coefficients and impact added mass of every strip.

Reads the hull stage's ``sections`` and ``contours`` tables; maps every strip's section below the
design waterline (:mod:`twostep.mapping`), solves its heave radiation problem over the frequency
grid (:mod:`twostep.multipole`) and tabulates its infinite-frequency added mass against the
immersion from the keel to the deck (:mod:`twostep.impact`); writes ``sectional_coefficients`` and
``impact_added_mass``. Without Snakemake::

    python -m twostep.stages.hydro --config config.yaml [--root DIR]
"""

from __future__ import annotations

import logging
from typing import Mapping

import numpy as np

from twostep import io
from twostep.impact import N_PANELS, impact_added_mass
from twostep.mapping import SectionError, map_section
from twostep.multipole import heave_coefficients
from twostep.stages import Paths, main
from twostep.strips import Strips

log = logging.getLogger(__name__)

#: Below this local draught [m] a section is treated as emerged (zero coefficients).
MIN_DRAUGHT_M = 1e-3


def strip_contours(contours: Mapping[str, np.ndarray]) -> dict[int, tuple[np.ndarray, np.ndarray]]:
    """The contour of every strip of a ``contours`` table: strip -> (half-breadths, heights) [m].

    The points of a strip keep their order in the table, sorted (stably) by height.
    """
    strip = np.asarray(contours["strip"]).astype(int)
    y = np.asarray(contours["half_breadth_m"], dtype=float)
    z = np.asarray(contours["z_m"], dtype=float)
    out = {}
    for s in np.unique(strip):
        idx = np.flatnonzero(strip == s)
        idx = idx[np.argsort(z[idx], kind="stable")]
        out[int(s)] = (y[idx], z[idx])
    return out


def frequency_grid(omega_min_rad_s: float, omega_max_rad_s: float, n_omega: int) -> np.ndarray:
    """The frequency grid of the sectional coefficients: n_omega points, equally spaced [rad/s]."""
    if not 0 < omega_min_rad_s < omega_max_rad_s:
        raise ValueError(
            f"'hydro.omega_min_rad_s' = {omega_min_rad_s!r}: expected 0 < omega_min < "
            f"'hydro.omega_max_rad_s' = {omega_max_rad_s!r}"
        )
    return np.linspace(omega_min_rad_s, omega_max_rad_s, int(n_omega))


def _long_table(key: str, blocks: list[dict]) -> dict[str, np.ndarray]:
    """The per-strip column blocks joined into one table in the documented column order."""
    return {c: np.concatenate([b[c] for b in blocks]) for c in io.columns(key)}


def sectional_coefficients(
    strips: Strips,
    shapes: Mapping[int, tuple[np.ndarray, np.ndarray]],
    *,
    omega_rad_s: np.ndarray,
    draught_m: float,
    rho_kg_m3: float,
    mapping_terms: int,
) -> dict[str, np.ndarray]:
    """The ``sectional_coefficients`` table: a33, b33 and amplitude ratio of every strip and frequency.

    Parameters
    ----------
    strips : Strips
        The strip model.
    shapes : mapping
        Strip -> contour (half-breadths, heights above the baseline) [m], see :func:`strip_contours`.
    omega_rad_s : ndarray
        Frequencies [rad/s].
    draught_m : float
        Design draught (height of the waterline above the baseline) [m].
    rho_kg_m3 : float
        Water density [kg/m^3].
    mapping_terms : int
        Odd coefficients of the close-fit mapping [-].

    Returns
    -------
    dict
        Column name -> array, one row per strip and frequency. Strips whose keel is above the
        waterline (local draught below 1 mm) get zeros.
    """
    n = omega_rad_s.size
    blocks = []
    for strip, x in zip(strips.strip, strips.x_m):
        strip = int(strip)
        if strip not in shapes:
            raise SectionError(f"strip {strip} of the sections table has no contour")
        y, z = shapes[strip]
        if draught_m - z.min() < MIN_DRAUGHT_M:
            a33 = b33 = amp = np.zeros(n)
        else:
            mp = map_section(y, z, draught_m, n_terms=mapping_terms, name=f"strip {strip} (x = {x:.2f} m)")
            a33, b33, amp = heave_coefficients(mp.scale_m, mp.coefficients, omega_rad_s, rho_kg_m3=rho_kg_m3)
        blocks.append({
            "strip": np.full(n, strip), "x_m": np.full(n, float(x)), "omega_rad_s": omega_rad_s,
            "a33_kg_m": a33, "b33_kg_m_s": b33, "amplitude_ratio": amp,
        })
    return _long_table("sectional_coefficients", blocks)


def impact_table(
    strips: Strips,
    shapes: Mapping[int, tuple[np.ndarray, np.ndarray]],
    *,
    depth_m: float,
    rho_kg_m3: float,
    n_draughts: int,
    n_panels: int = N_PANELS,
) -> dict[str, np.ndarray]:
    """The ``impact_added_mass`` table: m_inf and dm_inf/dd of every strip at n_draughts immersions.

    Parameters
    ----------
    strips : Strips
        The strip model.
    shapes : mapping
        Strip -> contour (half-breadths, heights above the baseline) [m], see :func:`strip_contours`.
    depth_m : float
        Height of the deck above the baseline [m].
    rho_kg_m3 : float
        Water density [kg/m^3].
    n_draughts : int
        Immersions per strip [-].
    n_panels : int
        Panels on the immersed half contour [-].

    Returns
    -------
    dict
        Column name -> array, one row per strip and immersion. The immersions run from 0 at the
        strip's keel to the deck, equally spaced; a strip with no hull below the deck gets zeros.
    """
    blocks = []
    for strip, x in zip(strips.strip, strips.x_m):
        strip = int(strip)
        y, z = shapes[strip]
        span = depth_m - z.min()
        if span <= 0:  # no hull below the deck: nothing can be immersed
            d = breadth = m = dm = np.zeros(n_draughts)
        else:
            d = np.linspace(0.0, span, n_draughts)
            breadth, m, dm = impact_added_mass(y, z, draughts_m=d, rho_kg_m3=rho_kg_m3, n_panels=n_panels)
        blocks.append({
            "strip": np.full(n_draughts, strip), "x_m": np.full(n_draughts, float(x)), "draught_m": d,
            "breadth_m": breadth, "m_inf_kg_m": m, "dm_inf_dd_kg_m2": dm,
        })
    return _long_table("impact_added_mass", blocks)


def run(params: dict, paths: Paths, cases: dict) -> None:
    """The hydro stage: sectional coefficients and impact added mass of every strip.

    Parameters
    ----------
    params : dict
        ``hydro``: ``mapping_terms``, ``omega_min_rad_s``, ``omega_max_rad_s``, ``n_omega``,
        ``n_impact_draughts``; ``ship``: ``draught_m``, ``depth_m``, ``water_density_kg_m3``
        (:func:`twostep.stages.stage_params`).
    paths : Paths
        Reads ``sections`` and ``contours``, writes ``sectional_coefficients`` and ``impact_added_mass``.
    cases : dict
        Not used (the stage runs once for every case).
    """
    hydro, ship = params["hydro"], params["ship"]
    strips = Strips.from_columns(io.read_table(paths.input("sections"), "sections"))
    shapes = strip_contours(io.read_table(paths.input("contours"), "contours"))
    omega = frequency_grid(hydro["omega_min_rad_s"], hydro["omega_max_rad_s"], hydro["n_omega"])
    rho = float(ship["water_density_kg_m3"])
    n_draughts = int(hydro["n_impact_draughts"])
    coeffs = sectional_coefficients(
        strips, shapes, omega_rad_s=omega, draught_m=float(ship["draught_m"]), rho_kg_m3=rho,
        mapping_terms=int(hydro["mapping_terms"]),
    )
    impact = impact_table(strips, shapes, depth_m=float(ship["depth_m"]), rho_kg_m3=rho, n_draughts=n_draughts)
    io.write_tables({
        "sectional_coefficients": (coeffs, paths.output("sectional_coefficients")),
        "impact_added_mass": (impact, paths.output("impact_added_mass")),
    })
    log.info("sectional coefficients: %d strips x %d frequencies", len(strips), omega.size)
    log.info("impact added mass: %d strips x %d immersions", len(strips), n_draughts)


if __name__ == "__main__":
    raise SystemExit(main("hydro"))
