"""The ``twostep`` command (twostep.cli) and the workflow shipped inside the package (setup.py,
twostep.packaged): init writes a config that loads to the default run, run passes Snakemake's
options on and returns its status, summary prints the table, and a wheel carries the workflow and
runs from it without the clone."""

from __future__ import annotations

import importlib.util
import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import yaml

from conftest import REPO, planned_jobs
from twostep import __version__, cli, packaged
from twostep.config import check_config, load_config, load_schema

TWOSTEP = [sys.executable, "-m", "twostep.cli"]


def twostep(*args, cwd=None, env=None) -> subprocess.CompletedProcess:
    return subprocess.run([*TWOSTEP, *map(str, args)], capture_output=True, text=True, cwd=cwd, env=env)


def _setup_module():
    """setup.py as a module (its setup() runs only as a script)."""
    spec = importlib.util.spec_from_file_location("twostep_setup", REPO / "setup.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


# --------------------------------------------------------------------------- init
def test_init_writes_the_usual_keys_each_with_its_description(tmp_path):
    proc = twostep("init", tmp_path / "myship")
    assert proc.returncode == 0, proc.stderr
    text = (tmp_path / "myship" / "config.yaml").read_text()
    written = yaml.safe_load(text)
    schema = load_schema()["properties"]
    expected_sections = [s for s in cli.INIT_KEYS if s in schema]
    assert list(written) == expected_sections  # nothing else: hull, hydro, linear, ... take their defaults
    lines = text.splitlines()
    for section, selector in cli.INIT_KEYS.items():
        if section not in schema or schema[section].get("type") == "array":
            continue
        keys = [k for k in schema[section]["properties"] if selector is None or k in selector]  # in the schema's order
        assert list(written[section]) == keys
        for key in keys:
            i = lines.index(next(ln for ln in lines if ln.startswith(f"  {key}:")))
            comment = []
            while lines[i - 1].lstrip().startswith("#"):
                i -= 1
                comment.insert(0, lines[i].strip().removeprefix("# "))
            assert " ".join(comment) == " ".join(schema[section]["properties"][key]["description"].split())
    assert "slamming" in written and set(written["slamming"]) == {"bottom_model", "ochi_motter_k0", "momentum_slamming"}
    assert "n_strips" not in text and "hydro:" not in text
    assert str(packaged.schema_path()) in text and "twostep run" in text  # where the other defaults are
    assert max(len(ln) for ln in lines if str(packaged.schema_path()) not in ln) <= 100  # but a long install path


def test_init_config_loads_to_the_schema_defaults_and_the_repository_default_run(tmp_path):
    assert twostep("init", tmp_path / "a").returncode == 0
    written = load_config(tmp_path / "a" / "config.yaml")
    assert written == check_config({"speed": {}})  # every key at the schema's default
    assert written == load_config(REPO / "config.yaml")  # the clone's default run


def test_init_is_made_from_the_schema(tmp_path):
    """A changed default or description in the schema is what init writes (no copy to drift)."""
    schema = yaml.safe_load(packaged.schema_path().read_text())
    schema["properties"]["ship"]["properties"]["length_m"]["default"] = 200.5
    schema["properties"]["ship"]["properties"]["length_m"]["description"] = "A new description [m]"
    path = tmp_path / "schema.yaml"
    path.write_text(yaml.safe_dump(schema, sort_keys=False))
    text = cli.init_config_text(path)
    assert "  # A new description [m]\n  length_m: 200.5\n" in text
    assert yaml.safe_load(text)["ship"]["length_m"] == 200.5


def test_init_refuses_an_existing_config_and_fills_an_empty_one(tmp_path):
    target = tmp_path / "config.yaml"
    target.write_text("speed:\n  froude_number: 0.2\n")
    proc = twostep("init", tmp_path)
    assert proc.returncode == 1
    assert f"{target} exists and is not empty" in proc.stderr
    assert target.read_text() == "speed:\n  froude_number: 0.2\n"
    target.write_text("\n")
    assert twostep("init", tmp_path).returncode == 0
    assert load_config(target) == load_config(REPO / "config.yaml")
    (tmp_path / "file").write_text("x")
    proc = twostep("init", tmp_path / "file")
    assert proc.returncode == 1 and "is not a folder" in proc.stderr


# --------------------------------------------------------------------------- run
def test_run_dry_runs_the_workflow_in_a_new_folder_with_the_options_passed_on(tmp_path):
    ship = tmp_path / "my ship"  # a space: the paths are passed as arguments, not through a shell
    assert twostep("init", ship).returncode == 0
    proc = twostep("run", ship, "-n", "--quiet", "rules")
    assert proc.returncode == 0, proc.stderr
    jobs = planned_jobs(proc)
    assert {"hull", "hydro", "summary", "all"} <= set(jobs)
    assert "--cores" in proc.stderr  # the default, said
    # a target and an override, passed on to Snakemake as given
    (ship / "override.yaml").write_text("waves:\n  wavelength_over_length: [1.0]\n  wavelength_over_height: [30]\n")
    proc = twostep("run", ship, "-n", "--quiet", "rules", "--configfile", ship / "override.yaml", "-j2", "linear")
    assert proc.returncode == 0, proc.stderr
    # (Snakemake 8 lists the jobs by name, 9 in the order they run)
    assert sorted(planned_jobs(proc)) == ["hull", "hydro", "linear", "linear_batch1", "transfer_functions"]
    assert "--cores" not in proc.stderr
    assert not (tmp_path / ".snakemake").exists() and (ship / ".snakemake").is_dir()  # it ran in DIR


def test_run_in_the_current_folder_by_default(tmp_path):
    assert twostep("init", tmp_path).returncode == 0
    proc = twostep("run", "-n", "results/hull/sections.csv", "--quiet", "rules", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert planned_jobs(proc) == ["hull"]


def test_run_returns_snakemakes_exit_status_and_its_message(tmp_path):
    assert twostep("init", tmp_path).returncode == 0
    config = tmp_path / "config.yaml"
    config.write_text(config.read_text().replace("froude_number: 0.25", "froude_number: 1.5"))
    proc = twostep("run", tmp_path, "-n")
    assert proc.returncode == 1
    out = proc.stdout + proc.stderr  # Snakemake 9 prints the error on stdout, 8 on stderr
    assert "speed.froude_number" in out and "config.yaml, line" in out
    direct = subprocess.run([sys.executable, "-m", "snakemake", "--no-such-option"], capture_output=True, text=True)
    proc = twostep("run", tmp_path, "--no-such-option")
    assert proc.returncode == direct.returncode != 0


def test_run_command_adds_the_cores_only_when_the_options_give_none(monkeypatch):
    monkeypatch.delenv("SNAKEMAKE_PROFILE", raising=False)
    head = [sys.executable, "-m", "snakemake", "--snakefile", str(packaged.snakefile()), "--directory", "d"]
    assert cli.snakemake_command("d", ["-n"]) == head + ["--cores", str(cli.available_cores()), "-n"]
    for given in (["-j2"], ["-j", "2"], ["--jobs", "3"], ["-c4"], ["--cores=all"], ["--profile", "p"],
                  ["--workflow-profile", "p"]):
        assert cli.snakemake_command("d", given) == head + given
    assert "--cores" in cli.snakemake_command("d", ["--", "-j2"])  # after --: a target, not an option
    monkeypatch.setenv("SNAKEMAKE_PROFILE", "slurm")
    assert cli.snakemake_command("d", ["-n"]) == head + ["-n"]


def test_run_without_its_folder_or_config_says_what_to_run(tmp_path):
    proc = twostep("run", tmp_path / "nowhere", "-n")
    assert proc.returncode == 2 and "no folder" in proc.stderr and "twostep init" in proc.stderr
    proc = twostep("run", tmp_path, "-n")
    assert proc.returncode == 2 and f"no config.yaml in {tmp_path}" in proc.stderr and "twostep init" in proc.stderr


# --------------------------------------------------------------------------- summary, version
def test_summary_prints_the_table_or_says_what_to_run(tmp_path):
    proc = twostep("summary", tmp_path)
    assert proc.returncode == 1
    assert "results/summary.md" in proc.stderr and f"twostep run {tmp_path} -j2" in proc.stderr
    (tmp_path / "results").mkdir()
    table = "# twostep: summary of the run\n\n| case | RwFP m |\n|---|---:|\n| wl1.00_h30 | 24.8* |\n"
    (tmp_path / "results" / "summary.md").write_text(table)
    proc = twostep("summary", tmp_path)
    assert proc.returncode == 0 and proc.stdout == table
    proc = twostep("summary", cwd=tmp_path)
    assert proc.returncode == 0 and proc.stdout == table


def test_version_and_help():
    proc = twostep("--version")
    assert proc.returncode == 0 and proc.stdout.strip() == f"twostep {__version__}"
    proc = twostep("run", "--help")
    assert proc.returncode == 0 and "twostep run [DIR] [snakemake options]" in proc.stdout
    assert twostep().returncode == 2


# --------------------------------------------------------------------------- the packaged workflow
def test_every_workflow_file_is_shipped_and_found():
    """setup.py's globs take every file of the workflow (a new folder under workflow/ must be added
    there), and the package finds the workflow: the clone's files in an editable install, the
    package's copies (equal to the clone's) in a wheel."""
    shipped = set(_setup_module().workflow_files(REPO))
    files = {p.relative_to(REPO) for p in (REPO / "workflow").rglob("*") if p.is_file() and "__pycache__" not in p.parts}
    assert files <= shipped and Path("Snakefile") in shipped
    root = packaged.workflow_root()
    if packaged.IN_PACKAGE.is_dir():  # a wheel: the copies are the clone's files
        assert root == packaged.IN_PACKAGE
        for rel in shipped:
            assert (root / rel).read_bytes() == (REPO / rel).read_bytes(), rel
    else:  # an editable install: the clone itself
        assert root == REPO
    assert packaged.snakefile() == root / "Snakefile" and packaged.schema_path().is_file()


def test_a_wheel_carries_the_workflow_and_runs_without_the_clone(tmp_path):
    """A wheel built from the sources holds the Snakefile, rules, schema and report captions under
    twostep/workflow/ and the console script; unpacked alone on the path (no clone, no src/), its
    twostep runs a dry run from its own Snakefile."""
    src = tmp_path / "src"
    src.mkdir()
    for name in ("pyproject.toml", "setup.py", "MANIFEST.in", "README.md", "LICENSE", "Snakefile", "config.yaml"):
        shutil.copy(REPO / name, src / name)
    shutil.copytree(REPO / "workflow", src / "workflow", ignore=shutil.ignore_patterns("__pycache__"))
    shutil.copytree(REPO / "src", src / "src", ignore=shutil.ignore_patterns("__pycache__", "*.egg-info"))
    proc = subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "-q", "--no-deps", "-w", str(tmp_path / "dist"), str(src)],
        capture_output=True, text=True,
    )
    assert proc.returncode == 0, proc.stderr
    (wheel,) = (tmp_path / "dist").glob("twostep-*.whl")
    names = set(zipfile.ZipFile(wheel).namelist())
    for rel in _setup_module().workflow_files(REPO):
        assert f"twostep/workflow/{rel.as_posix()}" in names
    entry = next(n for n in names if n.endswith(".dist-info/entry_points.txt"))
    assert "twostep = twostep.cli:main" in zipfile.ZipFile(wheel).read(entry).decode()
    site = tmp_path / "site"
    zipfile.ZipFile(wheel).extractall(site)
    env = {**os.environ, "PYTHONPATH": str(site)}
    where = subprocess.run([sys.executable, "-c", "from twostep import packaged; print(packaged.snakefile())"],
                           capture_output=True, text=True, env=env, cwd=tmp_path)
    assert where.stdout.strip() == str(site / "twostep" / "workflow" / "Snakefile"), where.stderr
    run = tmp_path / "run"
    assert twostep("init", run, env=env).returncode == 0
    proc = twostep("run", run, "-n", "results/hull/sections.csv", "--quiet", "rules", env=env)
    assert proc.returncode == 0, proc.stderr
    assert planned_jobs(proc) == ["hull"]
