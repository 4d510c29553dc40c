"""Plot of the modes stage: the first elastic wet mode shapes and their bending moments.

Run by the ``plot_modes`` job, or without Snakemake::

    python -m twostep.plots.modes --config config.yaml [--root DIR]
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402

from twostep import io  # noqa: E402
from twostep.stages import PLOTS, Paths, main  # noqa: E402


def plot_mode_shapes(frequencies, shapes, path, *, n_modes: int = 3) -> None:
    """Deflection and bending moment of the first ``n_modes`` elastic wet modes.

    Parameters
    ----------
    frequencies : DataFrame
        The ``mode_frequencies`` table.
    shapes : DataFrame
        The ``mode_shapes`` table.
    path : str or path-like
        PNG file to write.
    n_modes : int
        Elastic modes to draw (from the 2-node mode on) [-].
    """
    elastic = frequencies[frequencies["mode"] >= 2].sort_values("mode").head(n_modes)
    fig, (ax_w, ax_m) = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
    for row in elastic.itertuples():
        s = shapes[shapes["mode"] == row.mode].sort_values("x_m")
        label = f"{row.name}: wet {row.wet_hz:.3f} Hz, dry {row.dry_hz:.3f} Hz"
        ax_w.plot(s["x_m"], s["deflection_m"], label=label)
        ax_m.plot(s["x_m"], s["bending_moment_nm"] / 1e6, label=label)
    for ax in (ax_w, ax_m):
        ax.axhline(0.0, color="0.6", lw=0.8)
        ax.grid(True, alpha=0.3)
    ax_w.set_ylabel("deflection w [m per m at FP]")
    ax_m.set_ylabel("bending moment, hog + [MN m per m at FP]")
    ax_m.set_xlabel("x from AP [m]")
    ax_w.set_title("Wet vertical modes of the hull girder, scaled to unit deflection at the FP")
    ax_w.legend(loc="best", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def run(params: dict, paths: Paths, cases: dict) -> None:
    """Draw the figure of ``PLOTS["plot_modes"]`` from the ``mode_frequencies`` and ``mode_shapes`` tables.

    ``params`` and ``cases`` are not used (one figure for the run).
    """
    (figure,) = (paths.root / f for f in PLOTS["plot_modes"].figures)
    figure.parent.mkdir(parents=True, exist_ok=True)
    freq = io.read_frame(paths.input("mode_frequencies"), "mode_frequencies")
    shapes = io.read_frame(paths.input("mode_shapes"), "mode_shapes")
    plot_mode_shapes(freq, shapes, figure)


if __name__ == "__main__":
    raise SystemExit(main("plot_modes"))
