#!/usr/bin/env bash
# The SLURM profile tested for real (README: "Sweeps on a SLURM cluster"): a one-node SLURM cluster
# on this machine runs a small sweep through workflow/profiles/slurm, and its results must equal
# those of the same sweep run locally, file by file.
#
#     bash tests/cluster/run_slurm_test.sh          # as root: it installs packages and starts daemons
#
# 1. installs Debian's slurm-wlm and munge (apt-get) if they are missing, and the project's `cluster`
#    extra (snakemake-executor-plugin-slurm) into the venv (TWOSTEP_VENV, default .venv), pinned to
#    the packages the venv already has so that the environment under test does not change;
# 2. writes a slurm.conf for one node (this host, its CPUs and memory; proctrack/linuxproc,
#    task/none, no cgroups: it runs in a container; memory limits enforced by polling, every
#    second), starts munged, slurmctld and slurmd, waits for the node to be idle, and checks that the
#    cluster kills a job over its memory (so that the sweep's jobs passing says their mem_mb is
#    enough);
# 3. runs tests/cluster/config.yaml (two wave cases, a short sea state, no variants) with --profile workflow/profiles/slurm
#    in a scratch folder, and checks that every job of the run either went through SLURM (the
#    plugin's submission lines; each job COMPLETED in SLURM's job-completion log, given one CPU and
#    the memory and wall time of workflow/rules/resources.smk, and not over its memory) or is a
#    local rule, the stage jobs the first and the summary and benchmark the second;
# 4. runs the same sweep locally (snakemake -j2) and compares the two results/ byte for byte (CSV
#    tables, summary) and with benchmarks/compare_results.py at tolerance 0;
# 5. stops the daemons it started (by their pid files) and removes its slurm.conf.
#
# Exit 0 on success, and 0 with a line starting "SKIPPED" when the packages cannot be installed
# (no network, not root); any other failure exits non-zero. The scratch folder is removed on
# success and kept on failure (its path is printed), with the daemons' logs under slurm/log/.
set -euo pipefail

repo=$(cd "$(dirname "$0")/../.." && pwd)
venv=${TWOSTEP_VENV:-$repo/.venv}
py=$venv/bin/python
t0=$(date +%s)
say() { echo "slurm test: $*"; }
skip() {
    echo "SKIPPED: slurm test: $*"
    exit 0
}
fail() {
    echo "slurm test: FAILED: $*" >&2
    exit 1
}
elapsed() { echo "$(($(date +%s) - t0)) s"; }

[ -x "$py" ] || fail "no Python at $py (set TWOSTEP_VENV to the project's venv)"

work=$(mktemp -d /tmp/twostep-slurm.XXXXXX)
chmod 755 "$work"
cluster=$work/slurm
conf=/etc/slurm/slurm.conf
marker="# written by twostep's tests/cluster/run_slurm_test.sh"
started=()
cleanup() {
    status=$?
    set +e
    if [ -f "$cluster/slurmctld.pid" ] && [ -f "$conf" ] && head -n 1 "$conf" | grep -qF "$marker"; then
        scontrol shutdown > /dev/null 2>&1
    fi
    # slurmctld and slurmd end on the shutdown (up to 10 s, else SIGTERM), then munged on SIGTERM
    for pidfile in "${started[@]}"; do
        [ -f "$pidfile" ] || continue
        pid=$(cat "$pidfile")
        for _ in $(seq 50); do kill -0 "$pid" 2> /dev/null || break; sleep 0.2; done
        kill "$pid" 2> /dev/null
    done
    [ -f "$cluster/munge/munged.pid" ] && kill "$(cat "$cluster/munge/munged.pid")" 2> /dev/null
    if [ -f "$conf" ] && head -n 1 "$conf" | grep -qF "$marker"; then
        rm -f "$conf"
    fi
    if [ $status -eq 0 ]; then
        rm -rf "$work"
    else
        echo "slurm test: the scratch folder is kept: $work (daemon logs in $cluster/log/)" >&2
    fi
}
trap cleanup EXIT

# --------------------------------------------------------------------------- 1. packages
if ! command -v slurmctld > /dev/null || ! command -v slurmd > /dev/null || ! command -v munged > /dev/null; then
    [ "$(id -u)" = 0 ] || skip "slurm-wlm and munge are not installed, and installing them needs root"
    say "installing slurm-wlm and munge (apt-get)"
    t=$(date +%s)
    apt_log=$work/apt.log
    if ! { apt-get update -q && DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends slurm-wlm munge; } > "$apt_log" 2>&1; then
        tail -n 5 "$apt_log"
        skip "apt-get could not install slurm-wlm and munge (above: the end of its output)"
    fi
    say "apt-get: $(($(date +%s) - t)) s"
fi
[ "$(id -u)" = 0 ] || skip "the SLURM daemons of the test cluster run as root"

# the cluster extra of pyproject.toml, installed without changing what the venv has
mapfile -t extra < <("$py" -c '
import sys, tomllib
extras = tomllib.load(open(sys.argv[1], "rb"))["project"].get("optional-dependencies", {})
print("\n".join(extras.get("cluster", [])))' "$repo/pyproject.toml")
[ ${#extra[@]} -gt 0 ] || fail "pyproject.toml has no [project.optional-dependencies] cluster extra"
t=$(date +%s)
pins=$work/pins.txt
"$py" -m pip freeze --exclude-editable 2> /dev/null | grep -v ' @ ' > "$pins" || true
if ! "$py" -m pip install -q -c "$pins" "${extra[@]}" > "$pins.log" 2>&1; then
    grep -v '^WARNING: Location' "$pins.log" | tail -n 5
    skip "pip could not install the cluster extra (${extra[*]}) beside the venv's packages"
fi
say "pip install ${extra[*]}: $(($(date +%s) - t)) s ($("$py" -m pip show snakemake-executor-plugin-slurm 2> /dev/null | sed -n 's/^Version: /plugin /p'), $(slurmctld -V))"

# --------------------------------------------------------------------------- 2. the cluster

if [ -f "$conf" ] && ! head -n 1 "$conf" | grep -qF "$marker"; then
    fail "$conf exists and is not this test's: this machine has a SLURM cluster of its own"
fi
mkdir -p "$cluster"/{log,state,spool,munge,key}
chmod 755 "$cluster/munge"  # the socket's folder: every user's clients reach munged there
chmod 700 "$cluster/key"
mungekey -c -k "$cluster/key/munge.key" 2> /dev/null \
    || dd if=/dev/urandom of="$cluster/key/munge.key" bs=1024 count=1 status=none
chmod 400 "$cluster/key/munge.key"
munged --force --socket="$cluster/munge/munge.socket" --key-file="$cluster/key/munge.key" \
    --pid-file="$cluster/munge/munged.pid" --log-file="$cluster/log/munged.log" \
    --seed-file="$cluster/key/munged.seed"

host=$(hostname -s)
memory=$(slurmd -C | sed -n 's/.*RealMemory=\([0-9]*\).*/\1/p')
# the controller's and the node daemon's ports: not SLURM's defaults (6817, 6818), so that a test
# run never talks to a real cluster's daemons on this host
cat > "$conf" << EOF
$marker (removed when it ends)
ClusterName=twostep
SlurmctldHost=$host
SlurmctldPort=16817
SlurmdPort=16818
AuthType=auth/munge
AuthInfo=socket=$cluster/munge/munge.socket
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$cluster/state
SlurmdSpoolDir=$cluster/spool
SlurmctldPidFile=$cluster/slurmctld.pid
SlurmdPidFile=$cluster/slurmd.pid
SlurmctldLogFile=$cluster/log/slurmctld.log
SlurmdLogFile=$cluster/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SwitchType=switch/none
JobAcctGatherType=jobacct_gather/linux
JobAcctGatherFrequency=task=1
JobAcctGatherParams=OverMemoryKill
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc=$cluster/log/jobcomp.txt
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
ReturnToService=2
MinJobAge=600
NodeName=$host CPUs=$(nproc) RealMemory=$memory State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
slurmctld
started+=("$cluster/slurmctld.pid")
slurmd
started+=("$cluster/slurmd.pid")
for _ in $(seq 60); do
    state=$(sinfo -h -n "$host" -o %t 2> /dev/null || true)
    [ "$state" = idle ] && break
    sleep 0.5
done
[ "$state" = idle ] || fail "node $host is '$state', not idle, 30 s after slurmd started"
say "one-node cluster up: $host, $(nproc) CPUs, $memory MB ($(elapsed))"

# the cluster enforces a job's memory: a step using 300 MB in a 60 MB job is killed
hog=$(sbatch --parsable --mem 60 -t 2 -o "$work/hog.out" --wrap \
    "srun -n1 $py -c 'import time; a = bytearray(300 << 20); a[::4096] = bytes(len(a[::4096])); time.sleep(5)'")
for _ in $(seq 60); do
    grep -q "JobId=$hog " "$cluster/log/jobcomp.txt" 2> /dev/null && break
    sleep 0.5
done
grep -q "JobId=$hog .*JobState=\(FAILED\|OUT_OF_MEMORY\|CANCELLED\)" "$cluster/log/jobcomp.txt" \
    || fail "a job over its memory was not killed: $(grep "JobId=$hog " "$cluster/log/jobcomp.txt" || echo 'no record')"
say "a job over its memory is killed ($(grep -c 'exceeded memory limit' "$cluster/log/slurmd.log") kill(s) in slurmd.log)"

# --------------------------------------------------------------------------- 3. the sweep on SLURM
snakemake=("$py" -m snakemake -s "$repo/Snakefile")
mkdir -p "$work/slurm-run" "$work/local-run"
cp "$repo/tests/cluster/config.yaml" "$work/slurm-run/config.yaml"
cp "$repo/tests/cluster/config.yaml" "$work/local-run/config.yaml"
# the plugin's status check: squeue (sacct needs slurmdbd; SLURM keeps a finished job for squeue
# MinJobAge = 600 s), every 2 s instead of 40 s (the test's jobs take seconds)
t=$(date +%s)
if ! (cd "$work" && "${snakemake[@]}" -d slurm-run --profile "$repo/workflow/profiles/slurm" \
    --slurm-status-command squeue --slurm-init-seconds-before-status-checks 2 \
    --slurm-keep-successful-logs --verbose) > "$work/slurm-run.log" 2>&1; then
    tail -n 40 "$work/slurm-run.log"
    fail "the sweep through the SLURM profile failed (above: the end of $work/slurm-run.log)"
fi
slurm_s=$(($(date +%s) - t))

# every job of the run: through SLURM (a submission line of the plugin) or local (a localrule block)
"$py" - "$work/slurm-run.log" "$cluster/log/jobcomp.txt" "$cluster/log/slurmd.log" "$repo" << 'EOF' || fail "the jobs did not go where they should"
import re, runpy, sys
log, jobcomp = (open(p).read() for p in sys.argv[1:3])
submitted = dict(re.findall(r"submitted with SLURM jobid (\d+) \(log: .*?/rule_(\w+)/", log))
local = set(re.findall(r"^localrule (\w+):", log, re.M))
# every job of the run: the job-count table Snakemake prints first
table = re.search(r"^Job stats:\njob +count\n[- ]+\n(.*?)\ntotal +\d+", log, re.M | re.S)
planned = set(re.findall(r"^(\w+) +\d+$", table.group(1), re.M)) if table else set()
done = dict(re.findall(r"JobId=(\d+) .*?JobState=(\w+)", jobcomp))
print(f"slurm test: {len(submitted)} jobs through SLURM: {', '.join(sorted(submitted.values()))}")
print(f"slurm test: {len(local)} local jobs: {', '.join(sorted(local))}")
bad = []
if not planned or planned != set(submitted.values()) | local:
    bad.append(f"the run's jobs {sorted(planned)} are not those submitted to SLURM and run locally")
if local & set(submitted.values()):
    bad.append(f"local rules submitted to SLURM: {sorted(local & set(submitted.values()))}")
# each job asked SLURM for the memory and wall time of resources.smk (the sweep's 2 cases are one
# batch, its sea state's one realization another), and got them
class Workflow:
    def localrules(self, *names):
        pass
res = runpy.run_path(f"{sys.argv[4]}/workflow/rules/resources.smk", init_globals={"workflow": Workflow(), "ONCE": []})
record = {m.group(1): m.group(0) for m in re.finditer(r"JobId=(\d+) .*", jobcomp)}
for jobid, rule in submitted.items():
    if done.get(jobid) != "COMPLETED":
        bad.append(f"SLURM job {jobid} ({rule}): {done.get(jobid, 'not in the job-completion log')}")
        continue
    stage = re.sub(r"_batch\d+$", "", rule)
    mem, minutes = res["job_request"](stage, 1 if stage == "sea_realization" else 2, 2)
    got = re.search(r"TimeLimit=(\d+) .*Tres=cpu=(\d+),mem=(\d+)M", record[jobid])
    if got is None or tuple(map(int, got.groups())) != (minutes, 1, mem):
        bad.append(f"SLURM job {jobid} ({rule}): asked for 1 CPU, {mem} MB, {minutes} min; got {record[jobid]}")
from datetime import datetime
took = sorted(
    (datetime.fromisoformat(e) - datetime.fromisoformat(b)).total_seconds()
    for j, b, e in re.findall(r"JobId=(\d+) .*?StartTime=(\S+) EndTime=(\S+)", jobcomp)
    if j in submitted
)
if took:
    print(f"slurm test: SLURM jobs ran {took[0]:.0f}-{took[-1]:.0f} s each (median {took[len(took) // 2]:.0f} s)")
expected = {"hull", "hydro", "modes", "linear_batch1", "slamming_batch1", "whipping_batch1", "superpose_batch1"}
if not expected <= set(submitted.values()):
    bad.append(f"stage jobs not submitted to SLURM: {sorted(expected - set(submitted.values()))}")
if not {"summary", "benchmark"} <= local:
    bad.append(f"aggregate jobs not run locally: {sorted({'summary', 'benchmark'} - local)}")
slurmd = open(sys.argv[3]).read()
over = set(re.findall(r"StepId=(\d+)\.\w+ exceeded memory limit", slurmd))
over |= set(re.findall(r"\[(\d+)\.\w+\] error: Exceeded job memory limit", slurmd))
if over & set(submitted):
    bad.append(f"SLURM jobs over their memory: {sorted(submitted[j] for j in over & set(submitted))}")
for b in bad:
    print(f"slurm test: {b}", file=sys.stderr)
sys.exit(1 if bad else 0)
EOF
say "sweep through SLURM: $slurm_s s"

# --------------------------------------------------------------------------- 4. the same sweep locally
t=$(date +%s)
if ! (cd "$work" && "${snakemake[@]}" -d local-run -j2) > "$work/local-run.log" 2>&1; then
    tail -n 40 "$work/local-run.log"
    fail "the local sweep failed (above: the end of $work/local-run.log)"
fi
say "the same sweep locally: $(($(date +%s) - t)) s"

# byte for byte: every table and the summary (the figures are PNGs whose bytes may carry metadata)
(cd "$work/slurm-run/results" && find . -type f \( -name '*.csv' -o -name '*.csv.gz' -o -name '*.md' \) | sort) > "$work/files-slurm"
(cd "$work/local-run/results" && find . -type f \( -name '*.csv' -o -name '*.csv.gz' -o -name '*.md' \) | sort) > "$work/files-local"
diff "$work/files-slurm" "$work/files-local" > /dev/null \
    || fail "the two runs wrote different files: $(diff "$work/files-slurm" "$work/files-local" | head -n 5)"
differ=0
while read -r f; do
    cmp -s "$work/slurm-run/results/$f" "$work/local-run/results/$f" || { echo "slurm test: differs: $f" >&2; differ=$((differ + 1)); }
done < "$work/files-slurm"
[ "$differ" -eq 0 ] || fail "$differ of $(wc -l < "$work/files-slurm") files differ between the SLURM and the local run"
"$py" "$repo/benchmarks/compare_results.py" "$work/local-run/results" "$work/slurm-run/results" --tol 0 > "$work/compare.txt" \
    || { grep -v 'max rel 0.00e+00$' "$work/compare.txt"; fail "compare_results.py found differences"; }
say "results equal: $(wc -l < "$work/files-slurm") files byte for byte, compare_results.py at tolerance 0"

say "passed in $(elapsed)"
