"""Stage ``hull`` (once per run): offsets to strips, section contours, hydrostatics, mass and stiffness.

Reads the offsets (``ship.offsets_csv``, the embedded S175 if null) and, where the config names
them, the user mass and stiffness distributions (``hull.mass_csv``, ``hull.stiffness_csv``);
the files are read and checked by :mod:`twostep.offsets`. Writes ``sections.csv``,
``contours.csv``, ``hydrostatics.csv``, ``mass.csv`` and ``stiffness.csv``, all or none. The
physics is in :mod:`twostep.hull`.
"""

from __future__ import annotations

import logging

import numpy as np

from twostep import hull, io
from twostep.config import offsets_file
from twostep.offsets import HullError, read_mass_csv, read_offsets, read_stiffness_csv
from twostep.stages import Paths, main
from twostep.strips import Strips

log = logging.getLogger(__name__)


def _stiffness_params(p: dict) -> dict:
    """The keys of the ``hull`` section that :func:`twostep.hull.default_stiffness` takes."""
    keys = (
        "youngs_modulus_pa", "midship_inertia_m4", "midship_shear_area_m2", "stiffness_end_fraction",
        "stiffness_parallel_from_x_over_l", "stiffness_parallel_to_x_over_l",
    )
    return {k: p[k] for k in keys}


def mass_distribution(ship: dict, p: dict, strips: Strips, hs: dict) -> np.ndarray:
    """Mass per unit length at every strip [kg/m]: the trapezoidal one, or ``hull.mass_csv``'s.

    Raises
    ------
    HullError
        If the trapezoidal distribution has negative ordinates, or the user distribution does not
        float the ship at the design draught (mass within 5 % of the displacement, LCG within
        1 % of L of the LCB).
    """
    x, w = strips.x_m, strips.width_m
    length = ship["length_m"]
    disp, lcb = hs["displacement"][0], hs["lcb_from_ap"][0]
    k_target = ship["pitch_gyradius_over_length"] * length
    mass_csv = p["mass_csv"]
    if mass_csv is None:
        ords = hull.solve_trapezoidal_mass(x, w, length_m=length, mass_kg=disp, lcg_m=lcb, gyradius_m=k_target)
        mass = ords @ hull.trapezoidal_mass_basis(x, length)
        log.info("trapezoidal mass ordinates: AP %.2f t/m, SS2.5-SS7.5 %.2f t/m, FP %.2f t/m", *(ords / 1e3))
    else:
        mass = hull.distribution_on_strips(read_mass_csv(mass_csv), x, source=f"mass file {mass_csv}")["mass_kg_m"]
    props = hull.mass_properties(x, w, mass)
    log.info(
        "mass %.6g kg (displacement %.6g kg), LCG %.4f m (LCB %.4f m), gyradius %.4f m (target %.4f m)",
        props["mass"], disp, props["lcg"], lcb, props["gyradius"], k_target,
    )
    if mass_csv is not None:
        dm = props["mass"] / disp - 1
        if abs(dm) > 0.05 or abs(props["lcg"] - lcb) > 0.01 * length:
            raise HullError(
                f"'hull.mass_csv' = {mass_csv!r}: total mass {props['mass']:.6g} kg and LCG {props['lcg']:.3f} m; "
                f"expected the displacement {disp:.6g} kg within 5 % and the LCB {lcb:.3f} m within 1 % of L "
                "(the ship floats at the design draught)"
            )
        if abs(dm) > 0.005:
            log.warning("user mass differs from the displacement by %.2f %%", 100 * dm)
    return mass


def stiffness_distribution(ship: dict, p: dict, x_m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """EI [N m^2] and shear area [m^2] at the strip centres: the parametric ones, or ``hull.stiffness_csv``'s.

    Raises
    ------
    HullError
        If the user distribution is not positive at every strip.
    """
    path = p["stiffness_csv"]
    if path is None:
        ei, shear = hull.default_stiffness(x_m, length_m=ship["length_m"], **_stiffness_params(p))
    else:
        st = hull.distribution_on_strips(read_stiffness_csv(path), x_m, source=f"stiffness file {path}")
        ei, shear = st["ei_nm2"], st["shear_area_m2"]
        if np.any(ei <= 0) or np.any(shear <= 0):
            raise HullError(f"'hull.stiffness_csv' = {path!r}: expected ei_nm2 and shear_area_m2 > 0 at every strip")
    mid = ship["length_m"] / 2
    log.info("midship EI %.4g N m^2, shear area %.4g m^2", float(np.interp(mid, x_m, ei)), float(np.interp(mid, x_m, shear)))
    return ei, shear


def run(params: dict, paths: Paths, cases: dict) -> None:
    """The hull stage: read the offsets, build the strips, write the five hull tables.

    ``params`` holds the whole ``ship`` and ``hull`` sections; ``cases`` is not used. Nothing is
    written unless every input is valid.
    """
    ship, p = params["ship"], params["hull"]
    offsets = offsets_file({"ship": ship})
    stations = read_offsets(offsets, draught_m=ship["draught_m"])
    log.info("offsets %s: %d stations from x = %.3f to %.3f m", offsets, len(stations), stations[0].x_m, stations[-1].x_m)
    strips, contours, hs = hull.strip_model(stations, ship, n_strips=p["n_strips"], flare_extension=p["flare_extension"])
    log.info(
        "%d strips of %.3f m; sections extended to the deck at %.2f m by rule %r",
        p["n_strips"], strips.width_m[0], ship["depth_m"], p["flare_extension"],
    )
    for q, (v, u) in hs.items():
        log.info("hydrostatics: %s = %.6g %s", q, v, u)
    mass = mass_distribution(ship, p, strips, hs)
    ei, shear = stiffness_distribution(ship, p, strips.x_m)
    n = len(strips)
    tables = {
        "sections": hull.section_table(strips),
        "contours": hull.contour_table(strips, contours),
        "hydrostatics": {
            "quantity": np.array(list(hs), dtype=object),
            "value": np.array([v for v, _ in hs.values()], dtype=float),
            "unit": np.array([u for _, u in hs.values()], dtype=object),
        },
        "mass": {"strip": strips.strip, "x_m": strips.x_m, "mass_kg_m": mass},
        "stiffness": {
            "strip": strips.strip,
            "x_m": strips.x_m,
            "ei_nm2": ei,
            "shear_area_m2": shear,
            "shear_modulus_pa": np.full(n, p["shear_modulus_pa"]),
        },
    }
    io.write_tables({key: (table, paths.output(key)) for key, table in tables.items()})


if __name__ == "__main__":
    raise SystemExit(main("hull"))
