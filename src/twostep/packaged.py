"""Where the workflow's own files are: the Snakefile, ``workflow/rules``, ``workflow/schemas``,
``workflow/report`` and ``workflow/profiles``.

A wheel (``pip install .``, or from an index) carries copies of them inside the package, under
``twostep/workflow/`` with the clone's layout (``twostep/workflow/Snakefile``,
``twostep/workflow/workflow/rules/*.smk``, ...; ``setup.py`` puts them there), so that the paths the
Snakefile gives relative to itself hold in both. An editable install (``pip install -e .``) has no
copies: the package is ``src/twostep`` of a clone, and the clone's own files are used. Nothing here
imports anything but :mod:`pathlib`.
"""

from __future__ import annotations

from pathlib import Path

#: The installed package's folder.
PACKAGE = Path(__file__).resolve().parent

#: Where a wheel puts the workflow (the clone's layout below it).
IN_PACKAGE = PACKAGE / "workflow"

#: The top of the clone, for an editable install (``src/twostep`` -> the clone).
CLONE = PACKAGE.parents[1]

#: The schema, relative to the top of the workflow (clone or copy).
SCHEMA = Path("workflow") / "schemas" / "config.schema.yaml"


def _is_workflow(root: Path) -> bool:
    return (root / "Snakefile").is_file() and (root / SCHEMA).is_file()


def workflow_root() -> Path:
    """The folder holding the Snakefile and ``workflow/``: the package's copy if there is one (a
    wheel), else the clone the package is installed from (an editable install).

    Returns the package's location even when neither holds the files (a broken install), so that
    the error names where they should be.
    """
    for root in (IN_PACKAGE, CLONE):
        if _is_workflow(root):
            return root
    return IN_PACKAGE


def snakefile() -> Path:
    """The workflow's Snakefile (see :func:`workflow_root`)."""
    return workflow_root() / "Snakefile"


def schema_path() -> Path:
    """The JSON Schema of config.yaml (see :func:`workflow_root`)."""
    return workflow_root() / SCHEMA
