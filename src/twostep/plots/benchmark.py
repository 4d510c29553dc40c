"""Figures after the study's: relative motion and midship VBM against wavelength and height,
hogging and sagging distributions (Watanabe & Guedes Soares 1999, Figs. 3-6); the time histories
of every case are in :mod:`twostep.plots.cases`."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from twostep import io  # noqa: E402
from twostep.stages import PLOTS, Paths, main  # noqa: E402

ELASTIC = ["A", "B", "C", "D", "E"]
MARKERS = dict(zip(ELASTIC + ["F", "B*", "Linear"], "os^vDxP*"))


def _study_points(ax, table, item, xcol, scale=None):
    """Scatter the study's programs from the benchmark table; ``scale`` divides each row's value."""
    for p in ELASTIC + ["Linear"]:
        col = f"study_{p}"
        sel = table[(table["item"] == item) & table[col].notna()]
        if sel.empty:
            continue
        y = sel[col] / (scale(sel) if scale else 1.0)
        ax.plot(sel[xcol], y, MARKERS[p], ls="none", mfc="none" if p != "Linear" else "k",
                color="k" if p == "Linear" else None, label=f"study {p}")


def figure_relative_motion_vs_wavelength(tf, table, length_m, path):
    """Fig. 3: double amplitude of the relative motion at the FP over H, against lambda/L."""
    sel = tf[tf["quantity"] == "relative_motion"]
    fp = sel[np.isclose(sel["x_m"], sel["x_m"].max())].sort_values("wavelength_over_length")
    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.plot(fp["wavelength_over_length"], fp["amplitude"], "k-", label="twostep linear (per unit amplitude)")
    if not table.empty:
        _study_points(ax, table, "RwFP", "wavelength_over_length",
                      scale=lambda s: s["wavelength_over_length"] * length_m / s["wavelength_over_height"])
    ax.set_xlabel("wavelength / Lpp [-]")
    ax.set_ylabel("RwFP double amplitude / H [-]")
    ax.set_title("Relative motion at the FP (cf. the study's Fig. 3)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def _by_height(summaries, cases, item, column, ratio=1.0):
    rows = []
    for cid, s in summaries.items():
        c = cases[cid]
        if np.isclose(c["wavelength_over_length"], ratio):
            v = s.set_index("item").loc[item, column]
            rows.append((1.0 / c["wavelength_over_height"], v))
    return np.array(sorted(rows)).T if rows else np.empty((2, 0))


def figure_vs_height(summaries, cases, table, path, *, ratio=1.0):
    """Figs. 4 and 5: relative motion at the FP and midship VBM against wave steepness at lambda/L = ``ratio``."""
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4.5))
    tb = table[np.isclose(table["wavelength_over_length"], ratio)] if not table.empty else table
    if not tb.empty:
        tb = tb.assign(steepness=1.0 / tb["wavelength_over_height"])
    h, lin = _by_height(summaries, cases, "RwFP", "linear", ratio)
    a1.plot(h, lin, "k-o", label="twostep linear")
    if not tb.empty:
        _study_points(a1, tb, "RwFP", "steepness")
    a1.set_xlabel("H / wavelength [-]")
    a1.set_ylabel("RwFP double amplitude [m]")
    a1.set_title(f"Relative motion at the FP, lambda/L = {ratio:g} (cf. Fig. 4)")
    for col, style, label in (("linear", "k-o", "twostep linear"), ("two_step", "r-s", "twostep two-step")):
        h, v = _by_height(summaries, cases, "VBM5", col, ratio)
        a2.plot(h, v / 1e3, style, label=label)
    for item, style in (("VBM5_hogging", "b--^"), ("VBM5_sagging", "m--v")):
        h, v = _by_height(summaries, cases, item, "two_step", ratio)
        a2.plot(h, 2 * v / 1e3, style, label=f"2 x {item.split('_')[1]} peak, two-step")
    if not tb.empty:
        _study_points(a2, tb, "VBM5", "steepness", scale=lambda s: 1e3)  # kN m -> MN m
    a2.set_xlabel("H / wavelength [-]")
    a2.set_ylabel("VBM5 double amplitude [MN m]")
    a2.set_title(f"Midship VBM, lambda/L = {ratio:g} (cf. Fig. 5)")
    for a in (a1, a2):
        a.grid(alpha=0.3)
        a.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def figure_envelopes(envelopes, cases, length_m, path):
    """Fig. 6: largest hogging and sagging moment along the hull, linear and total, per case."""
    ids = list(envelopes)
    fig, axes = plt.subplots(1, len(ids), figsize=(3.2 * len(ids), 4), sharey=True, squeeze=False)
    for ax, cid in zip(axes[0], ids):
        e = envelopes[cid]
        xl = e["x_m"] / length_m
        ax.plot(xl, e["hogging_total_knm"] / 1e3, "b-", label="hogging, total")
        ax.plot(xl, -e["sagging_total_knm"] / 1e3, "r-", label="sagging, total")
        ax.plot(xl, e["hogging_linear_knm"] / 1e3, "b:", label="hogging, linear")
        ax.plot(xl, -e["sagging_linear_knm"] / 1e3, "r:", label="sagging, linear")
        ax.axhline(0, color="k", lw=0.5)
        ax.set_title(cid, fontsize=9)
        ax.set_xlabel("x / Lpp from AP [-]")
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("VBM [MN m] (hogging +)")
    axes[0][0].legend(fontsize=7)
    fig.suptitle("Hogging and sagging moment along the hull (cf. the study's Fig. 6)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def run(params: dict, paths: Paths, cases: dict) -> None:
    """The study-like aggregate figures from the benchmark table, the summaries, envelopes and transfer functions."""
    fig3, fig45, fig6 = (paths.root / f for f in PLOTS["plot_benchmark"].figures)
    fig3.parent.mkdir(parents=True, exist_ok=True)
    length_m = float(params["ship"]["length_m"])
    table = io.read_frame(paths.input("table3"), "table3")
    summaries = {cid: io.read_frame(paths.input("summary", cid), "summary") for cid in cases}
    envelopes = {cid: io.read_frame(paths.input("envelope", cid), "envelope") for cid in cases}
    tf = io.read_frame(paths.input("transfer_functions"), "transfer_functions")
    figure_relative_motion_vs_wavelength(tf, table, length_m, fig3)
    ratios = sorted({c["wavelength_over_length"] for c in cases.values()}, key=lambda r: abs(r - 1.0))
    figure_vs_height(summaries, cases, table, fig45, ratio=ratios[0])
    figure_envelopes(envelopes, cases, length_m, fig6)


if __name__ == "__main__":
    raise SystemExit(main("plot_benchmark"))
