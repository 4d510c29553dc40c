# Helpers shared by the .smk files (no rules are defined here). Every path, parameter and code input comes from
# the stage registry twostep.stages (STAGES, PLOTS), which imports nothing heavy.
import json
import shlex
import sys

from twostep.config import batches, case_ids, cases
from twostep.stages import (
    PLOTS,
    STAGES,
    code_files,
    expand_cases,
    figure_paths,
    input_files,
    params_json,
    stage_tables,
)

PYTHON = shlex.quote(sys.executable)
CASES = case_ids(config)
CASE_PARAMS = cases(config)
BATCHES = batches(CASES, config["jobs"]["cases_per_batch"])
FIGURE_BATCHES = batches(CASES, config["jobs"]["figures_per_batch"])


def cases_json(ids):
    """The case parameters of the case ids ``ids`` as JSON, for a job's --cases-json."""
    # in config order (the order of the tables and figures), each case's keys sorted
    return json.dumps({c: dict(sorted(CASE_PARAMS[c].items())) for c in ids})


def job_inputs(name, ids):
    """Input tables of stage or plot ``name`` for the case ids ``ids``, its config files and code."""
    return (
        stage_tables(name, config, ids, "inputs")
        + input_files(config, name)
        + code_files(name)
    )


def job_outputs(name, ids):
    """Output tables of a stage, or the figures of a plot (each marked for the HTML report)."""
    if name in STAGES:
        return stage_tables(name, config, ids, "outputs")
    out = []
    for template in PLOTS[name].figures:
        caption, category = REPORT[template]
        out.extend(in_report(p, caption, category) for p in expand_cases(template, ids))
    return out


def in_report(path, caption, category):
    """``path`` marked for the HTML report with its caption file and category."""
    return report(path, caption=f"../report/{caption}", category=category)


def job_logs(rule, name, ids, case_logs):
    """The job's log (its console), and with ``case_logs`` the log of every case it runs."""
    logs = {"job": f"logs/{rule}.log"}
    if case_logs:
        logs["cases"] = [f"logs/{name}/{c}.log" for c in ids]
    return logs


def module_of(name):
    """The module that runs stage or plot ``name``."""
    return STAGES[name].module if name in STAGES else PLOTS[name].module


# the shell command of every job (a constant: Snakemake formats it when the job runs, so it must
# not refer to loop variables); its parameters are the job's params, set when the rule is made
STAGE_COMMAND = (
    f"{PYTHON} -m {{params.module}} --params {{params.config:q}} --cases-json {{params.cases:q}}"
    " --root . {params.log_args} > {log.job:q} 2>&1"
)


# figure -> (caption file in workflow/report, category of the HTML report)
REPORT = {
    "results/figures/hydro_coefficients.png": (
        "hydro_coefficients.rst",
        "Hydrodynamics",
    ),
    "results/figures/impact_added_mass.png": ("impact_added_mass.rst", "Hydrodynamics"),
    "results/figures/transfer_functions.png": (
        "transfer_functions.rst",
        "Linear strip theory",
    ),
    "results/figures/mode_shapes.png": ("mode_shapes.rst", "Hull girder"),
    "results/figures/slamming_{case}.png": ("slamming.rst", "Slamming"),
    "results/figures/time_history_{case}.png": ("time_history.rst", "Time histories"),
    "results/figures/relative_motion_vs_wavelength.png": ("fig3.rst", "Benchmark"),
    "results/figures/relative_motion_and_vbm_vs_height.png": ("fig45.rst", "Benchmark"),
    "results/figures/vbm_envelopes.png": ("fig6.rst", "Benchmark"),
}


# the jobs to make rules of: (rule name, stage or plot, case ids, per-case logs?)
ONCE = [(n, n, CASES, False) for n, s in STAGES.items() if not s.per_case]
ONCE += [(n, n, CASES, False) for n, p in PLOTS.items() if not p.per_case]
BATCHED = [
    (f"{n}_{b}", n, ids, True)
    for n, job in STAGES.items()
    if job.per_case
    for b, ids in BATCHES.items()
]
BATCHED += [
    (f"{n}_{b}", n, ids, False)
    for n, job in PLOTS.items()
    if job.per_case
    for b, ids in FIGURE_BATCHES.items()
]


def priority(name):
    """Scheduling priority. The chain of stages to the benchmark is the run's critical path, and
    the slamming figures need only the slamming stage: they run first, beside the whipping and
    superposition batches; then the other stages, the benchmark figures, the time histories.
    """
    return {"plot_slamming": 3, "plot_benchmark": 1, "plot_cases": 0}.get(name, 2)
