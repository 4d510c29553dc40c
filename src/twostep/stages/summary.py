"""Stage ``summary`` (once per run, the last): the run's results in one compact table.

Reads every case's Table 3 items (``summary.csv``), its slam events and time axis
(``slam_events.csv``, ``case.csv``) and its validity checks (``validity.csv``), and the benchmark
(``results/benchmark/table3.csv``); writes

* ``results/summary.csv``: one row per case, the relative motion at the FP, the midship VBM
  (linear and two-step double amplitudes, two-step hogging and sagging peaks), the bottom slams per
  encounter cycle, where the two-step VBM5 falls against the study's elastic codes and whether the
  case passes its validity checks;
* ``results/validity.csv``: every case's validity checks in one table;
* ``results/summary.md``: the same as a Markdown table under 100 characters wide, which the
  workflow prints on the terminal when the run ends;
* ``results/summary.html``: the summary, every validity check and Table 3 on one page, for the
  HTML report (``snakemake --report``).

The per-item ``valid`` column of a case's ``summary.csv`` (``ok`` or ``failed: ...``) marks the
values a failed check affects; a case without it, or without ``validity.csv``, is shown unmarked.

**Slams per cycle** (:func:`slams_per_cycle`) are the bottom slam events (``kind`` = ``bottom``:
a strip whose emerged keel re-enters faster than Ochi's threshold; every strip that slams counts
once) in the encounter cycles wholly inside the record except the first and the last,
``T_e <= t < (N - 1) T_e`` with N = record length / T_e, divided by those N - 2 cycles. The linear
relative motion repeats every encounter period, so every cycle has the same slams; leaving out the
first and last cycle leaves out exactly the entry phases that the start or end of the record can
cut (an entry phase is shorter than a period), so the count is that of one cycle.

Nothing here computes physics: it reads the stages' tables and formats them.
"""

from __future__ import annotations

import html
import logging
import math
import os
import tempfile
import textwrap
from pathlib import Path
from typing import Mapping

import numpy as np

from twostep import io
from twostep.stages import Paths, case_values, main

log = logging.getLogger(__name__)

#: Widest line of ``summary.md`` [characters]: it is printed on a terminal of 100 columns.
MAX_WIDTH = 100

#: The moment above which the Markdown table gives moments in GN m rather than MN m [kN m].
GIGA_KNM = 1e6


# --------------------------------------------------------------------------- reading
def read_validity(paths: Paths, case_id: str) -> dict[str, np.ndarray]:
    """A case's validity table (columns ``check, value, limit, unit, ok``)."""
    return dict(io.read_table(paths.input("validity", case_id), "validity"))


def _holds(ok) -> np.ndarray:
    """An ``ok`` column (validity.csv: 1/0) or ``valid`` column (summary.csv: ``ok`` or ``failed: ...``)
    as booleans."""
    return np.array([str(v).strip().lower() in ("1", "1.0", "true", "ok") for v in np.asarray(ok)], dtype=bool)


# --------------------------------------------------------------------------- the numbers
def slams_per_cycle(t_s, kind, complete, *, encounter_period_s: float, duration_s: float) -> float:
    """Bottom slams per encounter cycle of a case's slam events.

    Parameters
    ----------
    t_s : array_like
        Event instants [s] (``slam_events.csv``).
    kind : array_like of str
        Event kinds; ``bottom`` is a bottom slam.
    complete : array_like
        1 where the event's entry phase lies wholly inside the record.
    encounter_period_s : float
        Encounter period T_e [s].
    duration_s : float
        Length of the record, last sample time [s].

    Returns
    -------
    float
        The complete bottom slams with ``T_e <= t_s < (N - 1) T_e``, N = round(duration / T_e),
        over the N - 2 cycles; NaN if the record holds fewer than 3 cycles.
    """
    n = int(round(duration_s / encounter_period_s))
    if n < 3:
        return math.nan
    t = np.asarray(t_s, float)
    sel = (
        (np.asarray(kind).astype(str) == "bottom")
        & (np.asarray(complete, float) == 1)
        & (t >= encounter_period_s)
        & (t < (n - 1) * encounter_period_s)
    )
    return float(np.count_nonzero(sel)) / (n - 2)


def _item(summary: Mapping, item: str, column: str) -> float:
    rows = np.flatnonzero(np.asarray(summary["item"]).astype(str) == item)
    return float(summary[column][rows[0]]) if len(rows) else math.nan


def _item_valid(summary: Mapping, item: str) -> bool:
    """Whether ``summary.csv`` holds the item as valid."""
    rows = np.flatnonzero(np.asarray(summary["item"]).astype(str) == item)
    return not len(rows) or bool(_holds(summary["valid"][rows[:1]])[0])


def _versus_study(table3: Mapping, case_id: str) -> str:
    """Where the case's two-step VBM5 falls against the study's elastic codes A-E, '' if not compared."""
    sel = (np.asarray(table3["case"]).astype(str) == case_id) & (np.asarray(table3["item"]).astype(str) == "VBM5")
    sel &= np.asarray(table3["comparable"], float) == 1
    rows = np.flatnonzero(sel)
    return str(table3["two_step_vs_elastic"][rows[0]]) if len(rows) else ""


def case_row(case_id: str, case: Mapping, summary: Mapping, events: Mapping, scalars: Mapping, validity, table3) -> dict:
    """One row of ``results/summary.csv`` from a case's tables."""
    period = scalars["encounter_period_s"]
    duration = (scalars["n_samples"] - 1) * scalars["time_step_s"]
    failed = [str(c) for c, h in zip(validity["check"], _holds(validity["ok"])) if not h]
    items = ("RwFP", "VBM5", "VBM5_hogging", "VBM5_sagging")
    return {
        "case": case_id,
        "wavelength_over_length": float(case["wavelength_over_length"]),
        "wavelength_over_height": float(case["wavelength_over_height"]),
        "rwfp_m": _item(summary, "RwFP", "linear"),
        "vbm5_linear_knm": _item(summary, "VBM5", "linear"),
        "vbm5_two_step_knm": _item(summary, "VBM5", "two_step"),
        "vbm5_hogging_knm": _item(summary, "VBM5_hogging", "two_step"),
        "vbm5_sagging_knm": _item(summary, "VBM5_sagging", "two_step"),
        "slams_per_cycle": slams_per_cycle(
            events["t_s"], events["kind"], events["complete"], encounter_period_s=period, duration_s=duration
        ),
        "two_step_vs_elastic": _versus_study(table3, case_id),
        "valid": float(not failed),
        "note": ", ".join(failed),
        "_invalid_items": {i for i in items if not _item_valid(summary, i)},
    }


def validity_rows(case_id: str, validity) -> dict[str, list]:
    """A case's validity checks as rows of ``results/validity.csv`` (case id first)."""
    n = len(validity["check"])
    out = {"case": [case_id] * n}
    for c in io.columns("validity_all")[1:]:
        out[c] = list(validity[c])
    return out


# --------------------------------------------------------------------------- Markdown
def _number(value: float, decimals: int, mark: bool = False) -> str:
    if not math.isfinite(value):
        return "-"
    return f"{value:.{decimals}f}" + ("*" if mark else "")


def _count(value: float) -> str:
    if not math.isfinite(value):
        return "-"
    return f"{value:.0f}" if abs(value - round(value)) < 1e-9 else f"{value:.1f}"


def markdown_table(header: list[str], rows: list[list[str]], right: list[bool]) -> list[str]:
    """A Markdown table with its columns padded to equal width (readable as plain text too)."""
    widths = [max(len(h), *(len(r[i]) for r in rows)) for i, h in enumerate(header)]

    def line(cells):
        return "| " + " | ".join(c.rjust(w) if r else c.ljust(w) for c, w, r in zip(cells, widths, right)) + " |"

    rule = "|" + "|".join(("-" * (w + 1) + ":") if r else ("-" * (w + 2)) for w, r in zip(widths, right)) + "|"
    return [line(header), rule, *(line(r) for r in rows)]


#: The legend of the summary table.
LEGEND = (
    "RwFP: relative motion at the FP, double amplitude (step 1). VBM5: midship vertical bending moment, "
    "double amplitude, wave-frequency (step 1); 2-step: the same, two-step (linear + whipping); hog, sag: "
    "its hogging and sagging peaks. slams: bottom slams per encounter cycle (every strip whose emerged keel "
    "re-enters faster than the threshold). vs A-E: the two-step VBM5 below, within or above the "
    "elastic-hull codes of Watanabe & Guedes Soares (1999), - where not compared. valid: every check of "
    "the case's validity.csv holds; * a failed check affects the value."
)


def summary_cells(rows: list[dict]) -> tuple[list[str], list[list[str]]]:
    """The header and the cells of the summary table of :func:`case_row` rows, as text.

    Moments in GN m, or in MN m when no midship VBM reaches 1 GN m (:data:`GIGA_KNM`), the unit in
    the header; a value that a failed validity check affects is marked ``*``.
    """
    largest = max((abs(r[k]) for r in rows for k in ("vbm5_two_step_knm", "vbm5_linear_knm") if math.isfinite(r[k])), default=0.0)
    unit, scale, decimals = ("GN m", 1e-6, 3) if largest >= GIGA_KNM else ("MN m", 1e-3, 1)
    header = ["case", "RwFP m", f"VBM5 {unit}", f"2-step {unit}", f"hog {unit}", f"sag {unit}", "slams", "vs A-E", "valid"]
    body = []
    for r in rows:
        bad = r["_invalid_items"]
        body.append(
            [
                r["case"],
                _number(r["rwfp_m"], 1, "RwFP" in bad),
                _number(r["vbm5_linear_knm"] * scale, decimals),
                _number(r["vbm5_two_step_knm"] * scale, decimals, "VBM5" in bad),
                _number(r["vbm5_hogging_knm"] * scale, decimals, "VBM5_hogging" in bad),
                _number(r["vbm5_sagging_knm"] * scale, decimals, "VBM5_sagging" in bad),
                _count(r["slams_per_cycle"]),
                r["two_step_vs_elastic"] or "-",
                "-" if not math.isfinite(r["valid"]) else "ok" if r["valid"] == 1 else "no",
            ]
        )
    return header, body


#: Which columns of the summary table are right-aligned (the numbers).
_RIGHT = [False, True, True, True, True, True, True, False, False]


#: The legend of the sea states' table.
SEA_LEGEND = (
    "Sea states: h, the hours of the realizations; the largest midship VBM in them, linear / two-step, sagging and hogging, "
    "and its ratio, the whipping factor WF; the bottom slams per hour at the forward strip, counted and "
    "by Ochi's closed form (results/seastates/<id>/)."
)


def sea_state_lines(sea_states: list[dict], stats: Mapping, rates: Mapping) -> list[str]:
    """The summary's table of the sea states: id -> their ``sea_statistics`` and ``sea_slam_rates``."""
    if not sea_states:
        return []
    header = ["sea state", "Hs m", "Tp s", "h", "VBM5 sag GN m", "WF", "VBM5 hog GN m", "WF", "slams/h", "Ochi"]
    body = []
    for sea in sea_states:
        st, ra = stats[sea["id"]], rates[sea["id"]]
        i = list(st["item"]).index("VBM5")
        j = int(np.argmax(ra["x_m"]))
        body.append([
            sea["id"], f"{sea['hs_m']:g}", f"{sea['tp_s']:g}", f"{sea['duration_s'] * sea['realizations'] / 3600:g}",
            f"{st['max_linear_sag'][i] / GIGA_KNM:.3f} / {st['max_two_step_sag'][i] / GIGA_KNM:.3f}",
            f"{st['whipping_factor_sag'][i]:.2f}",
            f"{st['max_linear_hog'][i] / GIGA_KNM:.3f} / {st['max_two_step_hog'][i] / GIGA_KNM:.3f}",
            f"{st['whipping_factor_hog'][i]:.2f}",
            f"{ra['slams_per_hour_simulated'][j]:.1f}", f"{ra['slams_per_hour_ochi'][j]:.1f}",
        ])
    right = [False] + [True] * (len(header) - 1)
    return ["", *markdown_table(header, body, right), "", *textwrap.wrap(SEA_LEGEND, MAX_WIDTH)]


def summary_markdown(rows: list[dict], sea: list[str] = ()) -> str:
    """``results/summary.md``: the table of :func:`case_row` rows, its legend and the failed checks,
    and the lines of the sea states (:func:`sea_state_lines`)."""
    lines = ["# twostep: summary of the run", ""]
    lines += markdown_table(*summary_cells(rows), _RIGHT)
    lines += [""] + textwrap.wrap(LEGEND, MAX_WIDTH)
    failed = [r for r in rows if r["note"]]
    if failed:
        lines += ["", "Failed validity checks (results/validity.csv):"]
        for r in failed:
            lines += textwrap.wrap(f"- {r['case']}: {r['note']}", MAX_WIDTH, subsequent_indent="  ")
    lines += list(sea)
    lines += ["", "Tables: results/summary.csv, results/validity.csv, results/benchmark/table3.csv."]
    return "\n".join(lines) + "\n"


# --------------------------------------------------------------------------- HTML
def _cell(value, digits: int = 4) -> str:
    """A table value as HTML text: numbers to ``digits`` significant digits, NaN empty."""
    if isinstance(value, (float, np.floating)):
        if not math.isfinite(value):
            return ""
        return np.format_float_positional(float(value), precision=digits, unique=False, fractional=False, trim="-")
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    return html.escape(str(value))


def html_table(columns: list[str], rows: list[list], *, right=None, marked=()) -> str:
    """An HTML table; rows whose index is in ``marked`` are shown in bold red."""
    right = right or [False] * len(columns)
    head = "".join(f"<th>{html.escape(c)}</th>" for c in columns)
    out = [f"<table><thead><tr>{head}</tr></thead><tbody>"]
    for i, row in enumerate(rows):
        style = ' class="fail"' if i in marked else ""
        cells = "".join(
            f'<td{" class=num" if r else " class=long" if len(str(v)) > 40 else ""}>{_cell(v)}</td>' for v, r in zip(row, right)
        )
        out.append(f"<tr{style}>{cells}</tr>")
    return "\n".join(out + ["</tbody></table>"])


_CSS = (
    "body{font-family:sans-serif;font-size:13px;margin:1em} table{border-collapse:collapse;margin:0.5em 0 1.5em}"
    " th,td{border:1px solid #bbb;padding:2px 6px;white-space:nowrap} th{background:#eee} td.num{text-align:right}"
    " td.long{white-space:normal;min-width:28em}"
    " tr.fail td{color:#b00000;font-weight:bold} p{max-width:60em}"
)


def summary_html(rows: list[dict], checks: Mapping, table3: Mapping) -> str:
    """``results/summary.html``: the summary, every validity check and Table 3 as one HTML page (for
    the report; numbers to 4 significant digits, the CSV files hold them at full precision)."""
    header, body = summary_cells(rows)
    ok = _holds(checks["ok"]) if len(checks["check"]) else np.array([], bool)
    validity = [[checks[c][i] for c in checks] for i in range(len(ok))]
    t3 = list(table3)
    parts = [
        f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>twostep summary</title><style>{_CSS}</style></head><body>",
        "<h2>Summary of the run</h2>",
        html_table(header, body, right=_RIGHT, marked={i for i, r in enumerate(rows) if r["note"]}),
        f"<p>{html.escape(LEGEND)}</p>",
        "<h2>Validity checks (results/validity.csv)</h2>",
        "<p>A measure of the case against its limit (none: reported only); failed checks in red.</p>",
        html_table(list(checks), validity, right=[False, False, True, True, False, True], marked=set(np.flatnonzero(~ok))),
        "<h2>Table 3 of Watanabe &amp; Guedes Soares (1999) (results/benchmark/table3.csv)</h2>",
        "<p>Double amplitudes; the study's columns where the run compares with it (comparable = 1).</p>",
        html_table(t3, [[table3[c][i] for c in t3] for i in range(len(table3[t3[0]]))], right=[
            np.asarray(table3[c]).dtype.kind in "fiu" for c in t3]),
        "</body></html>",
    ]
    return "\n".join(parts) + "\n"


def _write_text(text: str, path: Path) -> None:
    """Write ``text`` through a temporary file renamed into place."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    with os.fdopen(fd, "w") as fh:
        fh.write(text)
    os.chmod(tmp, 0o644)
    os.replace(tmp, path)


# --------------------------------------------------------------------------- the stage
def run(params: dict, paths: Paths, cases: dict) -> None:
    """The summary of ``cases`` (id -> case parameters, in config order)."""
    table3 = io.read_table(paths.input("table3"), "table3")
    rows, checks = [], {c: [] for c in io.columns("validity_all")}
    for cid, case in cases.items():
        validity = read_validity(paths, cid)
        rows.append(
            case_row(
                cid,
                case,
                io.read_table(paths.input("summary", cid), "summary"),
                io.read_table(paths.input("slam_events", cid), "slam_events"),
                case_values(io.read_table(paths.input("case", cid), "case")),
                validity,
                table3,
            )
        )
        for c, values in validity_rows(cid, validity).items():
            checks[c].extend(values)
    text_columns = {"case", "two_step_vs_elastic", "note", "check", "unit"}
    table = {c: np.array([r[c] for r in rows], dtype=object if c in text_columns else float) for c in io.columns("summary_all")}
    checks = {c: np.array(v, dtype=object if c in text_columns else float) for c, v in checks.items()}
    io.write_tables(
        {"summary_all": (table, paths.output("summary_all")), "validity_all": (checks, paths.output("validity_all"))}
    )
    seas = params.get("sea_states", [])
    stats = {x["id"]: io.read_table(paths.input("sea_statistics", x["id"]), "sea_statistics") for x in seas}
    rates = {x["id"]: io.read_table(paths.input("sea_slam_rates", x["id"]), "sea_slam_rates") for x in seas}
    text = summary_markdown(rows, sea_state_lines(seas, stats, rates))
    _write_text(text, paths.output("summary_md"))
    _write_text(summary_html(rows, checks, table3), paths.output("summary_html"))
    for line in text.splitlines():
        log.info("%s", line)


if __name__ == "__main__":
    raise SystemExit(main("summary"))
