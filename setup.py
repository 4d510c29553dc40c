"""The one build step pyproject.toml cannot state: copies of the workflow's files in the package.

``Snakefile`` and ``workflow/{rules,schemas,report,profiles}`` stay where they are in the clone
(``snakemake -j2`` at its top runs them); a wheel carries copies of them under
``twostep/workflow/`` with the same layout, so that the paths the Snakefile gives relative to
itself hold there too, and ``twostep run`` finds them (:mod:`twostep.packaged`). An editable
install gets no copies: it uses the clone's own files. Everything else is in pyproject.toml.
"""

from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py

#: The workflow's files, as globs relative to the top of the repository (``**`` recursive).
WORKFLOW_FILES = (
    "Snakefile",
    "workflow/rules/*.smk",
    "workflow/schemas/*.yaml",
    "workflow/report/*.rst",
    "workflow/profiles/**/*",
)

#: Where they go inside the package.
PACKAGE_FOLDER = Path("twostep") / "workflow"


def workflow_files(top: Path) -> list[Path]:
    """The workflow's files below ``top``, relative to it, sorted (no folders, no caches)."""
    found = {p for pattern in WORKFLOW_FILES for p in top.glob(pattern) if p.is_file()}
    return sorted(p.relative_to(top) for p in found if "__pycache__" not in p.parts)


class BuildPyWithWorkflow(build_py):
    """``build_py`` that also copies :data:`WORKFLOW_FILES` into ``twostep/workflow/``."""

    def run(self):
        super().run()
        if getattr(self, "editable_mode", False):  # the clone's own files are used
            return
        top = Path(__file__).resolve().parent
        files = workflow_files(top)
        if not any(f.name == "Snakefile" for f in files):
            raise FileNotFoundError(f"no Snakefile in {top}: a wheel without the workflow would not run")
        for rel in files:
            target = Path(self.build_lib) / PACKAGE_FOLDER / rel
            self.mkpath(str(target.parent))
            self.copy_file(str(top / rel), str(target), preserve_mode=False)


if __name__ == "__main__":
    setup(cmdclass={"build_py": BuildPyWithWorkflow})
