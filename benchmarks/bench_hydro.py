"""Time the hydro stage on the S175: sectional coefficients and the impact added-mass table.

Builds the 40 S175 strips with the hull stage's functions (no files read or written), then times,
on one core (run with OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 to be sure):

* the conformal mapping of every strip,
* the Ursell-Tasai coefficients of every strip over the default frequency grid,
* the impact added-mass table (every strip, the default number of immersions).

Usage::

    OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/bench_hydro.py [--repeat 3]
"""

from __future__ import annotations

import argparse
import logging
import time

from twostep import hull
from twostep.config import embedded_offsets, schema_defaults
from twostep.mapping import map_section
from twostep.multipole import heave_coefficients
from twostep.offsets import read_offsets
from twostep.stages.hydro import frequency_grid, impact_table, sectional_coefficients, strip_contours

DEFAULTS = schema_defaults("hydro")
SHIP = schema_defaults("ship")


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3, help="best of this many runs")
    parser.add_argument("--n-strips", type=int, default=40)
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.ERROR)
    stations = read_offsets(embedded_offsets(), draught_m=SHIP["draught_m"])
    strips, contours = hull.build_strips(
        stations, n_strips=args.n_strips, draught_m=SHIP["draught_m"], depth_m=SHIP["depth_m"],
        breadth_m=SHIP["breadth_m"],
    )
    shapes = strip_contours(hull.contour_table(strips, contours))
    omega = frequency_grid(DEFAULTS["omega_min_rad_s"], DEFAULTS["omega_max_rad_s"], DEFAULTS["n_omega"])
    rho = SHIP["water_density_kg_m3"]

    def best(fn):
        times = []
        for _ in range(args.repeat):
            t0 = time.perf_counter()
            out = fn()
            times.append(time.perf_counter() - t0)
        return min(times), out

    t_map, maps = best(
        lambda: [map_section(*shapes[s], SHIP["draught_m"], n_terms=DEFAULTS["mapping_terms"]) for s in sorted(shapes)]
    )
    t_coef, _ = best(lambda: [heave_coefficients(m.scale_m, m.coefficients, omega, rho_kg_m3=rho) for m in maps])
    t_table, _ = best(
        lambda: sectional_coefficients(
            strips, shapes, omega_rad_s=omega, draught_m=SHIP["draught_m"], rho_kg_m3=rho, mapping_terms=DEFAULTS["mapping_terms"]
        )
    )
    t_imp, _ = best(
        lambda: impact_table(strips, shapes, depth_m=SHIP["depth_m"], rho_kg_m3=rho, n_draughts=DEFAULTS["n_impact_draughts"])
    )
    n = len(shapes)
    print(f"S175, {n} strips, {omega.size} frequencies, {DEFAULTS['n_impact_draughts']} immersions (best of {args.repeat})")
    print(f"  conformal mapping, all strips          {t_map:7.3f} s")
    print(f"  Ursell-Tasai coefficients, all strips  {t_coef:7.3f} s")
    print(f"  sectional_coefficients table (both)    {t_table:7.3f} s   (target < 2 s)")
    print(f"  impact_added_mass table                {t_imp:7.3f} s   (target < 2 s)")
    print(f"  per strip: coefficients {1e3 * t_coef / n:.1f} ms, impact {1e3 * t_imp / n:.1f} ms")


if __name__ == "__main__":
    main()
