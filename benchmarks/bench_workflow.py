"""Wall times of the default workflow (`snakemake -j2`, default config) and the size of its results,
each printed beside a machine reference measured in the same run (these machines are shared and
their speed varies by a factor of two). Run from the repository:

    .venv/bin/python benchmarks/bench_workflow.py [--cores 2] [--repeat 1]

Figures of the stage layer (issue 10), for the nine regular-wave cases alone (the default config
with `variants: {}` and `sea_states: []`): the cold run from an empty results/ folder; the rerun after a slamming
parameter changes (slamming, whipping, superposition and the aggregates, every case); the rerun
after a whipping parameter changes; a dry run (`snakemake -n`) of the finished workflow; the size of
results/. The issue's targets were set with the reference loop at 1.13 s. Then the cold run with the
default sea state and no variants, and what the sea state adds to the cold run (issue 13: at most
15 s); then the cold run of the default config (its ensemble of method variants and its sea state),
and the ratio of the ensemble's cold run to the run without variants (issue 11: at most 2), both
with the sea state.
"""

from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import yaml

REPO = Path(__file__).resolve().parents[1]


def snakemake(workdir: Path, cores: int, *extra: str) -> float:
    cmd = [sys.executable, "-m", "snakemake", "-s", str(REPO / "Snakefile"), "-d", str(workdir), "-j", str(cores), "--quiet", "all", *extra]
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, capture_output=True, text=True)
    return time.perf_counter() - t0


def reference_loop_s() -> float:
    """Seconds of a pure-Python loop of 2e7 additions: the speed of this machine at the time of the run."""
    t0 = time.perf_counter()
    s = 0
    for i in range(20_000_000):
        s += i
    return time.perf_counter() - t0


def without(work: Path, *sections: str) -> None:
    """Empty the ``variants`` or ``sea_states`` of the config in ``work``."""
    cfg = yaml.safe_load((work / "config.yaml").read_text())
    for section in sections:
        cfg[section] = {} if section == "variants" else []
    (work / "config.yaml").write_text(yaml.safe_dump(cfg, sort_keys=False))


def bump(work: Path, section: str, key: str, factor: float) -> None:
    cfg = yaml.safe_load((work / "config.yaml").read_text())
    cfg[section][key] *= factor
    (work / "config.yaml").write_text(yaml.safe_dump(cfg, sort_keys=False))


def size_mb(folder: Path) -> float:
    return sum(p.stat().st_size for p in folder.rglob("*") if p.is_file()) / 1e6


def measure(cores: int) -> dict[str, float]:
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        shutil.copy(REPO / "config.yaml", work / "config.yaml")
        without(work, "variants", "sea_states")
        out = {"ref_before": reference_loop_s()}
        out["cold"] = snakemake(work, cores)
        out["size"] = size_mb(work / "results")
        out["dry"] = snakemake(work, cores, "-n")
        bump(work, "slamming", "threshold_velocity_coefficient", 1.05)
        out["slamming"] = snakemake(work, cores)
        bump(work, "whipping", "log_decrement", 1.05)
        out["whipping"] = snakemake(work, cores)
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        shutil.copy(REPO / "config.yaml", work / "config.yaml")
        without(work, "variants")
        out["sea"] = snakemake(work, cores)
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        shutil.copy(REPO / "config.yaml", work / "config.yaml")
        out["n_variants"] = len(yaml.safe_load((work / "config.yaml").read_text()).get("variants") or {})
        out["ensemble"] = snakemake(work, cores)
        out["ensemble_size"] = size_mb(work / "results")
    out["ref_after"] = reference_loop_s()
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cores", type=int, default=2)
    ap.add_argument("--repeat", type=int, default=1)
    args = ap.parse_args()
    for k in range(args.repeat):
        m = measure(args.cores)
        ref = 0.5 * (m["ref_before"] + m["ref_after"])
        scale = 1.13 / ref
        print(f"run {k + 1}: machine reference (pure-Python loop of 2e7 additions) {m['ref_before']:.2f} s before, "
              f"{m['ref_after']:.2f} s after; figures scaled to the issue's 1.13 s in brackets")
        for key, label, target in (
            ("cold", "cold run from an empty results/", 30),
            ("slamming", "rerun after slamming.threshold_velocity_coefficient +5 %", 10),
            ("whipping", "rerun after whipping.log_decrement +5 %", 8),
            ("dry", "snakemake -n on the finished run", 2),
        ):
            print(f"  {label}, -j{args.cores}: {m[key]:.1f} s wall ({m[key] * scale:.1f} s; target <= {target} s)")
        print(f"  size of results/: {m['size']:.1f} MB (target <= 50 MB)")
        extra = m["sea"] - m["cold"]
        print(f"  cold run with the default sea state, no variants: {m['sea']:.1f} s wall ({m['sea'] * scale:.1f} s); the sea "
              f"state adds {extra:.1f} s ({extra * scale:.1f} s; target <= 15 s)")
        print(f"  cold run of the default config (its {m['n_variants']} method variants and its sea state): {m['ensemble']:.1f} s "
              f"wall ({m['ensemble'] * scale:.1f} s), {m['ensemble'] / m['sea']:.2f} times the run without variants "
              f"(target <= 2); results/ {m['ensemble_size']:.1f} MB")


if __name__ == "__main__":
    main()
