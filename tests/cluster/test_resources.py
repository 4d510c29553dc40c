"""The cluster resources of the jobs (workflow/rules/resources.smk): every job with a command asks
for one CPU and the memory and wall time its stage's measurements give for the cases it runs, more
for a larger batch and for a retry. The SLURM run itself is tests/cluster/run_slurm_test.sh."""

from __future__ import annotations

import os
import re
import runpy
import subprocess

from conftest import REPO, SNAKEFILE, SNAKEMAKE, default_config, write_config


class _Workflow:
    """What resources.smk needs of Snakemake's ``workflow`` when loaded outside a Snakefile."""

    def localrules(self, *names):
        self.local = names


def _resources_smk(**names):
    return runpy.run_path(str(REPO / "workflow/rules/resources.smk"), init_globals={"workflow": _Workflow(), "ONCE": [], **names})


def _dry_run_jobs(workdir):
    """Rule -> (its resources, its command) of every job a verbose dry run plans."""
    cmd = [*SNAKEMAKE, "-s", str(SNAKEFILE), "-d", str(workdir), "-n", "--verbose", "-p"]
    proc = subprocess.run(cmd, capture_output=True, text=True, env={**os.environ, "PYTHONUNBUFFERED": "1"})
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    jobs = {}
    for block in re.split(r"\n(?=(?:local)?rule \w+:\n)", proc.stdout + proc.stderr):
        head = re.match(r"(?:local)?rule (\w+):\n", block)
        if not head:
            continue
        resources = re.search(r"^\s+resources: (.*)$", block, re.M)
        threads = re.search(r"^\s+threads: (\d+)$", block, re.M)
        values = dict(kv.split("=", 1) for kv in resources.group(1).split(", ")) if resources else {}
        values["threads"] = int(threads.group(1)) if threads else 1
        jobs[head.group(1)] = (values, block)
    return jobs


def test_every_job_asks_for_one_cpu_and_its_measured_memory_and_time(tmp_path):
    cfg = default_config()  # with the method variants and the sea state: their jobs too
    cfg["waves"] = {"wavelength_over_length": [0.5, 1.0, 2.0, 3.0], "wavelength_over_height": [30, 20, 10]}
    cfg["jobs"].update(cases_per_batch=5, figures_per_batch=12)  # batches of 5, 5 and 2 cases
    write_config(tmp_path, cfg)
    jobs = _dry_run_jobs(tmp_path)
    res = _resources_smk()
    sizes = {"1": 5, "2": 5, "3": 2}
    checked = set()
    for rule, (values, block) in jobs.items():
        if rule == "all":
            continue
        assert values["threads"] == 1, rule
        stage = re.sub(r"_batch\d+$", "", rule)
        if rule.startswith("variant_"):
            stages = re.search(r"--stages ([\w,]+)", block).group(1).split(",")
            expected = res["variant_request"](stages, 12)
        else:
            if stage == "sea_realization":
                n = cfg["jobs"]["realizations_per_batch"] if "realizations_per_batch" in cfg["jobs"] else 1
            elif stage == rule or stage.startswith("plot_"):
                n = 12  # every case, or one figure batch of 12
            else:
                n = sizes[rule.rsplit("_batch", 1)[1]]
            expected = res["job_request"](stage, n, 12)
        assert (int(values["mem_mb"]), int(values["runtime"])) == expected, rule
        checked.add(stage)
    # every stage and figure job of the table is in this run, and asked what the table gives it
    assert set(res["MEASURED"]) <= checked
    assert {"variant_wagner", "variant_stf_smith"} <= set(jobs)


def test_a_larger_batch_and_a_retry_ask_for_more():
    res = _resources_smk()
    for stage in ("linear", "slamming", "whipping", "validity", "superpose", "stiffness_scan"):
        small, large = res["job_request"](stage, 1, 100), res["job_request"](stage, 100, 100)
        assert res["measured_need"](stage, 100)[0] > res["measured_need"](stage, 1)[0], stage
        assert large[0] >= small[0] and large[1] >= small[1], stage  # (rounded up to 100 MB, 1 min)
        mb, seconds = res["measured_need"](stage, 100)
        # the request covers the measured need with its margins and the two Snakemake processes
        assert large[0] >= res["MEMORY_MARGIN"] * mb + 2 * res["SNAKEMAKE_MB"], stage
        assert large[1] * 60 >= res["RUNTIME_MARGIN"] * seconds, stage
    resources = res["_per_attempt"](600, 10)
    assert resources["mem_mb"](None, 2) == 1200 and resources["runtime"](None, 2) == 20
    assert res["job_request"]("sea_statistics", 1, 100) == (res["UNMEASURED_MB"], res["UNMEASURED_MIN"])
