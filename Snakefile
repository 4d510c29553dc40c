# twostep: wave loads of a ship in regular head waves in two steps (IST2 style).
# The rules are made from the stage registry twostep.stages (every stage's tables, config keys
# and code); the physics is in the Python package twostep. Nothing heavy is imported here.

import sys

from twostep.checks import check_config_files, check_workflow, run_warnings

# YAML syntax errors, keys given twice and YTE templates stop here with their file line,
# before Snakemake reads the config (its own loader names no line).
check_config_files(["config.yaml", *workflow.configfiles])


# A config gives the keys it changes, the schema's defaults the rest (check_workflow).
configfile: "config.yaml"


report: "workflow/report/workflow.rst"


# Stop before any job, with a message naming the key (with its file and line) or the input
# file and line, the value and what was expected: the config, the hull files it names and the
# cross-checks between them (twostep.checks). Legal values outside the method give warnings.
check_workflow(
    workflow, config, workflow.source_path("workflow/schemas/config.schema.yaml")
)

# jobs.ensemble: false runs the base alone (a --config cannot empty a mapping, Snakemake merges them)
if not config["jobs"]["ensemble"]:
    config["variants"] = {}


include: "workflow/rules/common.smk"
include: "workflow/rules/resources.smk"
include: "workflow/rules/stages.smk"


localrules:
    all,


rule all:
    default_target: True
    input:
        [
            stage_tables(n, config, job_ids(config, n), "outputs")
            for n in STAGES
            if n not in SKIPPED
        ],
        [figure_paths(n, CASES, config) for n in PLOTS if n not in SKIPPED],
        variant_outputs(),


# Snakemake's per-job output goes to logs/snakemake.log from the start of a run (common.smk).
onstart:
    start_run_log()


# The end of a successful run repeats the warnings about values outside the method's accuracy
# and prints the summary table (results/summary.md, written by the last job).
onsuccess:
    for warning in run_warnings(config):
        print(f"twostep WARNING (outside the method): {warning}", file=sys.stderr)
    print_summary()


# A failed run names the failed jobs' logs with their last line (the error).
onerror:
    print_failures()
