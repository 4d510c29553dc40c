# Snakemake profile: twostep's jobs as SLURM jobs (README: "Sweeps on a SLURM cluster").
#
#     .venv/bin/pip install -e '.[cluster]'      # snakemake-executor-plugin-slurm
#     .venv/bin/snakemake --profile workflow/profiles/slurm
#
# Each stage job becomes one SLURM job of one CPU, asking for the memory (mem_mb) and wall time
# (runtime) of workflow/rules/resources.smk; the aggregate jobs and the figures drawn once per run
# run on the host Snakemake runs on (localrules in the Snakefile). Snakemake stays running there
# until the sweep ends: start it in tmux or screen on a login node, or in a long interactive job
# where the cluster wants that.

executor: slurm

# SLURM jobs queued or running at once: how much of the queue one sweep may take.
jobs: 100

# The local jobs (summary, benchmark, ensemble, once-per-run figures) take about a second each:
# two at a time is plenty, and a login node is shared.
local-cores: 2

# Your cluster's partition and account, where it wants them: remove the # of the line.
default-resources:
#  slurm_partition: "<partition>"
#  slurm_account: "<account>"

# Seconds a finished job's outputs may take to show up on the submit host: a network file system
# caches directory listings for up to a minute.
latency-wait: 60

# A failed job is submitted once more, asking for twice the memory and wall time
# (resources.smk multiplies both by the attempt): a larger hull or a longer record than the
# measurements fits the second time.
retries: 1

# A job SLURM killed (time limit, memory, node failure) leaves incomplete outputs; the next run
# redoes them instead of stopping.
rerun-incomplete: true

# A sweep of many batches goes on past a failed one; the failures are listed at the end.
keep-going: true

# Batches sized for cluster jobs. A cluster job pays a queue wait (seconds to minutes) and starts
# two Snakemake processes (about 6 s: the SLURM test's jobs ran 7-13 s for 1-3 s of stage) before
# its stage runs, and a per-case stage takes 0.02-0.2 s a case (resources.smk): 100 cases a batch
# are 2-20 s of work, so the queue wait stays the order of the work rather than many times it,
# and a sweep of 10,000 cases still spreads over 100 jobs a stage. A sweep of 100 cases or fewer
# runs each stage in one job.
# These values override the jobs: section of your config.yaml; a --config on the command line
# replaces them all (give the batch sizes there too, e.g.
# --config 'jobs={cases_per_batch: 20, figures_per_batch: 20}').
config:
  jobs:
    cases_per_batch: 100
    figures_per_batch: 100
