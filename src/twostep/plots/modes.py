"""Plot of the modes stage: the first elastic wet mode shapes and their bending moments.

Run by the ``plot_modes`` job, or without Snakemake::

    python -m twostep.plots.modes --config config.yaml [--root DIR]

No pandas: the tables are read as numpy columns.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from twostep import io
from twostep.plots import new_figure, save
from twostep.stages import PLOTS, Paths, main


def plot_mode_shapes(frequencies, shapes, path, *, n_modes: int = 3) -> None:
    """Deflection and bending moment of the first ``n_modes`` elastic wet modes.

    Parameters
    ----------
    frequencies : mapping of str to ndarray
        The ``mode_frequencies`` table (columns).
    shapes : mapping of str to ndarray
        The ``mode_shapes`` table (columns).
    path : str or path-like
        PNG file to write.
    n_modes : int
        Elastic modes to draw (from the 2-node mode on) [-].
    """
    elastic = frequencies.where(frequencies["mode"] >= 2)
    elastic = elastic.where(np.argsort(elastic["mode"], kind="stable")[:n_modes])
    fig = new_figure((8, 7))
    fig.subplots_adjust(left=0.11, right=0.98, bottom=0.08, top=0.94, hspace=0.08)
    ax_w, ax_m = fig.subplots(2, 1, sharex=True)
    for mode, name, wet, dry in zip(elastic["mode"], elastic["name"], elastic["wet_hz"], elastic["dry_hz"]):
        s = shapes.where(shapes["mode"] == mode)
        s = s.where(np.argsort(s["x_m"], kind="stable"))
        label = f"{name}: wet {wet:.3f} Hz, dry {dry:.3f} Hz"
        ax_w.plot(s["x_m"], s["deflection_m"], label=label)
        ax_m.plot(s["x_m"], s["bending_moment_nm"] / 1e6, label=label)
    for ax in (ax_w, ax_m):
        ax.axhline(0.0, color="0.6", lw=0.8)
        ax.grid(True, alpha=0.3)
    ax_w.set_ylabel("deflection w [m per m at FP]")
    ax_m.set_ylabel("bending moment, hog + [MN m per m at FP]")
    ax_m.set_xlabel("x from AP [m]")
    ax_w.set_title("Wet vertical modes of the hull girder, scaled to unit deflection at the FP", y=1.0)
    ax_w.legend(loc="best", fontsize=8)
    save(fig, path, dpi=120)


def run(params: dict, paths: Paths, cases: dict) -> None:
    """Draw the figure of ``PLOTS["plot_modes"]`` from the ``mode_frequencies`` and ``mode_shapes`` tables.

    ``params`` and ``cases`` are not used (one figure for the run).
    """
    (figure,) = (Path(paths.root) / f for f in PLOTS["plot_modes"].figures)
    freq = io.read_table(paths.input("mode_frequencies"), "mode_frequencies")
    shapes = io.read_table(paths.input("mode_shapes"), "mode_shapes")
    plot_mode_shapes(freq, shapes, figure)


if __name__ == "__main__":
    raise SystemExit(main("plot_modes"))
