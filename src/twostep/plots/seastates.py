"""Figures of the irregular seas, three per sea state.

- ``seastate_<id>_exceedance.png``: the probability of exceedance of the midship VBM's cycle
  peaks, hogging and sagging, linear and two-step (linear + whipping), on Rayleigh axes (the
  abscissa the peak, the ordinate sqrt(-ln Q): a Rayleigh distribution is a straight line through
  the origin), with the Rayleigh line of the linear spectrum (scale sqrt(m0));
- ``seastate_<id>_slam_rates.png``: the bottom slams per hour along the bow, counted in the
  realizations (with their standard error) and by Ochi's closed form;
- ``seastate_<id>_largest_slam.png``: the stretch of record around the largest slam: the wave and
  relative motion at the FP, the slam force on the forebody, the midship VBM linear, whipping and
  two-step.

The ``plot_seastates`` job (:data:`twostep.stages.PLOTS`); without Snakemake::

    python -m twostep.plots.seastates --config config.yaml [--root DIR]
"""

from __future__ import annotations

from pathlib import Path
from typing import Mapping

import numpy as np

from twostep import io
from twostep.config import realization_id
from twostep.plots import new_figure, save
from twostep.stages import PLOTS, Paths, case_values, main


def exceedance(peaks):
    """Sorted peaks (descending) and their probability of exceedance Q = i / (n + 1) (Weibull's
    plotting position), i = 1 .. n."""
    v = np.sort(np.asarray(peaks, float))[::-1]
    return v, np.arange(1, v.size + 1) / (v.size + 1.0)


def plot_exceedance(title: str, peaks: Mapping, stats: Mapping, path, item: str = "VBM5") -> None:
    """Exceedance of the VBM cycle peaks of ``item`` on Rayleigh axes, hogging and sagging."""
    fig = new_figure((9.0, 4.4))
    fig.subplots_adjust(left=0.1, right=0.98, bottom=0.13, top=0.86, wspace=0.12)
    axes = fig.subplots(1, 2, sharey=True)
    rows = np.asarray(peaks["item"]) == item
    i = list(stats["item"]).index(item)
    sigma = float(np.sqrt(stats["m0"][i])) / 1e6  # GN m
    for ax, side, name in zip(axes, ("hog", "sag"), ("hogging", "sagging")):
        top = 0.0
        for kind, style, label in (("linear", "o", "linear"), ("two_step", "s", "two-step")):
            v, q = exceedance(np.asarray(peaks[f"{kind}_{side}_knm"])[rows] / 1e6)
            v, q = v[v > 0], q[v > 0]
            ax.plot(v, np.sqrt(-np.log(q)), style, ms=3, mfc="none", label=label)
            top = max(top, float(v.max()) if v.size else 0.0)
        x = np.linspace(0.0, max(top, 1e-9) * 1.05, 50)
        ax.plot(x, x / (np.sqrt(2.0) * sigma), "k-", lw=1.0, label="Rayleigh, \u03c3 = \u221am0")
        ax.set_xlabel(f"{item} {name} peak per wave cycle [GN m]")
        ax.set_title(name, fontsize=10)
        ax.grid(True, alpha=0.3)
        ax.set_xlim(left=0.0)
        ax.set_ylim(bottom=0.0)
        ticks = np.array([0.5, 0.1, 1e-2, 1e-3, 1e-4])
        ax.set_yticks(np.sqrt(-np.log(ticks)))
        ax.set_yticklabels([f"{t:g}" for t in ticks])
    axes[0].set_ylabel("probability of exceedance")
    axes[0].legend(loc="upper left", fontsize=8)
    fig.suptitle(title, fontsize=10)
    save(fig, path, dpi=100)


def plot_slam_rates(title: str, rates: Mapping, length_m: float, path) -> None:
    """Bottom slams per hour along the bow: simulated (with +-1 standard error) and Ochi's."""
    fig = new_figure((6.4, 4.2))
    fig.subplots_adjust(left=0.12, right=0.97, bottom=0.13, top=0.88)
    ax = fig.subplots()
    x = np.asarray(rates["x_m"]) / length_m
    ax.errorbar(x, rates["slams_per_hour_simulated"], yerr=rates["standard_error_per_hour"], fmt="o", ms=4, capsize=2,
                label="simulated (\u00b1 1 standard error)")
    ax.plot(x, rates["slams_per_hour_ochi"], "-", lw=1.4, label="Ochi's closed form")
    ax.set_xlabel("x / L from the AP")
    ax.set_ylabel("bottom slams per hour")
    ax.set_ylim(bottom=0.0)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper left", fontsize=8)
    ax.set_title(title, fontsize=10)
    save(fig, path, dpi=100)


def plot_largest_slam(title: str, hist: Mapping, path) -> None:
    """The record around the largest slam: wave and relative motion at the FP, slam force, midship VBM."""
    fig = new_figure((8.0, 6.6))
    fig.subplots_adjust(left=0.1, right=0.98, bottom=0.08, top=0.92, hspace=0.12)
    ax1, ax2, ax3 = fig.subplots(3, 1, sharex=True)
    t = np.asarray(hist["t_s"])
    ax1.plot(t, hist["wave_fp_m"], lw=1.0, label="wave at FP")
    ax1.plot(t, hist["relative_motion_fp_m"], lw=1.0, label="relative motion at FP")
    ax1.set_ylabel("[m]")
    ax1.legend(loc="upper right", fontsize=8)
    ax2.plot(t, np.asarray(hist["slam_force_kn"]) / 1e3, "C3", lw=1.0)
    ax2.set_ylabel("slam force [MN]")
    ax3.plot(t, np.asarray(hist["vbm5_linear_knm"]) / 1e6, lw=1.0, label="linear")
    ax3.plot(t, np.asarray(hist["vbm5_whipping_knm"]) / 1e6, lw=0.8, label="whipping")
    ax3.plot(t, np.asarray(hist["vbm5_two_step_knm"]) / 1e6, "k", lw=1.0, label="two-step")
    ax3.set_ylabel("VBM5, hogging + [GN m]")
    ax3.set_xlabel("time in the record [s]")
    ax3.legend(loc="upper right", fontsize=8)
    for ax in (ax1, ax2, ax3):
        ax.grid(True, alpha=0.3)
    fig.suptitle(title, fontsize=10)
    save(fig, path, dpi=100)


def largest_slam_realization(paths: Paths, sea: Mapping) -> str:
    """The realization whose record holds the largest bottom slam (the first if none slams)."""
    best, best_force = realization_id(sea["id"], 1), -1.0
    for k in range(1, int(sea["realizations"]) + 1):
        rid = realization_id(sea["id"], k)
        ev = io.read_table(paths.input("sea_slam_events", rid), "sea_slam_events")
        bottom = np.asarray(ev["kind"]) == "bottom"
        force = float(np.max(ev["peak_force_kn_m"][bottom])) if bottom.any() else -1.0
        if force > best_force:
            best, best_force = rid, force
    return best


def run(params: dict, paths: Paths, cases: dict) -> None:
    """Draw the three figures of every sea state of ``params['sea_states']``."""
    ship, length = params["ship"]["name"], float(params["ship"]["length_m"])
    templates = PLOTS["plot_seastates"].figures
    for sea in params["sea_states"]:
        sid = sea["id"]
        exc, rates_png, hist_png = (Path(paths.root) / t.replace("{sea_state}", sid) for t in templates)
        info = case_values(io.read_table(paths.input("sea_state", sid), "sea_state"))
        name = {"jonswap": f"JONSWAP \u03b3 = {sea['gamma']:g}", "pierson_moskowitz": "Pierson-Moskowitz"}[sea["spectrum"]]
        hours = info["duration_s"] * info["realizations"] / 3600.0
        head = f"{ship}, {sid}: Hs = {sea['hs_m']:g} m, Tp = {sea['tp_s']:g} s, {name}, head seas, {hours:g} h"
        stats = io.read_table(paths.input("sea_statistics", sid), "sea_statistics")
        plot_exceedance(head, io.read_table(paths.input("sea_peaks", sid), "sea_peaks"), stats, exc)
        plot_slam_rates(head, io.read_table(paths.input("sea_slam_rates", sid), "sea_slam_rates"), length, rates_png)
        rid = largest_slam_realization(paths, sea)
        plot_largest_slam(f"{head}; realization {rid.split('/r')[-1]}",
                          io.read_table(paths.input("sea_history", rid), "sea_history"), hist_png)


if __name__ == "__main__":
    raise SystemExit(main("plot_seastates"))
