"""The modes stage: dry and wet vertical modes of the hull girder, and the wet mass they are computed with.

Reads the hull stage's ``sections``, ``mass`` and ``stiffness`` tables and the hydro stage's
``impact_added_mass`` table; builds the free–free Timoshenko (or Euler–Bernoulli) beam over the
strips (:mod:`twostep.beam`), with the infinite-frequency added mass at the still waterline times
``modes.added_mass_factor`` for the wet modes; writes ``mode_frequencies``, ``mode_shapes`` and
``wet_mass`` (the whipping stage's force summation takes the inertia of that same mass). Without
Snakemake::

    python -m twostep.stages.modes --config config.yaml [--root DIR]
"""

from __future__ import annotations

import logging
from typing import Mapping

import numpy as np

from twostep import beam, io
from twostep.stages import Paths, main
from twostep.strips import Strips

log = logging.getLogger(__name__)


def per_strip(table: Mapping[str, np.ndarray], strips: Strips, name: str, columns: tuple[str, ...]) -> dict[str, np.ndarray]:
    """Columns of a one-row-per-strip ``table`` (``mass``, ``stiffness``) in the order of ``strips``.

    Raises
    ------
    ValueError
        If the table's strips differ from the sections' or a strip's ``x_m`` differs from the
        sections' by more than 1e-6 of the hull extent.
    """
    got = np.asarray(table["strip"]).astype(int)
    if sorted(got.tolist()) != strips.strip.tolist():
        raise ValueError(f"{name} table: strips {sorted(got.tolist())} differ from the sections' {strips.strip.tolist()}")
    row = {int(s): i for i, s in enumerate(got)}
    order = np.array([row[int(s)] for s in strips.strip], dtype=int)
    x = np.asarray(table["x_m"], float)[order]
    dx = np.abs(x - strips.x_m)
    if np.any(dx > 1e-6 * max(1.0, float(np.ptp(strips.x_fore_m)))):
        i = int(np.argmax(dx))
        raise ValueError(f"{name} table: strip {strips.strip[i]} at x_m = {x[i]!r}, the sections at {strips.x_m[i]!r}")
    return {c: np.asarray(table[c], float)[order] for c in columns}


def immersion_tables(impact: Mapping[str, np.ndarray], strips: Strips) -> tuple[list[np.ndarray], list[np.ndarray]]:
    """Every strip's rows of the ``impact_added_mass`` table: immersions [m] and m∞ [kg/m], in table order.

    A strip without rows gets empty arrays (:func:`twostep.beam.added_mass_at_draught` refuses it
    if it is below the waterline).
    """
    strip = np.asarray(impact["strip"]).astype(int)
    d = np.asarray(impact["draught_m"], float)
    m = np.asarray(impact["m_inf_kg_m"], float)
    rows = [np.flatnonzero(strip == s) for s in strips.strip]
    return [d[r] for r in rows], [m[r] for r in rows]


def frequency_table(dry: beam.Modes, wet: beam.Modes) -> dict[str, np.ndarray]:
    """The ``mode_frequencies`` table of the dry and wet modes."""
    n = len(wet.omega_rad_s)
    return {
        "mode": np.arange(n),
        "name": np.array(beam.mode_names(n - 2), dtype=object),
        "dry_hz": dry.frequency_hz,
        "wet_hz": wet.frequency_hz,
        "generalised_mass_kg": wet.generalised_mass_kg,
        "generalised_stiffness_n_m": wet.generalised_stiffness_n_m,
    }


def shape_table(wet: beam.Modes) -> dict[str, np.ndarray]:
    """The ``mode_shapes`` table of the wet modes: one row per mode and FE node."""
    n, nx = len(wet.omega_rad_s), len(wet.node_x_m)
    return {
        "x_m": np.tile(wet.node_x_m, n),
        "mode": np.repeat(np.arange(n), nx),
        "deflection_m": wet.deflection_m.ravel(),
        "rotation_rad": wet.rotation_rad.ravel(),
        "bending_moment_nm": wet.bending_moment_nm.ravel(),
        "shear_force_n": wet.shear_force_n.ravel(),
    }


def _log_modes(dry: beam.Modes, wet: beam.Modes) -> None:
    names = beam.mode_names(len(wet.omega_rad_s) - 2)
    for r, (k, nn) in enumerate(zip(names, wet.node_counts)):
        if r >= 2 and nn != r:
            log.warning("wet mode %d (%s) has %d nodes along the hull", r, k, nn)
    for r, k in enumerate(names):
        log.info("mode %d %-7s dry %.4f Hz  wet %.4f Hz", r, k, dry.frequency_hz[r], wet.frequency_hz[r])


def run(params: dict, paths: Paths, cases: dict) -> None:
    """The modes stage: dry and wet hull-girder modes and the wet mass.

    Parameters
    ----------
    params : dict
        ``modes``: every key of the section (``beam``, ``n_elements``, ``n_elastic_modes``,
        ``added_mass_factor``, ``section_gyradius_over_depth``); ``ship``: ``depth_m``
        (:func:`twostep.stages.stage_params`).
    paths : Paths
        Reads ``sections``, ``mass``, ``stiffness``, ``impact_added_mass``; writes
        ``mode_frequencies``, ``mode_shapes``, ``wet_mass``.
    cases : dict
        Not used (the stage runs once for every case).
    """
    modes = params["modes"]
    strips = Strips.from_columns(io.read_table(paths.input("sections"), "sections"))
    mass = per_strip(io.read_table(paths.input("mass"), "mass"), strips, "mass", ("mass_kg_m",))
    stiff = per_strip(
        io.read_table(paths.input("stiffness"), "stiffness"), strips, "stiffness",
        ("ei_nm2", "shear_area_m2", "shear_modulus_pa"),
    )
    girder = beam.hull_girder(
        strips, mass["mass_kg_m"], stiff["ei_nm2"], stiff["shear_area_m2"] * stiff["shear_modulus_pa"]
    )
    immersion, m_inf_table = immersion_tables(io.read_table(paths.input("impact_added_mass"), "impact_added_mass"), strips)
    m_inf = beam.added_mass_at_draught(girder["draught_m"], immersion, m_inf_table, strips=girder["strip"])
    dry, wet = beam.hull_modes(girder, m_inf, modes=modes, depth_m=float(params["ship"]["depth_m"]))
    added, wet_kg_m = beam.wet_mass(girder["mass_kg_m"], m_inf, modes["added_mass_factor"])
    _log_modes(dry, wet)
    wet_table = {
        "strip": girder["strip"], "x_m": strips.x_m, "mass_kg_m": girder["mass_kg_m"],
        "added_mass_kg_m": added, "wet_mass_kg_m": wet_kg_m,
    }
    io.write_tables({
        "mode_frequencies": (frequency_table(dry, wet), paths.output("mode_frequencies")),
        "mode_shapes": (shape_table(wet), paths.output("mode_shapes")),
        "wet_mass": (wet_table, paths.output("wet_mass")),
    })


if __name__ == "__main__":
    raise SystemExit(main("modes"))
