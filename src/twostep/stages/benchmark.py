"""Stage ``benchmark``: our Table 3 items beside those of the 1999 comparative study.

Reads every case's ``summary.csv`` and the study's Table 3 shipped with the package
(``twostep/data/watanabe1999_table3.csv``); writes ``results/benchmark/table3.csv`` and
``vbm_unit.csv``. The comparison is in :mod:`twostep.benchmark`.
"""

from __future__ import annotations

import logging
from importlib import resources

import pandas as pd

from twostep import benchmark, io
from twostep.stages import Paths, main

log = logging.getLogger(__name__)


def study_csv() -> str:
    """Path of the study's Table 3 shipped with the package."""
    return str(resources.files("twostep") / "data" / "watanabe1999_table3.csv")


def run(params: dict, paths: Paths, cases: dict) -> None:
    """Compare the summaries of ``cases`` (id -> case parameters) with Table 3."""
    summaries = {cid: io.read_frame(paths.input("summary", cid), "summary") for cid in cases}
    study = benchmark.study_table(pd.read_csv(study_csv()))
    table, unit = benchmark.compare(summaries, cases, study)
    if table.empty:
        table = pd.DataFrame(columns=io.columns("table3"))
    table = table[io.columns("table3")]
    for _, r in table.iterrows():
        log.info("%-10s %-7s ours %10.4g  study Linear %10.4g  ratio %6.3f  two-step %10.4g (%s A-E)",
                 r["case"], r["item"], r["ours_linear"], r["study_Linear"], r["ratio_linear"], r["ours_two_step"], r["two_step_vs_elastic"])
    unit_table = pd.DataFrame([{"unit": unit["unit"], "knm_per_printed_unit": unit["factor"], "reason": unit["reason"]}])
    io.write_tables({"table3": (table, paths.output("table3")), "vbm_unit": (unit_table, paths.output("vbm_unit"))})


if __name__ == "__main__":
    raise SystemExit(main("benchmark"))
