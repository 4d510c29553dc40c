# twostep: wave loads of a ship in regular head waves in two steps (IST2 style).
# The rules are made from the stage registry twostep.stages (every stage's tables, config keys
# and code); the physics is in the Python package twostep. Nothing heavy is imported here.

from twostep.config import check_config, offsets_file
from twostep.offsets import read_offsets


configfile: "config.yaml"


report: "workflow/report/workflow.rst"


# Stop before any job, with a message naming the key (or the hull station and line),
# the value and what was expected.
check_config(config, workflow.source_path("workflow/schemas/config.schema.yaml"))
read_offsets(offsets_file(config), draught_m=config["ship"]["draught_m"])


include: "workflow/rules/common.smk"
include: "workflow/rules/stages.smk"


localrules:
    all,


rule all:
    default_target: True
    input:
        [stage_tables(n, config, CASES, "outputs") for n in STAGES],
        [figure_paths(n, CASES) for n in PLOTS],
