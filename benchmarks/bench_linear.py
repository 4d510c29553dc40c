"""Speed of the transfer_functions and linear stages and the S175 comparison with the 1999 study's Table 3.

Usage::

    .venv/bin/python benchmarks/bench_linear.py [--root DIR] [--repeat N]

``--root`` is a working directory holding ``results/hull`` and ``results/hydro``; without it the
hull and hydro stages of the default configuration are run into a temporary folder first (not
timed). Prints:

1. the time of the ``transfer_functions`` stage (read the tables, solve, write the table), of
   ``strip.solve`` alone on the default grid (linear.n_wavelengths + the case wavelengths) and of
   the per-case ``linear`` stage;
2. the double amplitudes of the six Table 3 cases against the study's `Linear` column and the
   spread of its programs A-E, for the default formulation and the three other variants;
3. the unit of the study's VBM values, inferred from our VBM amidships.
"""

from __future__ import annotations

import argparse
import logging
import tempfile
import time
from importlib import resources
from pathlib import Path

import numpy as np
import pandas as pd

from twostep import config as tconfig
from twostep import io, strip
from twostep.quantities import ITEMS, KN_PER_TF
from twostep.stages import Paths, run_stage, stage_params
from twostep.stages import transfer_functions as tf_stage

ROOT = Path(__file__).resolve().parents[1]
#: The inputs of the transfer_functions stage, read from the upstream root.
HULL_TABLES = ("sections", "mass", "hydrostatics", "sectional_coefficients")


def upstream(cfg: dict, root: Path) -> Paths:
    """Run the hull and hydro stages into ``root``; return its paths."""
    paths = Paths(root)
    for name in ("hull", "hydro"):
        run_stage(name, stage_params(cfg, name), paths)
    return paths


def summaries(cfg: dict, inputs: Paths, d: Path, formulation: str, smith: bool) -> dict:
    """Double amplitudes of every case for one formulation: (lambda/L, lambda/H) -> Series by item."""
    paths = Paths(d / f"{formulation}_{smith}", inputs={k: inputs.root for k in HULL_TABLES})
    params = stage_params(cfg, "transfer_functions")
    params["linear"].update(formulation=formulation, smith_correction=smith)
    run_stage("transfer_functions", params, paths)
    cases = tconfig.cases(cfg)
    run_stage("linear", stage_params(cfg, "linear"), paths, cases)
    out = {}
    for cid, case in cases.items():
        s = io.read_table(paths.output("summary_linear", cid), "summary_linear")
        out[(case["wavelength_over_length"], case["wavelength_over_height"])] = pd.Series(s["linear"], index=s["item"])
    return out


def timings(cfg: dict, inputs: Paths, d: Path, repeat: int) -> None:
    """Section 1: the stages' times and that of strip.solve alone."""
    params = stage_params(cfg, "transfer_functions")
    paths = Paths(d / "timing", inputs={k: inputs.root for k in HULL_TABLES})
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        run_stage("transfer_functions", params, paths)
        times.append(time.perf_counter() - t0)
    sol = tf_stage.solution(params, paths)
    hull, lam = sol.hull, sol.wavelength_m
    solve_t = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        strip.solve(hull, lam, speed_m_s=sol.speed_m_s, formulation=sol.formulation, smith_correction=sol.smith_correction)
        solve_t.append(time.perf_counter() - t0)
    cases = tconfig.cases(cfg)
    t0 = time.perf_counter()
    run_stage("linear", stage_params(cfg, "linear"), paths, cases)
    per_case = (time.perf_counter() - t0) / len(cases)
    print(f"transfer functions, {lam.size} wavelengths x {hull.x_m.size} strips:")
    print(f"  transfer_functions stage (read, solve, write): min {min(times) * 1e3:.1f} ms, "
          f"median {np.median(times) * 1e3:.1f} ms over {repeat} runs")
    print(f"  strip.solve alone: min {min(solve_t) * 1e3:.2f} ms, median {np.median(solve_t) * 1e3:.2f} ms")
    print(f"  linear stage: {per_case * 1e3:.1f} ms per case (mean of {len(cases)} cases, "
          f"output.strip_histories {cfg['output']['strip_histories']})")


def vbm_unit(results: dict, default: tuple, t3: pd.DataFrame) -> None:
    """Section 3: the unit of the study's printed VBM values."""
    r = [results[default][(wl, 30.0)]["VBM5"] / float(
        t3[(t3.program == "Linear") & (t3.wavelength_over_L == wl) & (t3.waveheight_over_wavelength == "1/30")
           & (t3.item == "VBM5")].double_amplitude.iloc[0]) for wl in (1.0, 2.0)]
    print()
    print(f"VBM unit: our VBM5 [kN m] / printed study Linear VBM5 = {r[0]:.2f} (lambda/L 1), {r[1]:.2f} (lambda/L 2).")
    print("  Our motions agree with the study's linear motions within ~25 %, so a factor near g = 9.81 can only")
    print("  be the unit: the printed VBM values are tonne-force metres (1 tf m = 9.80665 kN m). Read as kN m,")
    print("  the study's amidships moment at lambda/L = 1 would be M/(rho g B L^2 A) = 0.0019, ten times below any")
    print("  strip theory; as tf m it is 0.019, as ours. All VBM ratios below use tf m -> kN m.")


def comparison(results: dict, t3: pd.DataFrame) -> pd.DataFrame:
    """Section 2 for one variant: ours against the study's Linear column and the A-E spread."""
    rows = []
    for (wl, wh), s in results.items():
        hl = f"1/{int(wh)}"
        for item in ITEMS:
            sel = t3[(t3.wavelength_over_L == wl) & (t3.waveheight_over_wavelength == hl) & (t3.item == item)]
            if sel.empty:
                continue
            f = KN_PER_TF if item.startswith("VBM") else 1.0
            ref = sel[sel.program == "Linear"].double_amplitude
            ae = sel[sel.program.isin(list("ABCDE"))].double_amplitude * f
            ours = s[item]
            ref_v = float(ref.iloc[0]) * f if len(ref) else np.nan
            rank = int(np.sum(ae < ours))
            rows.append(dict(lambda_L=wl, H_lambda=hl, item=item, ours=ours, study_linear=ref_v,
                             ratio=ours / ref_v, AE_min=ae.min(), AE_max=ae.max(), above_of_AE=f"{rank}/{len(ae)}"))
    return pd.DataFrame(rows)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--root", type=Path, default=None, help="working directory holding results/hull and results/hydro")
    p.add_argument("--repeat", type=int, default=7)
    a = p.parse_args()
    cfg = tconfig.load_config(ROOT / "config.yaml")
    tmp = tempfile.TemporaryDirectory()
    d = Path(tmp.name)
    logging.disable(logging.WARNING)  # run_stage sets up INFO logging: keep the stages quiet
    if a.root is None:
        t0 = time.perf_counter()
        inputs = upstream(cfg, d / "upstream")
        print(f"hull + hydro stages (not part of the benchmark): {time.perf_counter() - t0:.2f} s")
    else:
        inputs = Paths(a.root)
    timings(cfg, inputs, d, a.repeat)

    t3 = pd.read_csv(str(resources.files("twostep") / "data" / "watanabe1999_table3.csv"))
    variants = [("relative_motion", False), ("relative_motion", True), ("stf", False), ("stf", True)]
    results = {v: summaries(cfg, inputs, d, *v) for v in variants}
    default = (cfg["linear"]["formulation"], cfg["linear"]["smith_correction"])
    vbm_unit(results, default, t3)
    for v in variants:
        print()
        tag = " (default)" if v == default else ""
        print(f"=== formulation {v[0]}, smith_correction {v[1]}{tag}: ours / study Linear, and the A-E spread ===")
        with pd.option_context("display.width", 200, "display.float_format", lambda x: f"{x:.4g}"):
            print(comparison(results[v], t3).to_string(index=False))
    tmp.cleanup()


if __name__ == "__main__":
    main()
