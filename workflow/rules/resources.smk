# The resources every job asks a cluster for: one thread, its memory (mem_mb) and its wall time
# (runtime, minutes), for the SLURM profile (workflow/profiles/slurm). A local run ignores them:
# Snakemake holds local jobs back only by --cores and the --resources it is given.
#
# Plain Python (no Snakemake directives), so that tests/cluster/ loads it with runpy; the rules
# (stages.smk) call job_resources and variant_resources when they are made.
import math

# Stage or figure job -> what it measured (tests/cluster/measure_resources.py, GNU time around the
# job's process, -j1, on a 2-core machine shared with other work; Snakemake's benchmark files sample
# every 0.5 s and miss the peak of sub-second jobs):
#   (peak resident memory with one case [MB], its growth per further case of the job [MB],
#    wall time with one case [s], per further case [s])
# A per-case stage or figure job's "cases" are those of its batch, a job reading every case
# (benchmark, summary, ...) those of the run, and the jobs that read no case's table grow by 0.
# Peaks with one case: the largest over 24 single-case jobs (8 wavelengths x 3 heights, the S175,
# 40 strips); growth: from there to one batch of the same 24. Checked against a batch of 72 (every
# peak 6 % to 36 % under the model's; in a second measurement two were 4 % over, linear and
# plot_cases) and the default run's batches (within 12 MB, 8 %, either side) and variant jobs.
# The sea-state stage: one 3-hour realization of the default sea state; a batch of several is
# assumed to hold each one's record to the end (not measured: the default batch is one).
MEASURED = {
    "hull": (76, 0.0, 0.73, 0.0),
    "stiffness": (72, 0.0, 0.58, 0.0),
    "hydro": (89, 0.0, 3.07, 0.0),
    "transfer_functions": (93, 0.0, 0.45, 0.0),
    "modes": (106, 0.0, 0.80, 0.0),
    "linear": (105, 0.36, 0.89, 0.031),
    "slamming": (127, 0.30, 2.19, 0.145),
    "whipping": (144, 1.74, 2.33, 0.078),
    "validity": (95, 1.92, 1.33, 0.016),
    "superpose": (114, 1.03, 1.29, 0.130),
    "stiffness_scan": (172, 2.54, 3.24, 0.196),
    "benchmark": (80, 0.06, 0.83, 0.003),
    "summary": (89, 0.11, 0.57, 0.0),
    "ensemble": (82, 0.0, 0.24, 0.0),
    "plot_hydro": (123, 0.0, 2.31, 0.032),
    "plot_linear": (126, 0.02, 1.70, 0.018),
    "plot_modes": (110, 0.0, 1.37, 0.015),
    "plot_slamming": (146, 2.07, 4.09, 0.102),
    "plot_cases": (126, 0.63, 3.89, 0.132),
    "plot_stiffness_scan": (140, 0.52, 3.22, 0.038),
    "plot_benchmark": (188, 0.90, 7.44, 0.088),
    "plot_ensemble": (124, 0.0, 1.47, 0.0),
    "sea_realization": (1855, 1855, 15.8, 15.8),
}

# What a job not in MEASURED asks for: sea_statistics and plot_seastates (180 and 134 MB, 3.4 and
# 2.8 s with one realization; their work grows with the realizations, which the table's cases do
# not count) and any new stage. More than twice the largest peak measured (a realization's), and
# it fits any cluster's ordinary node.
UNMEASURED_MB = 4000
UNMEASURED_MIN = 30

# Beside its stage a SLURM job runs two Snakemake processes (the plugin's job step and, under srun,
# the one running the job), each parsing the whole workflow, whose rules grow with the run's cases:
# 172 MB and 3.0 s with 24 cases, 202 MB and 4.8 s with 1,000 (GNU time, the job's Snakemake
# command; ps every 0.2 s in the SLURM test saw 170 MB). Per process, at no case and per case:
SNAKEMAKE_MB = 171
SNAKEMAKE_MB_PER_CASE = 0.031
SNAKEMAKE_S = 2.9
SNAKEMAKE_S_PER_CASE = 0.0018

# The measured peak times this: another hull, more strips or a finer time step than the S175's
# defaults move the peaks, and a job over its memory is killed.
MEMORY_MARGIN = 2.0
# The measured wall time times this: a cluster core can be slower than this machine's, and the
# wall times above vary threefold between repeated runs here (shared cores).
RUNTIME_MARGIN = 3.0
# No job asks for less: a job's start on a loaded network file system (importing Snakemake, numpy
# and the workflow, thousands of files) can take minutes, which the measurements on a local disk
# do not show.
MIN_RUNTIME_MIN = 10


def _request(mb, seconds, n_run):
    """The (mem_mb, runtime) a job asks for, from its stage's measured peak [MB] and wall time [s]
    in a run of ``n_run`` cases."""
    snakemake_mb = 2 * (SNAKEMAKE_MB + SNAKEMAKE_MB_PER_CASE * n_run)
    snakemake_s = 2 * (SNAKEMAKE_S + SNAKEMAKE_S_PER_CASE * n_run)
    mem = math.ceil((MEMORY_MARGIN * mb + snakemake_mb) / 100) * 100
    minutes = math.ceil(RUNTIME_MARGIN * (seconds + snakemake_s) / 60)
    return mem, max(MIN_RUNTIME_MIN, minutes)


def _per_attempt(mem, minutes):
    """Snakemake resources growing with the attempt: a retried job asks for twice, then three times."""
    return {
        "mem_mb": lambda wildcards, attempt, _m=mem: _m * attempt,
        "runtime": lambda wildcards, attempt, _t=minutes: _t * attempt,
    }


def measured_need(name, n_cases):
    """Measured peak memory [MB] and wall time [s] of stage or figure job ``name`` over
    ``n_cases`` cases, or None if it was not measured."""
    if name not in MEASURED:
        return None
    mb, mb_per_case, seconds, seconds_per_case = MEASURED[name]
    extra = max(n_cases, 1) - 1
    return mb + mb_per_case * extra, seconds + seconds_per_case * extra


def job_request(name, n_cases, n_run):
    """(mem_mb, runtime in minutes) of one job of stage or figure job ``name`` over ``n_cases``
    cases (or realizations) in a run of ``n_run`` cases, at the first attempt."""
    need = measured_need(name, n_cases)
    return (UNMEASURED_MB, UNMEASURED_MIN) if need is None else _request(*need, n_run)


def variant_request(stages, n_cases):
    """(mem_mb, runtime in minutes) of a method variant's job: its ``stages`` one after another
    in one process over ``n_cases`` cases. Its peak is the largest stage's with one case plus what
    every stage keeps per case (the process holds it to the end), its time the sum of the stages'.
    With the default config's nine cases that is within 11 % of the seven variant jobs' peaks (under
    by at most 21 MB: a process importing several stages holds a little more), which the margin
    covers.
    """
    if any(s not in MEASURED for s in stages):
        return UNMEASURED_MB, UNMEASURED_MIN
    extra = max(n_cases, 1) - 1
    mb = max(MEASURED[s][0] for s in stages) + extra * sum(
        MEASURED[s][1] for s in stages
    )
    seconds = sum(MEASURED[s][2] + extra * MEASURED[s][3] for s in stages)
    return _request(mb, seconds, n_cases)


def job_resources(name, ids):
    """The resources: of the job of stage or figure job ``name`` over the case ids ``ids``."""
    return _per_attempt(*job_request(name, len(ids), len(CASES)))


def variant_resources(variant):
    """The resources: of method variant ``variant``'s job (its stages over every case)."""
    return _per_attempt(*variant_request(variant_stages(variant), len(CASES)))


# The jobs that run on the host Snakemake runs on, not queued on the cluster: those reading every
# case to make one table (the summary, the benchmark, the ensemble) and the figures drawn once per
# run, each under 8 s measured with 72 cases (under a queue wait). The rules without a command
# (all, the per-stage targets such as `slamming`) run there anyway. Made here rather than with a
# localrules: directive, which names rules literally and warns for every one a config leaves out
# (the ensemble's with jobs.ensemble: false).
LOCAL_JOBS = {
    "summary",
    "benchmark",
    "ensemble",
    "plot_hydro",
    "plot_linear",
    "plot_modes",
    "plot_stiffness_scan",
    "plot_benchmark",
    "plot_ensemble",
}


def local_rules(once):
    """The rules of ``once`` (ONCE: rule, stage or plot, case ids, per-case logs) that run locally."""
    return [rule for rule, name, *_ in once if name in LOCAL_JOBS]


workflow.localrules(*local_rules(ONCE))
