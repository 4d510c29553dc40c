"""Measure the peak memory and wall time of every job, for the table of workflow/rules/resources.smk.

    .venv/bin/python tests/cluster/measure_resources.py /tmp/measure          # about 8 minutes
    .venv/bin/python tests/cluster/measure_resources.py /tmp/measure --parse  # only read the runs

Snakemake's benchmark files sample a job every 0.5 s and miss the peak of the sub-second jobs
(``max_rss`` 0 for half of them), so this runs the workflow from a copy of the repository whose job
command is wrapped in GNU time (``/usr/bin/time -f '%M %e'``: the peak resident set of the stage's
process and its wall time), with ``-j1`` so that no two jobs share the cores, on four configs:

- ``default``: the repository's config.yaml (nine cases in batches of 5 and 4, the variants);
- ``sweep1``, ``sweep24``: 24 cases (8 wavelengths, 3 heights) in batches of 1 and of 24;
- ``sweep72``: 72 cases (24 wavelengths, 3 heights) in one batch of 72, the check.

and prints, per stage or figure job, a row of resources.smk's MEASURED: the peak with one case
(the largest over the 24 single-case jobs) and its growth per further case (from the batch of 24),
the wall time with one case and per further case likewise; the once-per-run jobs' peak and time
are the largest over the runs. Then it checks the model on what it was not fitted to: the batch of
72 and the default run's batches and variant jobs. Run it on an idle machine: the wall times
include whatever else the cores were doing.
"""

from __future__ import annotations

import argparse
import re
import shutil
import statistics
import subprocess
import sys
from pathlib import Path

import yaml

REPO = Path(__file__).resolve().parents[2]
SNAKEMAKE = [sys.executable, "-m", "snakemake"]
TIME = "/usr/bin/time -f '%M %e' -o {log.job:q}.time "
WAVELENGTHS_24 = [0.5, 0.75, 1.0, 1.25, 1.5, 2.0, 2.5, 3.0]
WAVELENGTHS_72 = [round(0.5 + 0.1 * i, 1) for i in range(24)]
HEIGHTS = [30, 20, 10]


def prepare(out: Path) -> Path:
    """A copy of the repository (no venv, results, logs) whose job command runs under GNU time."""
    tree = out / "tree"
    if tree.exists():
        shutil.rmtree(tree)
    ignore = shutil.ignore_patterns(".venv", "results", "logs", ".snakemake", ".git", "__pycache__")
    shutil.copytree(REPO, tree, ignore=ignore)
    common = tree / "workflow/rules/common.smk"
    text = common.read_text()
    anchor = '    f"{PYTHON} -m {{params.module}}'
    if anchor not in text:
        raise SystemExit(f"{common}: the job command (STAGE_COMMAND) has changed: no {anchor!r}")
    common.write_text(text.replace(anchor, f'    "{TIME}"\n{anchor}', 1))
    base = yaml.safe_load((REPO / "config.yaml").read_text())
    configs = {"default": base}
    for name, wavelengths, batch in (
        ("sweep1", WAVELENGTHS_24, 1),
        ("sweep24", WAVELENGTHS_24, 24),
        ("sweep72", WAVELENGTHS_72, 72),
    ):
        cfg = yaml.safe_load((REPO / "config.yaml").read_text())
        cfg["waves"] = {"wavelength_over_length": wavelengths, "wavelength_over_height": HEIGHTS}
        cfg["jobs"].update(ensemble=False, cases_per_batch=batch, figures_per_batch=batch)
        cfg["sea_states"] = []
        configs[name] = cfg
    for name, cfg in configs.items():
        run = out / name
        if run.exists():
            shutil.rmtree(run)
        run.mkdir(parents=True)
        (run / "config.yaml").write_text(yaml.safe_dump(cfg, sort_keys=False))
    return tree


def run_all(out: Path, tree: Path) -> None:
    for name in ("default", "sweep1", "sweep24", "sweep72"):
        print(f"running {name} ...", flush=True)
        cmd = [*SNAKEMAKE, "-s", str(tree / "Snakefile"), "-d", str(out / name), "-j1", "--keep-going"]
        proc = subprocess.run(cmd, capture_output=True, text=True)
        if proc.returncode != 0:  # the failed jobs have no measurement; the others do
            print(f"{name}: some jobs failed (their logs are in {out / name}/logs):\n{proc.stderr[-1500:]}")


def jobs(run: Path) -> dict[str, tuple[float, float]]:
    """Rule name -> (peak RSS [MB], wall time [s]) of every job of a run."""
    out = {}
    for f in sorted(run.glob("logs/**/*.log.time")):
        lines = f.read_text().splitlines()
        if len(lines) != 1:
            continue  # a failed job: GNU time's first line is its exit status
        peak_kb, wall_s = lines[0].split()[:2]
        out[f.name.removesuffix(".log.time")] = (int(peak_kb) / 1024, float(wall_s))
    return out


def batch_size(run: Path, rule: str, n_cases: int) -> int:
    """The cases of batch job ``rule`` (slamming_batch2) of a run of ``n_cases`` cases."""
    jobs = yaml.safe_load((run / "config.yaml").read_text())["jobs"]
    if rule.startswith("sea_realization"):
        return jobs.get("realizations_per_batch", 1)  # at most that many a batch
    per = jobs["figures_per_batch" if rule.startswith("plot_") else "cases_per_batch"]
    k = int(rule.rsplit("_batch", 1)[1])
    return min(per, n_cases - (k - 1) * per)


def stage_of(rule: str) -> str:
    return re.sub(r"_batch\d+$", "", rule)


def fit(out: Path):
    """The rows of MEASURED: name -> (MB at one case, MB per further case, s at one case, s per case)."""
    runs = {name: jobs(out / name) for name in ("default", "sweep1", "sweep24", "sweep72")}
    n_cases = {"default": 9, "sweep1": 24, "sweep24": 24, "sweep72": 72}
    rows = {}
    batched = {stage_of(r) for r in runs["sweep1"] if r != stage_of(r)}
    for name in sorted(batched):
        single = [v for r, v in runs["sweep1"].items() if stage_of(r) == name]
        r1, t1 = max(m for m, _ in single), max(t for _, t in single)
        t1_typical = statistics.median(t for _, t in single)
        r24, t24 = runs["sweep24"][f"{name}_batch1"]
        rows[name] = (r1, max(0.0, (r24 - r1) / 23), t1, max(0.0, (t24 - t1_typical) / 23))
    for name in sorted({stage_of(r) for r in runs["default"] if r != stage_of(r)} - batched):
        # batched in the default run only (the sea-state realizations): its largest batch, no growth
        peak, wall = max(v for r, v in runs["default"].items() if stage_of(r) == name)
        rows[name] = (peak, 0.0, wall, 0.0)
    once = {r for run in runs.values() for r in run if r == stage_of(r) and not r.startswith("variant_")}
    for name in sorted(once - batched):
        # the jobs reading every case (benchmark, summary, ...) grow with the run's cases: from 24 to 72
        lo, hi = runs["sweep24"].get(name), runs["sweep72"].get(name)
        peak = max(run[name][0] for run in runs.values() if name in run)
        wall = max(run[name][1] for run in runs.values() if name in run)
        if lo and hi and name not in ("hull", "stiffness", "hydro", "transfer_functions", "modes"):
            growth, per_case = max(0.0, (hi[0] - lo[0]) / 48), max(0.0, (hi[1] - lo[1]) / 48)
            rows[name] = (peak, growth, wall, per_case)
        else:
            rows[name] = (peak, 0.0, wall, 0.0)
    return rows, runs, n_cases


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out", type=Path, help="a scratch folder for the copy and the four runs")
    ap.add_argument("--parse", action="store_true", help="only read the runs already in OUT")
    a = ap.parse_args()
    if not a.parse:
        run_all(a.out, prepare(a.out))
    rows, runs, n_cases = fit(a.out)
    print("# name: (MB at one case, MB per further case, s at one case, s per further case)")
    for name, (r1, g, t1, tc) in rows.items():
        print(f'    "{name}": ({r1:.0f}, {g:.2f}, {t1:.2f}, {tc:.3f}),')
    print("\n# the model against the jobs it was not fitted to: (measured, model) peak MB and wall s")
    for run in ("sweep72", "default"):
        for rule, (mb, s) in sorted(runs[run].items()):
            name = stage_of(rule)
            if name not in rows:
                continue
            r1, g, t1, tc = rows[name]
            n = n_cases[run] if rule == name else batch_size(a.out / run, rule, n_cases[run])
            model_mb, model_s = r1 + g * (n - 1), t1 + tc * (n - 1)
            flag = "" if mb <= model_mb else "  <-- peak above the model"
            print(f"{run:8s} {rule:24s} n={n:3d} peak {mb:6.0f} model {model_mb:6.0f}   "
                  f"wall {s:6.2f} model {model_s:6.2f}{flag}")


if __name__ == "__main__":
    main()
