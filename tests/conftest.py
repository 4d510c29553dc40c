"""Shared fixtures: the repository paths, and running the workflow in a temporary directory."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

REPO = Path(__file__).resolve().parents[1]
SNAKEFILE = REPO / "Snakefile"
DEFAULT_CONFIG = REPO / "config.yaml"
SNAKEMAKE = [sys.executable, "-m", "snakemake"]


def default_config() -> dict:
    """The default config.yaml as a dict (a fresh copy)."""
    return yaml.safe_load(DEFAULT_CONFIG.read_text())


def write_config(workdir: Path, config: dict) -> Path:
    path = Path(workdir) / "config.yaml"
    path.write_text(yaml.safe_dump(config, sort_keys=False))
    return path


def run_snakemake(workdir: Path, *args: str, check: bool = True) -> subprocess.CompletedProcess:
    """Run the workflow with ``-d workdir`` (its config.yaml is the workflow's configfile)."""
    cmd = [*SNAKEMAKE, "-s", str(SNAKEFILE), "-d", str(workdir), "--quiet", "rules", *args]
    proc = subprocess.run(cmd, capture_output=True, text=True, env={**os.environ, "PYTHONUNBUFFERED": "1"})
    if check and proc.returncode != 0:
        raise AssertionError(f"snakemake {' '.join(args)} failed:\n{proc.stdout}\n{proc.stderr}")
    return proc


def planned_jobs(proc: subprocess.CompletedProcess) -> list[str]:
    """Rule names of the jobs a dry run (``-n``) plans, from its job-statistics table."""
    text = proc.stdout + proc.stderr
    rules = []
    in_table = False
    for line in text.splitlines():
        if line.startswith("job") and "count" in line:
            in_table = True
            continue
        if in_table:
            m = re.match(r"^(\w+)\s+(\d+)$", line.strip())
            if m and m.group(1) != "total":
                rules.append(m.group(1))
            elif line.strip().startswith("total") or not line.strip():
                if rules:
                    break
    return rules


@pytest.fixture
def workdir(tmp_path: Path) -> Path:
    """A temporary working directory holding a copy of the default config."""
    write_config(tmp_path, default_config())
    return tmp_path


def s175_config(**sections) -> dict:
    """The default configuration, validated (defaults filled), with ``sections`` updated."""
    from twostep.config import check_config

    cfg = check_config(default_config())
    for name, values in sections.items():
        if name == "variants":  # replaced, not updated: variants={} is the base alone
            cfg[name] = dict(values)
        else:
            cfg[name].update(values)
    return cfg


class Pipeline:
    """The workflow's stages run through the stage layer (``twostep.stages.run_stage``), without
    Snakemake, with the tables under ``root`` as the rules lay them out: the same wiring as the
    rules. ``path(key, case)`` is where a table lands; ``stage(name, cases)`` runs one stage.
    """

    def __init__(self, root: Path, config: dict):
        from twostep.stages import Paths

        self.root = Path(root)
        self.cfg = config
        self.paths = Paths(self.root)

    def path(self, key: str, case: str | None = None) -> Path:
        return self.paths.output(key, case)

    def stage(self, name: str, cases=None):
        from twostep.stages import job_cases, run_stage, stage_params

        known = job_cases(self.cfg, name)
        chosen = known if cases is None else {c: known[c] for c in cases}
        run_stage(name, stage_params(self.cfg, name), self.paths, chosen)
        return self

    def hull(self):
        return self.stage("hull")

    def stiffness(self):
        return self.stage("stiffness")

    def hydro(self):
        return self.stage("hydro")

    def transfer_functions(self):
        return self.stage("transfer_functions")

    def modes(self):
        return self.stage("modes")

    def linear(self, case: str):
        return self.stage("linear", [case])

    def slamming(self, case: str):
        return self.stage("slamming", [case])

    def whipping(self, case: str):
        return self.stage("whipping", [case])

    def validity(self, case: str):
        return self.stage("validity", [case])

    def superpose(self, case: str):
        return self.stage("superpose", [case])

    def sea_states(self):
        """Every realization of every sea state, then their statistics (needs the stages to the modes)."""
        return self.stage("sea_realization").stage("sea_statistics")

    def all(self, cases: list[str]):
        """The once-per-run stages to the modes, then the per-case stages to the superposition."""
        for name in ("hull", "stiffness", "hydro", "transfer_functions", "modes"):
            self.stage(name)
        for name in ("linear", "slamming", "whipping", "validity", "superpose"):
            self.stage(name, cases)
        return self
