"""Plot of the slamming stage, per wave case, over the steady cycle (the last two encounter
periods): the bow relative motion with the slam instants, and the impact force against time and x
(a heat map) on the same time axis.

The relative motion of the most forward strip is rebuilt from ``response.csv`` and ``case.csv``
with :func:`twostep.response.harmonic_history`, as the slamming stage does. No pandas.

The ``plot_slamming`` job (:data:`twostep.stages.PLOTS`); run it without Snakemake as::

    python -m twostep.plots.slamming --config config.yaml [--cases wl1.00_h20] [--root DIR]

A job draws the figures of all its cases on one :class:`SlammingFigure`: the axes, their ticks,
the legend and the colour bar are made once and every case replaces the data, limits and texts.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.lines import Line2D
from matplotlib.ticker import MaxNLocator

from twostep import io
from twostep.plots import STEADY_PERIODS, last_periods, new_figure, save
from twostep.response import harmonic_history, time_axis
from twostep.stages import PLOTS, Paths, case_scalars, main

#: Percentile of the positive impact force at the top of the colour scale [%]: the bottom-slam
#: peaks, a few samples wide and several times the momentum loads, would otherwise leave every
#: momentum load in the palest colours.
FORCE_PERCENTILE = 99.0


def bow_relative_motion(response, wave: dict) -> tuple[int, float, np.ndarray, np.ndarray]:
    """Strip number, x [m], times [s] and relative motion [m] of the most forward strip of ``response``.

    ``response`` is the case's ``response`` table (columns), ``wave`` its ``case.csv`` as
    :func:`twostep.stages.case_scalars` gives it; the times are the case's whole time axis.
    """
    rm = response.where(response["quantity"] == "relative_motion")
    i = int(np.argmax(rm["x_m"]))
    t = time_axis(int(wave["n_samples"]), wave["time_step_s"])
    r = harmonic_history(rm["real"][i] + 1j * rm["imag"][i], wave["wave_amplitude_m"], wave["encounter_omega_rad_s"],
                         wave["phase_origin_rad"], t)
    return int(rm["strip"][i]), float(rm["x_m"][i]), t, r


def load_grid(loads, t_s) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Times [s], positions [m] and the total force (bottom + momentum) [kN/m] on the grid of the
    equally spaced times ``t_s`` (part of the case's time axis) and the strips of the load table;
    0 where the table has no row (it lists the loaded samples only)."""
    t_s = np.asarray(t_s, float)
    dt = t_s[1] - t_s[0] if t_s.size > 1 else 1.0
    xs, ix = np.unique(loads["x_m"], return_inverse=True)
    it = np.rint((loads["t_s"] - t_s[0]) / dt).astype(int)
    rows = (it >= 0) & (it < t_s.size)
    grid = np.zeros((xs.size, t_s.size))
    grid[ix.ravel()[rows], it[rows]] = loads["f_bottom_kn_m"][rows] + loads["f_momentum_kn_m"][rows]
    return t_s, xs, grid


def colour_limit(force, percentile: float = FORCE_PERCENTILE) -> float:
    """Top of the colour scale: the ``percentile`` of the positive values of ``force`` (1 if none) [kN/m]."""
    positive = np.asarray(force)[np.asarray(force) > 0]
    return float(np.percentile(positive, percentile)) if positive.size else 1.0


def slam_marks(events, strip: int, t_from_s: float, t_to_s: float) -> tuple[dict, np.ndarray]:
    """The slams of ``strip`` by kind, and the bottom slams at any strip, from ``t_from_s`` to ``t_to_s`` [s].

    Returns
    -------
    dict
        ``bottom`` and ``momentum`` -> instants of the strip's slams of that kind [s].
    ndarray
        The distinct instants of the bottom slams at any strip [s].
    """
    kind, t = events["kind"], events["t_s"]
    shown = (t >= t_from_s) & (t <= t_to_s)
    mine = {k: t[shown & (events["strip"] == strip) & (kind == k)] for k in ("bottom", "momentum")}
    return mine, np.unique(t[shown & (kind == "bottom")])


def _show_force(image, colorbar, loads, t_s) -> None:
    """The force at the times ``t_s`` [s] as ``image`` (limits of its axes too), the colour scale to the percentile."""
    t, xs, grid = load_grid(loads, t_s)
    # equally spaced in t and x: an image is the heat map, and far cheaper to draw than a mesh
    dt = t[1] - t[0] if t.size > 1 else 1.0
    dx = xs[1] - xs[0] if xs.size > 1 else 1.0
    image.set_data(grid)
    image.set_extent((t[0] - dt / 2, t[-1] + dt / 2, xs[0] - dx / 2, xs[-1] + dx / 2))
    image.set_clim(0.0, colour_limit(grid[np.isfinite(grid)]))
    image.axes.set_ylim(xs[0] - dx / 2, xs[-1] + dx / 2)
    colorbar.set_label(f"impact force [kN/m], bottom + momentum\n(colours to the {FORCE_PERCENTILE:g}th "
                       f"percentile; peak {np.nanmax(grid):.0f})")


class SlammingFigure:
    """Relative motion of the most forward strip with the slams marked, above the impact-force heat map.

    Both panels show the last two encounter periods on one time axis (shared, tick labels on
    both); the colour bar has its own axes beside the heat map, so that both panels are equally
    wide. The colour scale ends at the 99th percentile of the positive force shown (the colour bar
    is extended above it). :meth:`draw` draws one case; the figure can draw any number in turn.
    """

    def __init__(self) -> None:
        fig = new_figure((10, 8))
        grid = fig.add_gridspec(2, 2, width_ratios=(1, 0.022), height_ratios=(1, 1.15), left=0.08,
                                right=0.9, bottom=0.07, top=0.86, wspace=0.03, hspace=0.16)
        self.ax_r = ax_r = fig.add_subplot(grid[0, 0])
        self.ax_f = ax_f = fig.add_subplot(grid[1, 0], sharex=ax_r)
        self.r_line = ax_r.plot([], [], color="k", lw=1.0)[0]
        self.keel = ax_r.axhline(0.0, color="tab:red", ls="--", lw=0.8)
        self.deck = ax_r.axhline(0.0, color="tab:blue", ls="--", lw=0.8)
        self.marks = {k: ax_r.plot([], [], m, color=c, ls="none")[0]
                      for k, m, c in (("bottom", "v", "tab:red"), ("momentum", "o", "tab:orange"))}
        self.any_strip = ax_r.vlines([], 0, 1, transform=ax_r.get_xaxis_transform(), color="tab:red", alpha=0.15,
                                     lw=0.8)
        any_strip = Line2D([], [], color="tab:red", alpha=0.4, lw=0.8)  # the legend's sample of the faint lines
        handles = [self.r_line, self.keel, self.deck, self.marks["bottom"], self.marks["momentum"], any_strip]
        self.legend = ax_r.legend(handles, [""] * len(handles), loc="lower left", bbox_to_anchor=(0.0, 1.01),
                                  ncol=3, fontsize=8, frameon=False, borderaxespad=0.0)
        ax_r.set_ylabel("relative motion, hull up [m]")
        ax_r.tick_params(labelbottom=True)
        ax_r.grid(True, alpha=0.3)
        for axis in (ax_r.yaxis, ax_f.yaxis):
            axis.set_major_locator(MaxNLocator(6, steps=[1, 2, 5, 10]))  # few tick labels: each costs about 1 ms
        # resampled as data, then coloured: half the time of colouring first, the same pixels (nearest)
        self.image = ax_f.imshow(np.zeros((2, 2)), origin="lower", aspect="auto", interpolation="nearest",
                                 interpolation_stage="data", cmap="magma_r", vmin=0.0, vmax=1.0)
        self.colorbar = fig.colorbar(self.image, cax=fig.add_subplot(grid[1, 1]), extend="max",
                                     ticks=MaxNLocator(5, steps=[1, 2, 5, 10]))
        ax_f.set_ylabel("x from AP [m]")
        ax_f.set_xlabel("t [s] (t = 0: pitch crosses zero bow-up)")
        self.title = fig.suptitle("", y=0.965)
        self.fig = fig

    def draw(self, bow, draught_m: float, deck_m: float, events, loads, period_s: float, path, *,
             title: str = "") -> Path:
        """Draw one case and write it to ``path`` (PNG); returns the path.

        ``bow`` is :func:`bow_relative_motion` of the case; ``draught_m`` the local draught of its
        strip and ``deck_m`` its deck immersion (the top of its impact table) [m]; ``events`` and
        ``loads`` the case's ``slam_events`` and ``slam_loads`` tables (columns); ``period_s`` its
        encounter period [s]; ``title`` the case id.
        """
        strip, x, t_all, r_all = bow
        steady = last_periods(t_all, period_s)
        t_r, r = t_all[steady], r_all[steady]
        self.r_line.set_data(t_r, r)
        self.keel.set_ydata([draught_m, draught_m])
        self.deck.set_ydata([draught_m - deck_m] * 2)
        mine, bottom_any = slam_marks(events, strip, t_r[0], t_r[-1])
        for k, line in self.marks.items():
            line.set_data(mine[k], np.interp(mine[k], t_r, r))
        self.any_strip.set_segments([[(t, 0.0), (t, 1.0)] for t in bottom_any])
        labels = [f"strip {strip}, x = {x:.1f} m", f"keel emerges, r = T = {draught_m:.2f} m",
                  f"water at deck, r = {draught_m - deck_m:.2f} m", f"its bottom slams ({mine['bottom'].size})",
                  f"its momentum slams ({mine['momentum'].size})", "bottom slam at any strip"]
        for text, label in zip(self.legend.get_texts(), labels):
            text.set_text(label)
        self.ax_r.relim()
        self.ax_r.autoscale_view()
        _show_force(self.image, self.colorbar, loads, t_r)
        self.ax_r.set_xlim(t_r[0], t_r[-1])
        kind = events["kind"]
        self.title.set_text(f"{title}: {int((kind == 'bottom').sum())} bottom and {int((kind == 'momentum').sum())} "
                            f"momentum slams in the record, the last {STEADY_PERIODS} periods shown")
        return save(self.fig, path, dpi=100)


def run(params: dict, paths: Paths, cases: dict) -> None:
    """Draw the slamming figure of every case of ``cases`` (``PLOTS["plot_slamming"]``); ``params`` is not used."""
    sections = io.read_table(paths.input("sections"), "sections")
    impact = io.read_table(paths.input("impact_added_mass"), "impact_added_mass")
    (template,) = PLOTS["plot_slamming"].figures
    figure = SlammingFigure()
    for case_id in cases:
        case = case_scalars(paths, case_id)
        period_s = case["encounter_period_s"]
        bow = bow_relative_motion(io.read_table(paths.input("response", case_id), "response"), case)
        draught = float(sections["draught_m"][sections["strip"] == bow[0]][0])
        deck = float(impact["draught_m"][impact["strip"] == bow[0]].max())
        figure.draw(bow, draught, deck, io.read_table(paths.input("slam_events", case_id), "slam_events"),
                    io.read_table(paths.input("slam_loads", case_id), "slam_loads"), period_s,
                    Path(paths.root) / template.format(case=case_id), title=case_id)


if __name__ == "__main__":
    raise SystemExit(main("plot_slamming"))
