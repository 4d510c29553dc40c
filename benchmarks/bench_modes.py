"""Time of the modes stage (twostep.stages.modes) on the default mesh.

Builds S175-like strip tables (40 strips, trapezoidal mass, tapered stiffness, a smooth
stand-in for the added mass) in a temporary folder, runs the stage through
``twostep.stages.run_stage`` with the schema's default ``modes`` settings a few times, and
prints the best and median wall times, and the time of the bare eigen-solution for 60, 120
and 240 elements.

    .venv/bin/python benchmarks/bench_modes.py
"""

from __future__ import annotations

import logging
import math
import statistics
import tempfile
import time
from pathlib import Path

import numpy as np

from twostep import beam, io
from twostep.config import schema_defaults
from twostep.stages import Paths, run_stage


def write_inputs(paths: Paths) -> None:
    n = 40
    edges = np.linspace(-1.66, 175.0, n + 1)
    xc = 0.5 * (edges[1:] + edges[:-1])
    xi = xc / 175.0
    shape = np.interp(xi, [0.0, 0.25, 0.75, 1.0], [0.45, 1.0, 1.0, 0.35])
    mass = 24.6e6 / np.trapezoid(shape, xc) * shape
    taper = np.interp(xi, [0.0, 0.3, 0.7, 1.0], [0.2, 1.0, 1.0, 0.2])
    breadth = 25.4 * np.clip(1.0 - np.abs(2 * xi - 1.0) ** 3, 0.1, 1.0)
    strips = np.arange(n)
    full = np.ones(n)
    d = np.linspace(0.2, 15.4, 80)
    m_inf = np.array([1025 * math.pi * breadth[s] ** 2 / 8 * min(dd / 9.5, 1.5) for s in strips for dd in d])
    io.write_tables({
        "sections": (
            {"strip": strips, "x_m": xc, "x_aft_m": edges[:-1], "x_fore_m": edges[1:], "keel_z_m": 0.0 * full,
             "breadth_m": breadth, "draught_m": 9.5 * full, "area_m2": 0.9 * breadth * 9.5, "deck_breadth_m": breadth},
            paths.output("sections"),
        ),
        "mass": ({"strip": strips, "x_m": xc, "mass_kg_m": mass}, paths.output("mass")),
        "stiffness": (
            {"strip": strips, "x_m": xc, "ei_nm2": 2.06e11 * 60 * taper, "shear_area_m2": taper,
             "shear_modulus_pa": 7.9e10 * full},
            paths.output("stiffness"),
        ),
        "impact_added_mass": (
            {"strip": np.repeat(strips, d.size), "x_m": np.repeat(xc, d.size), "draught_m": np.tile(d, n),
             "breadth_m": np.repeat(breadth, d.size), "m_inf_kg_m": m_inf, "dm_inf_dd_kg_m2": 0.0 * m_inf},
            paths.output("impact_added_mass"),
        ),
    })


def main(repeat: int = 7) -> None:
    modes = schema_defaults("modes")
    params = {"modes": modes, "ship": {"depth_m": 15.4}}
    with tempfile.TemporaryDirectory() as tmp:
        paths = Paths(Path(tmp))
        write_inputs(paths)
        times = []
        for _ in range(repeat):
            t0 = time.perf_counter()
            run_stage("modes", params, paths, {})
            times.append(time.perf_counter() - t0)
            logging.disable(logging.INFO)  # the stage's log once
        logging.disable(logging.NOTSET)
        print(f"modes stage (run_stage, default mesh {modes['n_elements']} elements, dry + wet, I/O included): "
              f"best {min(times) * 1e3:.1f} ms, median {statistics.median(times) * 1e3:.1f} ms over {repeat} runs")
        freq = io.read_frame(paths.output("mode_frequencies"), "mode_frequencies")
        print(freq[["mode", "name", "dry_hz", "wet_hz"]].to_string(index=False))
    edges = np.linspace(0.0, 175.0, 41)
    for n in (60, 120, 240):
        t = []
        for _ in range(repeat):
            t0 = time.perf_counter()
            beam.free_free_modes(
                edges, 1.4e5, 1.2e13, 7.9e10, rotary_kg_m=2.8e6, n_elements=n, n_elastic_modes=modes["n_elastic_modes"]
            )
            t.append(time.perf_counter() - t0)
        print(f"free_free_modes, {n:4d} elements: best {min(t) * 1e3:.1f} ms")


if __name__ == "__main__":
    main()
