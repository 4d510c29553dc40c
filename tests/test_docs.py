"""The README documents every config key and every output column (generated, so kept in step)."""

from conftest import REPO
from twostep import docs


def test_readme_reference_tables_are_up_to_date():
    text = (REPO / "README.md").read_text()
    assert docs.render(text) == text, "run: .venv/bin/python -m twostep.docs README.md"


def test_ci_runs_the_readme_test_command():
    readme = (REPO / "README.md").read_text()
    ci = (REPO / ".ci" / "run").read_text()
    command = "python3 -m venv .venv && .venv/bin/pip install -e '.[test]' && .venv/bin/pytest"
    assert command in readme and command in ci
