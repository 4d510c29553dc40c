"""Stage ``benchmark``: our Table 3 items beside those of the 1999 comparative study.

Reads every case's ``summary.csv`` and the study's Table 3 shipped with the package
(``twostep/data/watanabe1999_table3.csv``); writes ``results/benchmark/table3.csv`` and
``vbm_unit.csv``. The comparison is in :mod:`twostep.benchmark`.
"""

from __future__ import annotations

import csv
import logging
from importlib import resources

import numpy as np

from twostep import benchmark, io
from twostep.stages import Paths, main

log = logging.getLogger(__name__)


def study_csv() -> str:
    """Path of the study's Table 3 shipped with the package."""
    return str(resources.files("twostep") / "data" / "watanabe1999_table3.csv")


def read_study() -> list[dict]:
    """The study's Table 3 as rows (:func:`twostep.benchmark.study_table`)."""
    with open(study_csv(), newline="") as fh:
        return benchmark.study_table(csv.DictReader(line for line in fh if not line.startswith("#")))


def run(params: dict, paths: Paths, cases: dict) -> None:
    """Compare the summaries of ``cases`` (id -> case parameters) with Table 3."""
    summaries = {cid: io.read_table(paths.input("summary", cid), "summary") for cid in cases}
    table, unit = benchmark.compare(summaries, cases, read_study())
    if not table:
        table = {c: np.array([]) for c in io.columns("table3")}
    table = {c: table[c] for c in io.columns("table3")}
    for r in zip(*(table[c] for c in ("case", "item", "ours_linear", "study_Linear", "ratio_linear", "ours_two_step", "two_step_vs_elastic"))):
        log.info("%-10s %-7s ours %10.4g  study Linear %10.4g  ratio %6.3f  two-step %10.4g (%s A-E)", *r)
    unit_table = {"unit": [unit["unit"]], "knm_per_printed_unit": [unit["factor"]], "reason": [unit["reason"]]}
    io.write_tables({"table3": (table, paths.output("table3")), "vbm_unit": (unit_table, paths.output("vbm_unit"))})


if __name__ == "__main__":
    raise SystemExit(main("benchmark"))
