"""The workflow run by Snakemake in a temporary directory with its own config: outputs, batches and
the rerun contract (a change reruns the stage that reads it and what follows, nothing upstream)."""

from __future__ import annotations

import re
import shutil

import numpy as np

from conftest import default_config, planned_jobs, run_snakemake, write_config
from twostep import io
from twostep.config import embedded_offsets
from twostep.stages import STAGES, table_enabled

HULL_FILES = ["sections", "contours", "hydrostatics", "mass", "stiffness"]


def _rules(proc) -> set[str]:
    """Planned rules with the batch suffix taken off (slamming_batch2 -> slamming)."""
    return {re.sub(r"_batch\d+$", "", r) for r in planned_jobs(proc)}


def _count(proc, rule):
    """Planned jobs of ``rule`` over all its batches (one job per batch rule)."""
    return sum(1 for r in planned_jobs(proc) if re.fullmatch(rf"{rule}(_batch\d+)?", r))


def test_hull_stage_runs_in_its_own_directory(tmp_path):
    cfg = default_config()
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


def _small_config(tmp_path):
    cfg = default_config()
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


UPSTREAM = {"hull", "hydro", "plot_hydro", "transfer_functions", "plot_linear", "linear", "modes", "plot_modes"}
AFTER_SLAMMING = {"slamming", "whipping", "superpose", "benchmark", "plot_benchmark", "plot_cases", "plot_slamming", "all"}
AFTER_WHIPPING = AFTER_SLAMMING - {"slamming", "plot_slamming"}


def test_tuning_loop_reruns_only_what_a_change_affects(tmp_path):
    """The whole workflow on a small config in batches of one case; then a slamming parameter reruns
    slamming and everything after it for every case, a whipping parameter (the damping too) reruns
    from whipping on, a time step of the histories reruns from the linear stage on but not the
    transfer functions, and an edited stiffness or offsets file reruns the hull and all after it."""
    cfg = _small_config(tmp_path)
    write_config(tmp_path, cfg)
    run_snakemake(tmp_path, "-j2")
    for key, table in io.TABLES.items():
        if not table_enabled(key, cfg):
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
    assert _rules(proc) == AFTER_SLAMMING
    assert _count(proc, "slamming") == 2 and _count(proc, "whipping") == 2
    assert _rules(plan(whipping={"n_elastic_modes": 4})) == AFTER_WHIPPING
    assert _rules(plan(whipping={"log_decrement": 0.06})) == AFTER_WHIPPING  # damping is whipping's
    planned = _rules(plan(linear={"time_step_s": 0.005}))
    assert "linear" in planned and not planned & {"hull", "hydro", "transfer_functions", "plot_linear", "modes"}

    write_config(tmp_path, _small_config(tmp_path))
    text = (tmp_path / "stiffness.csv").read_text().replace(",1.0\n", ",1.1\n")
    (tmp_path / "stiffness.csv").write_text(text)
    assert _rules(run_snakemake(tmp_path, "-n")) == set(STAGES) | UPSTREAM | AFTER_SLAMMING
    run_snakemake(tmp_path, "-j2", "hull")
    offsets = tmp_path / "offsets.csv"
    offsets.write_text("# edited by the test\n" + offsets.read_text())
    assert "hull" in _rules(run_snakemake(tmp_path, "-n"))
