"""The ``twostep`` command: a new run folder, the packaged workflow run in it, its summary.

::

    twostep init DIR                      # DIR/config.yaml with the keys a user usually changes
    twostep run [DIR] [snakemake options] # the workflow in DIR (default: the current folder)
    twostep summary [DIR]                 # DIR/results/summary.md of a finished run
    twostep --version

``twostep run`` is ``python -m snakemake --snakefile <the workflow's Snakefile> --directory DIR``
with the interpreter that runs ``twostep`` and every option given after DIR passed on as it is
(``-j2``, ``-n``, ``--configfile``, ``--profile``, targets). The Snakefile is the package's copy in a
wheel, the clone's own in an editable install (:mod:`twostep.packaged`). Without ``-j``/``--jobs``/
``-c``/``--cores`` (or a profile, which sets them) the run uses every core this process may use.

The config ``twostep init`` writes is made from the JSON Schema (keys, defaults and descriptions),
so that it cannot drift from it: it loads to exactly the schema's defaults, the repository's
default run.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import yaml

from twostep import __version__, packaged

#: The keys ``twostep init`` writes, by section: ``None`` for every key of the section, a tuple for
#: those keys (in the schema's order; a key the schema does not have is left out, and so is a section).
#: The ship, its speed and the waves are what a user changes first; the slamming and whipping
#: method keys are the model's choices (the bottom-impact model with the coefficient one of them
#: needs, the flare force, the initial state of the whipping and its damping); the sea states and the
#: jobs size the run.
INIT_KEYS: dict[str, tuple | None] = {
    "ship": None,
    "speed": None,
    "waves": None,
    "slamming": ("bottom_model", "ochi_motter_k0", "momentum_slamming"),
    "whipping": ("initial_state", "log_decrement"),
    "sea_states": None,
    "jobs": None,
}

#: Width of the comment lines ``twostep init`` writes (the README's 100 columns, less a margin).
COMMENT_WIDTH = 96

#: The options by which a ``twostep run`` says how many cores or jobs to use (a profile sets them).
CORES_OPTIONS = ("--cores", "--jobs", "--profile", "--workflow-profile")
CORES_SHORT = ("-c", "-j")


# --------------------------------------------------------------------------- init
def _yaml_value(value) -> str:
    """``value`` as one line of YAML (flow style: ``[0.5, 1.0]``, ``null``, ``S175``)."""
    text = yaml.safe_dump(value, default_flow_style=True, width=10**6, sort_keys=False).strip()
    return text.removesuffix("\n...").strip()


def _comment(text: str, indent: str) -> list[str]:
    """``text`` as comment lines at ``indent``, wrapped at :data:`COMMENT_WIDTH`."""
    width = max(COMMENT_WIDTH - len(indent) - 2, 40)
    return [f"{indent}# {line}" for line in textwrap.wrap(" ".join(str(text).split()), width)]


def _chosen_keys(section: dict, selector) -> list[str]:
    props = section.get("properties", {})
    return list(props) if selector is None else [k for k in props if k in selector]


def _section_lines(name: str, section: dict, selector) -> list[str]:
    """The lines of one section of the config: its description, then each chosen key at its default
    with its description above it; a list of mappings (the sea states) item by item."""
    lines = _comment(section["description"], "") if section.get("description") else []
    if section.get("type") == "array" and "properties" in section.get("items", {}):
        items = section.get("default", [])
        if not items:
            return lines + [f"{name}: []"]
        lines.append(f"{name}:")
        props = section["items"]["properties"]
        for item in items:
            for i, (key, value) in enumerate(item.items()):
                lines += _comment(props.get(key, {}).get("description", ""), "    " if i else "  ")
                lines.append(f"{'  - ' if i == 0 else '    '}{key}: {_yaml_value(value)}")
        return lines
    if "properties" not in section:
        return lines + [f"{name}: {_yaml_value(section.get('default'))}"]
    lines.append(f"{name}:")
    for key in _chosen_keys(section, selector):
        spec = section["properties"][key]
        if "default" not in spec:
            continue
        lines += _comment(spec.get("description", ""), "  ")
        lines.append(f"  {key}: {_yaml_value(spec['default'])}")
    return lines


def init_config_text(schema_path=None) -> str:
    """The text of the config.yaml ``twostep init`` writes, from the schema at ``schema_path``
    (default: the workflow's, :func:`twostep.packaged.schema_path`)."""
    path = Path(schema_path) if schema_path is not None else packaged.schema_path()
    schema = yaml.safe_load(path.read_text(encoding="utf-8"))
    header = [
        f"# twostep configuration, written by `twostep init` (twostep {__version__}). Units are in the",
        "# key names.",
        "#",
        "# Only the keys a user usually changes are here, each at its default and with its meaning:",
        "# the ship, its speed, the regular waves, the slamming and whipping methods, the sea states and",
        "# the jobs. Every other key (hull, hydro, linear, modes, the other slamming and whipping keys,",
        "# stiffness_scan, output, the method variants of the ensemble) takes the schema's default; a key",
        "# added here with a value overrides it. All of them, with their defaults, bounds and meanings:",
        "# the README's configuration table, or the schema of this install:",
        f"#   {path}",
        "#",
        "# Run:  twostep run DIR -j2   (DIR: this file's folder; -n for a dry run)",
    ]
    lines = header
    for name, selector in INIT_KEYS.items():
        if name in schema.get("properties", {}):
            lines += [""] + _section_lines(name, schema["properties"][name], selector)
    return "\n".join(lines) + "\n"


def init(directory: str) -> int:
    """``twostep init DIR``: make DIR and write its config.yaml; refuse to overwrite one."""
    folder = Path(directory)
    target = folder / "config.yaml"
    if folder.exists() and not folder.is_dir():
        return _fail(f"init: {folder} exists and is not a folder; expected a new or existing folder")
    if target.is_file() and target.read_text(encoding="utf-8", errors="replace").strip():
        return _fail(
            f"init: {target} exists and is not empty: it is left as it is. Choose another folder, or "
            f"remove it first to start again from the defaults"
        )
    folder.mkdir(parents=True, exist_ok=True)
    target.write_text(init_config_text(), encoding="utf-8")
    print(f"twostep: wrote {target}: the keys a user usually changes, at their defaults.")
    print(f"Next: edit it, then  twostep run {_shell_word(folder)} -j2")
    return 0


# --------------------------------------------------------------------------- run
def _gives_cores(args: list[str]) -> bool:
    """Whether Snakemake's options ``args`` say how many cores or jobs to use (or name a profile)."""
    for a in args:
        if a == "--":
            break
        if any(a == o or a.startswith(o + "=") for o in CORES_OPTIONS):
            return True
        if not a.startswith("--") and a[:2] in CORES_SHORT:
            return True
    return bool(os.environ.get("SNAKEMAKE_PROFILE"))


def available_cores() -> int:
    """The cores this process may run on (its CPU affinity where the system has one)."""
    try:
        return len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        return os.cpu_count() or 1


def snakemake_command(directory: str, args: list[str]) -> list[str]:
    """The command ``twostep run DIR args`` runs: Snakemake with the workflow's Snakefile in DIR,
    ``args`` passed on, and ``--cores`` (every available core) if ``args`` give no cores or jobs."""
    snakefile = packaged.snakefile()
    if not snakefile.is_file():
        raise FileNotFoundError(
            f"the workflow's Snakefile is not at {snakefile}: this twostep install lacks the workflow "
            "(reinstall it from a wheel or a clone)"
        )
    cmd = [sys.executable, "-m", "snakemake", "--snakefile", str(snakefile), "--directory", str(directory)]
    cores = [] if _gives_cores(args) else ["--cores", str(available_cores())]
    return cmd + cores + list(args)  # the user's last, as they gave them


def run(argv: list[str]) -> int:
    """``twostep run [DIR] [snakemake options]``; returns Snakemake's exit status."""
    directory, args = ".", list(argv)
    if args and not args[0].startswith("-"):
        directory, args = args[0], args[1:]
    folder = Path(directory)
    if not folder.is_dir():
        return _fail(
            f"run: no folder {folder}; expected the run folder first (twostep run DIR [snakemake options]), "
            f"made by  twostep init {_shell_word(folder)}",
            status=2,
        )
    if not (folder / "config.yaml").is_file():
        return _fail(
            f"run: no config.yaml in {folder}; expected the run's config there: twostep init "
            f"{_shell_word(folder)} writes one",
            status=2,
        )
    try:
        cmd = snakemake_command(directory, args)
    except FileNotFoundError as exc:
        return _fail(f"run: {exc}")
    if not _gives_cores(args):
        print(f"twostep: no -j/--cores given: running with --cores {available_cores()} (every core available)",
              file=sys.stderr)
    try:
        return subprocess.run(cmd).returncode
    except KeyboardInterrupt:  # Snakemake got the interrupt too and stopped its jobs
        return 130


# --------------------------------------------------------------------------- summary
def summary(directory: str) -> int:
    """``twostep summary [DIR]``: print DIR/results/summary.md."""
    from twostep.tables import TABLES

    path = Path(directory) / TABLES["summary_md"].path
    if not path.is_file():
        return _fail(
            f"summary: no {path}: the run in {directory} has not finished (or not started). "
            f"Run it:  twostep run {_shell_word(Path(directory))} -j2"
        )
    sys.stdout.write(path.read_text(encoding="utf-8"))
    return 0


# --------------------------------------------------------------------------- main
def _shell_word(path: Path) -> str:
    import shlex

    return shlex.quote(str(path))


def _fail(message: str, status: int = 1) -> int:
    print(f"twostep {message}", file=sys.stderr)
    return status


def parser() -> argparse.ArgumentParser:
    """The command line of ``twostep`` (``run`` takes Snakemake's options as they are)."""
    p = argparse.ArgumentParser(
        prog="twostep",
        description="Two-step wave loads of ships with slamming and whipping: a run folder, the "
        "workflow run in it, its summary.",
    )
    p.add_argument("--version", action="version", version=f"twostep {__version__}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")
    i = sub.add_parser("init", help="make DIR and write a commented config.yaml there",
                       description="Make DIR and write DIR/config.yaml: the keys a user usually "
                       "changes at their defaults, each with its meaning; every other key takes the "
                       "schema's default. An existing non-empty config.yaml is left as it is.")
    i.add_argument("directory", metavar="DIR")
    sub.add_parser(
        "run",
        help="run the workflow in DIR (default .), Snakemake's options passed on",
        usage="twostep run [DIR] [snakemake options] [targets]",
        description="Run the workflow with DIR/config.yaml in DIR (default: the current folder): "
        "python -m snakemake --snakefile <the workflow's Snakefile> --directory DIR, with every "
        "option after DIR passed on (-j2, -n, --configfile FILE, --profile DIR, targets) and "
        "Snakemake's exit status. Without -j/--jobs/-c/--cores (or a profile) the run uses every "
        "core available. DIR, if given, comes first. Snakemake's own options: twostep run DIR --help",
    )
    s = sub.add_parser("summary", help="print the summary table of a finished run in DIR (default .)",
                       description="Print DIR/results/summary.md, the summary table a run writes last.")
    s.add_argument("directory", metavar="DIR", nargs="?", default=".")
    return p


def main(argv: list[str] | None = None) -> int:
    """The ``twostep`` console script; returns the exit status."""
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv and argv[0] == "run" and not (len(argv) == 2 and argv[1] in ("-h", "--help")):
        return run(argv[1:])  # Snakemake's options are not ours to parse
    args = parser().parse_args(argv)
    if args.command == "init":
        return init(args.directory)
    if args.command == "summary":
        return summary(args.directory)
    if args.command == "run":  # only for its --help, which argparse has printed
        return 0
    parser().print_help()
    return 2


if __name__ == "__main__":
    sys.exit(main())
