# Helpers shared by the .smk files (no rules are defined here). Every path, parameter and code input comes from
# the stage registry twostep.stages (STAGES, PLOTS), which imports nothing heavy.
import json
import logging
import os
import re
import shlex
import sys
import time
from pathlib import Path

from twostep.config import batches, case_ids, cases, realizations, variant_config
from twostep.stages import (
    PLOTS,
    STAGES,
    code_files,
    expand_cases,
    figure_paths,
    chain_code_files,
    input_files,
    job_ids,
    params_json,
    stage_params,
    stage_tables,
    unit_ids,
    variant_layout,
)
from twostep.tables import TABLES

PYTHON = shlex.quote(sys.executable)
CASES = case_ids(config)
CASE_PARAMS = cases(config)
BATCHES = batches(CASES, config["jobs"]["cases_per_batch"])
# the realizations of the sea states: id (hs5p8_tp10p6/r1) -> the sea state's keys and the realization's number
REALIZATION_PARAMS = realizations(config)
# every id a job may run on (a wave case or a realization) -> its parameters
JOB_PARAMS = {**CASE_PARAMS, **REALIZATION_PARAMS}
REALIZATION_BATCHES = batches(
    list(REALIZATION_PARAMS), config["jobs"]["realizations_per_batch"]
)
FIGURE_BATCHES = batches(CASES, config["jobs"]["figures_per_batch"])
# method variants: name -> (its whole config, the stages it recomputes, the tables it reads from the base)
VARIANTS = {
    v: (variant_config(config, v), *variant_layout(config, v))
    for v in config["variants"]
}


def job_config(variant):
    """The whole config of method variant ``variant``."""
    return VARIANTS[variant][0]


def cases_json(ids):
    """The parameters of the case (or realization) ids ``ids`` as JSON, for a job's --cases-json."""
    # in config order (the order of the tables and figures), each case's keys sorted
    return json.dumps({c: dict(sorted(JOB_PARAMS[c].items())) for c in ids})


def job_inputs(name, ids):
    """Input tables of stage or plot ``name`` for the case ids ``ids``, its config files and code."""
    return (
        stage_tables(name, config, ids, "inputs")
        + input_files(config, name)
        + code_files(name)
    )


def job_outputs(name, ids):
    """Output tables of a stage (those of REPORT marked for the HTML report), or the figures of a
    plot (each marked for the report, with its caption from REPORT if it has one)."""
    if name in STAGES:
        tables = stage_tables(name, config, ids, "outputs")
        return [in_report(p, *REPORT[p]) if p in REPORT else p for p in tables]
    out = []
    for template in PLOTS[name].figures:
        caption, category = REPORT.get(
            template, (default_caption(name), "Other figures")
        )
        paths = expand_cases(template, ids, unit_ids(config, name, ids))
        out.extend(in_report(p, caption, category) for p in paths)
    return out


def default_caption(name):
    """The caption file of a plot missing from REPORT: workflow/report/<name without plot_>.rst."""
    caption = f"{name.removeprefix('plot_')}.rst"
    return (
        caption
        if (Path(workflow.basedir) / "workflow" / "report" / caption).is_file()
        else None
    )


def in_report(path, caption, category):
    """``path`` marked for the HTML report with its caption file (None: none) and category."""
    return report(
        path, caption=f"../report/{caption}" if caption else None, category=category
    )


def log_dir(variant):
    """The folder of the logs of method variant ``variant``'s job."""
    return f"logs/variants/{variant}"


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
# (one BLAS thread a job: the jobs themselves fill the cores, and OpenBLAS's own threads on a
# shared core slowed the batched products of the stiffness scan 10-30 times)
STAGE_COMMAND = (
    "OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 MKL_NUM_THREADS=1 "
    f"{PYTHON} -m {{params.module}} --params {{params.config:q}} --cases-json {{params.cases:q}}"
    " --root . {params.args} > {log.job:q} 2>&1"
)


# figure or table -> (caption file in workflow/report, category of the HTML report); a figure
# missing here goes to the report under "Other figures" with the caption workflow/report/<plot>.rst
# if there is one (default_caption), a table missing here not at all. The tables themselves are on
# the page results/summary.html (and summary.md on the report's first page).
REPORT = {
    "results/summary.html": ("summary_html.rst", "Summary"),
    "results/summary.csv": ("summary.rst", "Summary"),
    "results/validity.csv": ("validity.rst", "Summary"),
    "results/benchmark/table3.csv": ("table3.rst", "Benchmark"),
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
    "results/ensemble/spread.csv": ("ensemble_spread.rst", "Ensemble"),
    "results/figures/ensemble_vs_height.png": ("ensemble_vs_height.rst", "Ensemble"),
    "results/figures/ensemble_envelopes.png": ("ensemble_envelopes.rst", "Ensemble"),
    "results/figures/seastate_{sea_state}_exceedance.png": (
        "seastate_exceedance.rst",
        "Irregular seas",
    ),
    "results/figures/seastate_{sea_state}_slam_rates.png": (
        "seastate_slam_rates.rst",
        "Irregular seas",
    ),
    "results/figures/seastate_{sea_state}_largest_slam.png": (
        "seastate_largest_slam.rst",
        "Irregular seas",
    ),
}


# the ensemble and its figures only with method variants (with none they would repeat the base), the
# sea states' stages only with sea states
SKIPPED = set() if config["variants"] else {"ensemble", "plot_ensemble"}
if not REALIZATION_PARAMS:
    SKIPPED |= {"sea_realization", "sea_statistics", "plot_seastates"}
# the jobs to make rules of: (rule name, stage or plot, case ids, per-case logs?)
ONCE = [
    (n, n, CASES, False)
    for n, s in STAGES.items()
    if not s.per_case and n not in SKIPPED
]
ONCE += [
    (n, n, CASES, False)
    for n, p in PLOTS.items()
    if not p.per_case and n not in SKIPPED
]
BATCHED = [
    (f"{n}_{b}", n, ids, True)
    for n, job in STAGES.items()
    if job.per_case
    for b, ids in (
        REALIZATION_BATCHES if job.unit == "realization" else BATCHES
    ).items()
]
BATCHED += [
    (f"{n}_{b}", n, ids, False)
    for n, job in PLOTS.items()
    if job.per_case
    for b, ids in FIGURE_BATCHES.items()
]
# a method variant: one job running its own stages in order for every case (a job's start-up, about
# 0.3 s, paid once per variant), named variant_<variant> (its --stages in the job's command)
VARIANT_JOBS = [(f"variant_{v}", v) for v, (_, own, _) in VARIANTS.items() if own]


def variant_stages(variant):
    """The stages method variant ``variant`` recomputes, in order."""
    return VARIANTS[variant][1]


def variant_priority(variant):
    """A variant that reads nothing of the base (it recomputes the hull) starts with the base."""
    return 2 if not VARIANTS[variant][2] else 1


def variant_inputs(variant):
    """The tables a variant's job reads from the base, its files and the code of its stages."""
    own, reused, vcfg = (
        variant_stages(variant),
        VARIANTS[variant][2],
        job_config(variant),
    )
    made = set(variant_outputs_of(variant))
    tables = [
        p
        for n in own
        for p in stage_tables(n, vcfg, CASES, "inputs", variant=variant, reused=reused)
    ]
    files = [f for n in own for f in input_files(vcfg, n)] + chain_code_files(own)
    return list(dict.fromkeys([p for p in tables if p not in made] + files))


def variant_outputs_of(variant):
    """Every table a variant's job writes: its own stages' outputs under results/variants/<variant>/."""
    vcfg = job_config(variant)
    return list(
        dict.fromkeys(
            p
            for n in variant_stages(variant)
            for p in stage_tables(n, vcfg, CASES, "outputs", variant=variant)
        )
    )


def variant_logs(rule, variant):
    """The variant job's log, and the log of every case of each of its per-case stages."""
    cases = [
        f"{log_dir(variant)}/{n}/{c}.log"
        for n in variant_stages(variant)
        if STAGES[n].per_case
        for c in CASES
    ]
    return {"job": f"{log_dir(variant)}/{rule}.log", "cases": cases}


def variant_params(variant):
    """The parameters of each of the variant's stages, as one JSON mapping stage -> params."""
    vcfg = job_config(variant)
    return json.dumps(
        {n: stage_params(vcfg, n) for n in variant_stages(variant)}, sort_keys=True
    )


def variant_args(variant):
    reused = ",".join(sorted(VARIANTS[variant][2]))
    return (
        f"--stages {','.join(variant_stages(variant))} --variant {variant}"
        + (f" --reused {reused}" if reused else "")
        + f" --log-dir {log_dir(variant)}"
    )


def variant_outputs():
    """Every table of every method variant's own stages."""
    return [p for v in VARIANTS for p in variant_outputs_of(v)]


def priority(name):
    """Scheduling priority. The chain of stages to the benchmark is the run's critical path, and
    the slamming figures need only the slamming stage: they run first, beside the whipping and
    superposition batches; then the other stages, the benchmark figures, the time histories.
    """
    return {"plot_slamming": 3, "plot_benchmark": 1, "plot_cases": 0}.get(name, 2)


# --------------------------------------------------------------------------- the console
# Snakemake's block of every job (input, output, log, reason: most of its output) goes to
# logs/snakemake.log, not to the terminal; the terminal keeps the job counts, the progress, every
# warning and error (a failed job's block with its log, and the log's last line), and the summary
# table at the end. `-p` (--printshellcmds) or --verbose give Snakemake's whole output there.
RUN_LOG = "logs/snakemake.log"
RUN = {"start": None, "failed_logs": [], "log": RUN_LOG}
CONSOLE_HIDDEN_TEXT = re.compile(
    r"(Select jobs to execute\.\.\.|Execute \d+ jobs\.\.\.|Assuming unrestricted shared "
    r"filesystem usage\.|Using shell: .*|Provided cores: .*|Rules claiming more threads will be "
    r"scaled down\.|Complete log\(s\): .*)"
)


def watch_console():
    """Note the log of every failed job; keep the per-job blocks off the terminal (see above)."""
    try:
        from snakemake.logging import LogEvent, get_event, logger
    except ImportError:  # Snakemake 8's logging
        watch_console_snakemake8()
        return
    settings = workflow.output_settings
    verbose = settings is None or settings.verbose or settings.printshellcmds
    hidden = {
        LogEvent.JOB_INFO,
        LogEvent.GROUP_INFO,
        LogEvent.JOB_FINISHED,
        LogEvent.WORKFLOW_STARTED,
        LogEvent.RESOURCES_INFO,
    }

    def keep(record):
        event = get_event(record)
        if event == LogEvent.JOB_ERROR:
            RUN["failed_logs"].extend(list(getattr(record, "log", None) or [])[:1])
        if verbose:
            return True
        return event not in hidden and not CONSOLE_HIDDEN_TEXT.fullmatch(
            str(record.msg or "")
        )

    for handler in logger.handlers:
        if handler.name == "DefaultStreamHandler":
            handler.addFilter(keep)


def start_run_log():
    """At the start of a run: Snakemake's whole output from here on to RUN_LOG (overwritten)."""
    RUN["start"] = time.time()
    try:
        from snakemake.logging import DefaultFilter, DefaultFormatter, logger

        keep = DefaultFilter(None, False, False, False, False)  # nothing quiet
    except (ImportError, TypeError):  # Snakemake 8's logging: its own log of the run
        start_run_log_snakemake8()
        return
    Path(RUN_LOG).parent.mkdir(parents=True, exist_ok=True)
    handler = logging.FileHandler(RUN_LOG, mode="w")
    handler.setFormatter(DefaultFormatter())
    handler.addFilter(keep)
    handler.setLevel(logging.INFO)
    logger.addHandler(handler)


# Snakemake 8 (no LogEvent): the same console from its own logger. Its per-job blocks are the records
# that open with the job's rule (the word rule or localrule, the name, a colon), each after a time
# stamp and between empty records; they stay in Snakemake's own log of the run (.snakemake/log/),
# where it writes all of its output.
SNAKEMAKE8_HIDDEN_TEXT = re.compile(
    r"(\s*(local)?(rule|checkpoint) \w+:\n.*|\s*\[\w{3} \w{3} +\d+ [\d:]+ \d{4}\]|\s*)",
    re.DOTALL,
)


def watch_console_snakemake8():
    """Snakemake 8: note the log of every failed job (its job_error messages)."""
    try:
        from snakemake.logging import logger
    except ImportError:
        return

    def note_failure(msg):
        if msg.get("level") == "job_error":
            RUN["failed_logs"].extend(list(msg.get("log") or [])[:1])

    if isinstance(getattr(logger, "log_handler", None), list):
        logger.log_handler.append(note_failure)


def start_run_log_snakemake8():
    """Snakemake 8, at the start of a run: name its own log of the run, and keep the per-job
    blocks off the terminal (not with -p or --verbose)."""
    try:
        from snakemake.logging import logger
    except ImportError:
        return
    path = logger.get_logfile() if hasattr(logger, "get_logfile") else None
    if path:
        RUN["log"] = os.path.relpath(path)
    settings = workflow.output_settings
    if settings is None or settings.verbose or settings.printshellcmds:
        return
    stream = getattr(logger, "stream_handler", None)
    if stream is not None:
        stream.addFilter(
            lambda record: not SNAKEMAKE8_HIDDEN_TEXT.fullmatch(str(record.msg or ""))
            and not CONSOLE_HIDDEN_TEXT.fullmatch(str(record.msg or ""))
        )


def console_is_silent():
    """Whether Snakemake was asked to print nothing (--quiet all)."""
    quiet = getattr(workflow.output_settings, "quiet", None) or ()
    return "all" in {getattr(q, "name", str(q)).lower() for q in quiet}


def print_summary():
    """At the end of a successful run: results/summary.md, if this run wrote it."""
    path = Path(TABLES["summary_md"].path)
    if console_is_silent() or not path.is_file():
        return
    if RUN["start"] is not None and path.stat().st_mtime < RUN["start"] - 1:
        return
    print(f"\nSnakemake's log of the run: {RUN['log']}; one log per job in logs/.\n")
    print(path.read_text(), end="", flush=True)


def print_failures():
    """At the end of a failed run: the last line of every failed job's log (its error)."""
    if console_is_silent():
        return
    for log in dict.fromkeys(RUN["failed_logs"]):
        path = Path(log)
        text = path.read_text(errors="replace") if path.is_file() else ""
        lines = [ln for ln in text.splitlines() if ln.strip()]
        print(f"twostep: {log}: {lines[-1] if lines else '(empty)'}", file=sys.stderr)
    print(f"twostep: Snakemake's log of the run: {RUN['log']}", file=sys.stderr)


watch_console()
