"""The workflow run by Snakemake in a temporary directory with its own config: outputs, batches and
the rerun contract (a change reruns the stage that reads it and what follows, nothing upstream)."""

from __future__ import annotations

import base64
import json
import os
import re
import shutil
import subprocess

import numpy as np
import pytest

from conftest import SNAKEFILE, SNAKEMAKE, default_config, planned_jobs, run_snakemake, write_config
from twostep import io
from twostep.config import embedded_offsets
from twostep.stages import PLOTS, STAGES, table_enabled

HULL_FILES = ["sections", "contours", "hydrostatics", "mass", "stiffness"]  # results/hull/: hull and stiffness stages


def _rules(proc) -> set[str]:
    """Planned rules with the batch suffix taken off (slamming_batch2 -> slamming)."""
    return {re.sub(r"_batch\d+$", "", r) for r in planned_jobs(proc)}


def _count(proc, rule):
    """Planned jobs of ``rule`` over all its batches (one job per batch rule)."""
    return sum(1 for r in planned_jobs(proc) if re.fullmatch(rf"{rule}(_batch\d+)?", r))


def test_hull_stage_runs_in_its_own_directory(tmp_path):
    cfg = default_config()
    cfg["variants"] = {}
    cfg["hull"]["n_strips"] = 24
    cfg["ship"]["pitch_gyradius_over_length"] = 0.25
    write_config(tmp_path, cfg)
    targets = [io.TABLES[key].path for key in HULL_FILES]
    run_snakemake(tmp_path, "-j2", *targets)
    for key in HULL_FILES:
        assert io.read_table(tmp_path / io.TABLES[key].path, key).n_rows > 0
    assert io.read_table(tmp_path / "results/hull/sections.csv", "sections").n_rows == 24
    assert (tmp_path / "logs" / "hull.log").read_text().count("hydrostatics:") >= 10
    assert "hull" not in planned_jobs(run_snakemake(tmp_path, "-n", *targets))
    cfg["hull"]["n_strips"] = 30
    write_config(tmp_path, cfg)
    assert "hull" in planned_jobs(run_snakemake(tmp_path, "-n", *targets))
    cfg["hull"].update(n_strips=24, midship_inertia_m4=42.0)  # the stiffness stage's key: not the hull's
    write_config(tmp_path, cfg)
    assert planned_jobs(run_snakemake(tmp_path, "-n", *targets)) == ["stiffness"]


def _small_config(tmp_path):
    cfg = default_config()
    cfg["variants"] = {}  # the base alone (tests/test_variants.py runs variants)
    cfg["sea_states"] = []  # the regular waves alone (tests/test_seastates.py runs sea states)
    cfg["hull"]["n_strips"] = 20
    cfg["hydro"].update(n_omega=100, n_impact_draughts=30)
    cfg["waves"] = {"wavelength_over_length": [1.0], "wavelength_over_height": [30, 20]}
    cfg["jobs"] = {"cases_per_batch": 1}
    # the hull from files of the user's: editing one must rerun the hull and everything after it
    shutil.copy(embedded_offsets(), tmp_path / "offsets.csv")
    cfg["ship"]["offsets_csv"] = "offsets.csv"
    x = np.linspace(-5.0, 180.0, 38)
    rows = "\n".join(f"{xi},{1.236e13 * (0.6 + 0.4 * np.sin(np.pi * xi / 175) ** 2):.6e},1.0" for xi in x)
    (tmp_path / "stiffness.csv").write_text("x_m,ei_nm2,shear_area_m2\n" + rows + "\n")
    cfg["hull"]["stiffness_csv"] = "stiffness.csv"
    return cfg


UPSTREAM = {"hull", "stiffness", "hydro", "plot_hydro", "transfer_functions", "plot_linear", "linear", "modes", "plot_modes"}
#: What a change of the hull girder's stiffness must not rerun: it moves only the modes and what follows them.
NOT_STIFFNESS = {"hull", "hydro", "plot_hydro", "transfer_functions", "plot_linear", "linear", "slamming", "plot_slamming"}
AFTER_SLAMMING = {"slamming", "whipping", "superpose", "benchmark", "summary", "plot_benchmark", "plot_cases", "plot_slamming", "all"}
AFTER_WHIPPING = AFTER_SLAMMING - {"slamming", "plot_slamming"}


def _affected(*keys: str) -> set[str]:
    """The stages and plots a change of the config ``keys`` reruns by the registry's wiring: those
    that read one of them, then every one that reads a table one of those writes; and ``all``. (The
    small config has no method variants and no sea states: no ensemble and no sea-state jobs.)"""
    skipped = ("ensemble", "plot_ensemble", "sea_realization", "sea_statistics", "plot_seastates")
    jobs = {n: j for n, j in {**STAGES, **PLOTS}.items() if n not in skipped}
    hit = {n for n, job in jobs.items() if any(k == r or k.startswith(r + ".") for k in keys for r in job.keys)}
    while True:
        tables = {t for n in hit if n in STAGES for t in STAGES[n].outputs}
        more = {n for n, job in jobs.items() if set(job.inputs) & tables} - hit
        if not more:
            return hit | {"all"}
        hit |= more


def test_tuning_loop_reruns_only_what_a_change_affects(tmp_path):
    """The whole workflow on a small config in batches of one case; then a slamming parameter reruns
    slamming and everything after it for every case, a whipping parameter (the damping too) reruns
    from whipping on, a time step of the histories reruns from the linear stage on but not the
    transfer functions, a new midship inertia or an edited stiffness file reruns the stiffness, the
    modes and all after them but no hydrodynamics, linear response or slamming, and an edited offsets
    file reruns the hull and all after it."""
    cfg = _small_config(tmp_path)
    write_config(tmp_path, cfg)
    run_snakemake(tmp_path, "-j2")
    for key, table in io.TABLES.items():
        # no variants: no ensemble; no sea states: none of their tables
        if not table_enabled(key, cfg) or key in STAGES["ensemble"].outputs or "{realization}" in table.path \
                or "{sea_state}" in table.path:
            continue
        for case in ("wl1.00_h30", "wl1.00_h20"):
            assert (tmp_path / table.path.format(case=case)).exists(), table.path
    assert not (tmp_path / io.TABLES["relative_motion"].path.format(case="wl1.00_h30")).exists()
    for case in ("wl1.00_h30", "wl1.00_h20"):
        assert (tmp_path / f"logs/slamming/{case}.log").read_text().count("bottom events") == 1
    assert planned_jobs(run_snakemake(tmp_path, "-n")) == []

    def plan(**changes):
        c = _small_config(tmp_path)
        for section, values in changes.items():
            c[section].update(values)
        write_config(tmp_path, c)
        return run_snakemake(tmp_path, "-n")

    proc = plan(slamming={"threshold_velocity_coefficient": 0.11})
    assert _rules(proc) == _affected("slamming.threshold_velocity_coefficient")
    assert AFTER_SLAMMING <= _rules(proc) and not _rules(proc) & UPSTREAM
    assert _count(proc, "slamming") == 2 and _count(proc, "whipping") == 2
    for change in ({"n_elastic_modes": 4}, {"log_decrement": 0.06}):  # damping is whipping's
        planned = _rules(plan(whipping=change))
        assert planned == _affected(*(f"whipping.{k}" for k in change))
        assert AFTER_WHIPPING <= planned and not planned & (UPSTREAM | {"slamming", "plot_slamming"})
    planned = _rules(plan(linear={"time_step_s": 0.005}))
    assert "linear" in planned and not planned & {"hull", "hydro", "transfer_functions", "plot_linear", "modes"}
    planned = _rules(plan(hull={"midship_inertia_m4": 42.0}))  # ignored with a stiffness file, but read
    assert planned == _affected("hull.midship_inertia_m4")
    assert {"stiffness", "modes", "plot_modes", *AFTER_WHIPPING} <= planned and not planned & NOT_STIFFNESS

    write_config(tmp_path, _small_config(tmp_path))
    text = (tmp_path / "stiffness.csv").read_text().replace(",1.0\n", ",1.1\n")
    (tmp_path / "stiffness.csv").write_text(text)
    planned = _rules(run_snakemake(tmp_path, "-n"))
    assert planned == _affected("hull.stiffness_csv") and not planned & NOT_STIFFNESS
    run_snakemake(tmp_path, "-j2", "stiffness")
    offsets = tmp_path / "offsets.csv"
    offsets.write_text("# edited by the test\n" + offsets.read_text())
    assert "hull" in _rules(run_snakemake(tmp_path, "-n"))


#: A config that gives only the keys it changes (three): the schema's defaults complete it.
THREE_KEYS = "hull:\n  n_strips: 20\nwaves:\n  wavelength_over_length: [1.0]\n  wavelength_over_height: [20]\n"


def _report_page(html: str, path: str) -> str:
    """The HTML page ``path`` as the Snakemake report embeds it (a base64 data URI in its results)."""
    results = json.loads(re.search(r"^\s*var results = (\{.*\});?\s*$", html, re.M).group(1))
    return base64.b64decode(results[path]["data_uri"].split("base64,", 1)[1]).decode()


def _console(cwd, *args: str) -> subprocess.CompletedProcess:
    """``snakemake -s <repo>/Snakefile ...`` from ``cwd`` as a user types it (no --quiet)."""
    cmd = [*SNAKEMAKE, "-s", str(SNAKEFILE), *args]
    return subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, env={**os.environ, "PYTHONUNBUFFERED": "1"})


@pytest.mark.slow  # a workflow run and its report: 25-30 s
def test_a_three_key_config_runs_in_another_folder_and_ends_with_the_summary(tmp_path):
    """``snakemake -s .../Snakefile -d myproject -j2`` with a three-key config.yaml: the defaults
    complete it; the terminal shows the job counts, the progress and the summary table at the end,
    Snakemake's block of every job goes to logs/snakemake.log; the HTML report holds the tables; a
    --config value is typed; a failed job is named on the terminal with its log and its error."""
    project = tmp_path / "myproject"
    project.mkdir()
    (project / "config.yaml").write_text(THREE_KEYS)
    proc = _console(tmp_path, "-d", "myproject", "-j2")
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert io.read_table(project / "results/hull/sections.csv", "sections").n_rows == 20
    coefficients = io.read_table(project / "results/hydro/sectional_coefficients.csv", "sectional_coefficients")
    assert len(np.unique(coefficients["omega_rad_s"])) == 120  # hydro.n_omega: the schema's default

    # the console: no job blocks (they are in logs/snakemake.log), the summary table last
    assert "rule hull:" not in proc.stderr and "    input:" not in proc.stderr
    assert "steps (100%) done" in proc.stderr
    assert "rule hull:" in (project / "logs/snakemake.log").read_text()
    summary_md = (project / "results/summary.md").read_text()
    assert proc.stdout.endswith(summary_md) and "| wl1.00_h20 |" in summary_md

    # the summary's slams: a periodic response slams every slamming strip once per encounter cycle
    row = io.read_frame(project / "results/summary.csv", "summary_all").iloc[0]
    events = io.read_frame(project / "results/cases/wl1.00_h20/slam_events.csv", "slam_events")
    bottom = events[(events["kind"] == "bottom") & (events["complete"] == 1)]
    assert row["case"] == "wl1.00_h20" and row["slams_per_cycle"] == bottom["strip"].nunique() > 0
    case_summary = io.read_frame(project / "results/cases/wl1.00_h20/summary.csv", "summary").set_index("item")
    assert row["rwfp_m"] == case_summary.loc["RwFP", "linear"]
    assert row["vbm5_two_step_knm"] == case_summary.loc["VBM5", "two_step"]

    # the HTML report shows the tables, not only the figures
    assert _console(tmp_path, "-d", "myproject", "--report", "report.html").returncode == 0
    html = (project / "report.html").read_text()
    assert "summary of the run" in html and "| wl1.00_h20 |" in html  # summary.md, on the first page
    page = _report_page(html, "results/summary.html")  # the tables' page, under Summary
    assert page.count("<table") == 3 and "wl1.00_h20" in page and "wave_steepness" in page and "study_Linear" in page

    # --config 'section={key: value}' arrives as text and gets the schema's type
    proc = _console(tmp_path, "-d", "myproject", "-n", "--config", "whipping={log_decrement: 0.06}")
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "whipping_batch1" in planned_jobs(proc)

    # a failed job: Snakemake's error block names its log, and the log's last line follows
    (project / "results/cases/wl1.00_h20/summary.csv").write_text("garbage,x\n1,2\n")
    proc = _console(tmp_path, "-d", "myproject", "-j1", "--allowed-rules", "benchmark")
    assert proc.returncode != 0
    assert "Error in rule benchmark" in proc.stderr and "log: logs/benchmark.log" in proc.stderr
    assert "twostep: logs/benchmark.log: ValueError: results/cases/wl1.00_h20/summary.csv: columns" in proc.stderr
