"""Compute time of one 3-hour realization of the S175 in the default sea state through every stage,
on one core, beside a machine reference measured in the same run (these machines are shared and
their speed varies by a factor of two). Run from the repository:

    .venv/bin/python benchmarks/bench_seastate.py [--repeat 3]

The stages to the modes run first in a temporary folder (not timed); then the realization's stage
(``sea_realization``: the linear records by FFT, the slamming of the forebody strips, the modal
response and the whipping moments, the tables) and the statistics (``sea_statistics``), each part
timed in CPU seconds of this process (one BLAS thread). Issue 13's target: at most 5 s for the
realization through every stage.
"""

from __future__ import annotations

import os

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_var] = "1"

import argparse  # noqa: E402
import sys  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "tests"))
sys.path.insert(0, str(REPO / "benchmarks"))

import numpy as np  # noqa: E402

from bench_workflow import reference_loop_s  # noqa: E402  the machine reference of every benchmark
from conftest import Pipeline, s175_config  # noqa: E402
from twostep import slamming  # noqa: E402
from twostep.config import realizations  # noqa: E402
from twostep.stages import run_stage, stage_params  # noqa: E402
from twostep.stages import sea_realization as sr  # noqa: E402


class Clock:
    """CPU seconds of this process per named part."""

    def __init__(self):
        self.parts: dict[str, float] = {}
        self._t = time.process_time()

    def lap(self, name: str) -> None:
        now = time.process_time()
        self.parts[name] = self.parts.get(name, 0.0) + now - self._t
        self._t = now


def one_realization(pipe: Pipeline) -> dict[str, float]:
    """The parts of ``sea_realization.run_case`` for the first realization, timed."""
    params = stage_params(pipe.cfg, "sea_realization")
    rid, sea = next(iter(realizations(pipe.cfg).items()))
    c = Clock()
    strips, secs = sr.forebody_sections(params, pipe.paths)
    lm = sr.linear_model(params, pipe.paths)
    c.lap("read the inputs")
    rec = sr.records(params, pipe.paths, sea, secs, lm)
    c.lap("linear records (FFT)")
    p = params["slamming"]
    keys = ("threshold_velocity_coefficient", "bottom_model", "ochi_motter_k0", "momentum_slamming", "swell_up_factor")
    f_b, f_m, events = slamming.slam_strips(rec["t"], rec["r"], rec["v"], secs, relative_rate_m_s=rec["r_dot"],
                                            length_m=params["ship"]["length_m"],
                                            water_density_kg_m3=params["ship"]["water_density_kg_m3"], as_columns=True,
                                            **{k: p[k] for k in keys})
    c.lap("slamming")
    cuts = np.array(list(sr.station_x_m(float(params["ship"]["length_m"])).values()))
    sr.whipping_moments(params, pipe.paths, rec["t"], f_b + f_m, secs, strips, cuts)
    c.lap("whipping")
    run_stage("sea_realization", params, pipe.paths, {rid: sea})
    whole = time.process_time() - c._t
    c.lap("the whole stage (again)")
    run_stage("sea_statistics", stage_params(pipe.cfg, "sea_statistics"), pipe.paths, {})
    c.lap("sea_statistics")
    c.parts["the whole stage (again)"] = whole
    c.parts["bottom slams"] = float(np.sum(np.asarray(events["kind"]) == "bottom"))
    c.parts["samples"] = float(rec["t"].size)
    return c.parts


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=1)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        pipe = Pipeline(Path(tmp), s175_config(variants={}))
        for name in ("hull", "stiffness", "hydro", "transfer_functions", "modes"):
            pipe.stage(name)
        import logging

        logging.disable(logging.INFO)
        for k in range(args.repeat):
            ref0 = reference_loop_s()
            parts = one_realization(pipe)
            ref = 0.5 * (ref0 + reference_loop_s())
            print(f"run {k + 1}: machine reference (pure-Python loop of 2e7 additions) {ref:.2f} s; one 3-hour "
                  f"realization ({parts.pop('samples'):.0f} samples, {parts.pop('bottom slams'):.0f} bottom slams), "
                  "CPU seconds on one core (scaled to the 1.13 s reference in brackets):")
            for name, sec in parts.items():
                print(f"  {name:28s} {sec:6.2f} s ({sec * 1.13 / ref:5.2f} s)")
            steps = sum(v for n, v in parts.items() if n not in ("the whole stage (again)", "sea_statistics"))
            print(f"  {'step 1 + step 2, the parts':28s} {steps:6.2f} s ({steps * 1.13 / ref:5.2f} s); target <= 5 s "
                  "for the realization through every stage")


if __name__ == "__main__":
    main()
