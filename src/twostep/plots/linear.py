"""Plots of the linear stage: transfer functions against the wavelength, with the study's linear points.

The ``plot_linear`` job (:data:`twostep.stages.PLOTS`); run it without Snakemake as::

    python -m twostep.plots.linear --config config.yaml [--root DIR]
"""

from __future__ import annotations

import logging
from importlib import resources
from pathlib import Path
from typing import Mapping

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from twostep import GRAVITY_M_S2, io  # noqa: E402
from twostep.quantities import KN_PER_TF  # noqa: E402
from twostep.stages import PLOTS, Paths, main  # noqa: E402

log = logging.getLogger(__name__)


def study_linear_points(length_m: float, vbm_unit: str = "tf m") -> pd.DataFrame:
    """The ``Linear`` column of Watanabe & Guedes Soares (1999) Table 3, per unit wave amplitude.

    Double amplitudes become amplitudes per unit wave amplitude with A = H/2; pitch becomes
    pitch/(kA) with kA = pi H/lambda; the VBM is converted to N m per m of wave amplitude reading
    the printed values in ``vbm_unit`` ("tf m" or "kN m").

    Returns
    -------
    DataFrame
        wavelength_over_length, waveheight_over_wavelength, item, value (heave/A [-],
        pitch/(kA) [-], RwFP/A [-], VBM5 [N m/m]).
    """
    if vbm_unit not in ("tf m", "kN m"):
        raise ValueError(f"vbm_unit = {vbm_unit!r}: expected 'tf m' or 'kN m'")
    path = resources.files("twostep") / "data" / "watanabe1999_table3.csv"
    t3 = pd.read_csv(str(path), comment="#")
    lin = t3[t3["program"] == "Linear"].copy()
    h_over_l = lin["waveheight_over_wavelength"].map(lambda s: 1.0 / float(str(s).split("/")[1]))
    lam = lin["wavelength_over_L"] * length_m
    amp = h_over_l * lam / 2.0
    half = lin["double_amplitude"] / 2.0
    value = pd.Series(np.nan, index=lin.index)
    is_pitch = lin["item"] == "PITCH"
    value[is_pitch] = np.radians(half[is_pitch]) / (np.pi * h_over_l[is_pitch])
    is_rw = lin["item"] == "RwFP"
    value[is_rw] = half[is_rw] / amp[is_rw]
    is_m = lin["item"] == "VBM5"
    factor = KN_PER_TF * 1e3 if vbm_unit == "tf m" else 1e3
    value[is_m] = half[is_m] * factor / amp[is_m]
    out = pd.DataFrame(
        {
            "wavelength_over_length": lin["wavelength_over_L"],
            "waveheight_over_wavelength": lin["waveheight_over_wavelength"],
            "item": lin["item"],
            "value": value,
        }
    )
    return out.dropna().reset_index(drop=True)


def _curve(tf: pd.DataFrame, quantity: str, x=None):
    """lambda/L, amplitude and rows of ``quantity`` (at the tabulated position nearest ``x``), by wavelength."""
    sel = tf[tf["quantity"] == quantity]
    if x is not None:
        xs = np.unique(sel["x_m"])
        x_near = xs[np.argmin(np.abs(xs - x))]
        sel = sel[np.isclose(sel["x_m"], x_near)]
    sel = sel.sort_values("wavelength_over_length")
    return sel["wavelength_over_length"].to_numpy(), sel["amplitude"].to_numpy(), sel


def _panel(ax, tf: pd.DataFrame, pts: pd.DataFrame, panel: tuple, scale_m: float, vbm_unit: str) -> None:
    """One panel: our transfer function and, if the panel has a Table 3 item, the study's points."""
    qty, x, label, item, factor = panel
    wl, amp, sel = _curve(tf, qty, x)
    if qty == "pitch":
        y = amp / (2 * np.pi / sel["wavelength_m"].to_numpy())
    else:
        y = amp * factor
    ax.plot(wl, y, "-", color="C0", label="twostep, linear strip theory")
    if item is not None:
        p = pts[pts["item"] == item]
        yv = p["value"].to_numpy() / scale_m if item == "VBM5" else p["value"].to_numpy()
        for hl, marker in (("1/30", "o"), ("1/20", "s")):
            m = (p["waveheight_over_wavelength"] == hl).to_numpy()
            lab = f"study 'Linear', H/$\\lambda$ = {hl}"
            if item == "VBM5":
                lab += f" (read as {vbm_unit})"
            ax.plot(p["wavelength_over_length"].to_numpy()[m], yv[m], marker, mfc="none", color="C3", label=lab)
    ax.set_ylabel(label)
    ax.grid(True, alpha=0.3)
    ax.set_xlim(wl.min(), wl.max())
    ax.set_ylim(bottom=0)
    ax.legend(fontsize=7)


def plot_transfer_functions(
    tf: pd.DataFrame,
    output_png,
    *,
    length_m: float,
    breadth_m: float,
    water_density_kg_m3: float,
    froude_number: float | None = None,
    vbm_unit: str = "tf m",
) -> None:
    """Heave/A, pitch/(kA), relative motion at the FP /A and VBM amidships /(rho g B L^2 A) vs lambda/L.

    Parameters
    ----------
    tf : DataFrame
        The ``transfer_functions`` table.
    output_png : path
        Figure to write.
    length_m, breadth_m : float
        Lpp and breadth [m] (nondimensional VBM).
    water_density_kg_m3 : float
        Water density [kg/m^3].
    froude_number : float, optional
        For the title.
    vbm_unit : {"tf m", "kN m"}
        Unit in which the study's printed VBM values are read (tf m: see the benchmark output of
        ``benchmarks/bench_linear.py`` for why).
    """
    L = float(length_m)
    scale_m = water_density_kg_m3 * GRAVITY_M_S2 * breadth_m * L**2
    pts = study_linear_points(L, vbm_unit)
    fig, axes = plt.subplots(2, 2, figsize=(10, 7.5), sharex=True)
    panels = [
        ("heave", None, "heave / A [-]", None, 1.0),
        ("pitch", None, "pitch / (k A) [-]", "PITCH", None),
        ("relative_motion", L, "relative motion at FP / A [-]", "RwFP", 1.0),
        ("bending_moment", 0.5 * L, r"VBM at SS5 / ($\rho g B L^2 A$) [-]", "VBM5", 1.0 / scale_m),
    ]
    for ax, panel in zip(axes.ravel(), panels):
        _panel(ax, tf, pts, panel, scale_m, vbm_unit)
    for ax in axes[1]:
        ax.set_xlabel(r"$\lambda / L$ [-]")
    title = "S175-type hull in regular head waves: linear transfer functions"
    if froude_number is not None:
        title += f", Fn = {froude_number:g}"
    fig.suptitle(title)
    fig.tight_layout()
    Path(output_png).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(output_png, dpi=120)
    plt.close(fig)
    log.info("wrote %s", output_png)


def run(params: Mapping, paths: Paths, cases: Mapping) -> None:
    """Draw the figure of ``PLOTS["plot_linear"]`` from the transfer functions.

    Parameters
    ----------
    params : mapping
        ``ship.length_m``, ``ship.breadth_m`` [m], ``ship.water_density_kg_m3`` [kg/m^3] and
        ``speed.froude_number``.
    paths : Paths
        Input ``transfer_functions``; the figure goes to ``paths.root / PLOTS["plot_linear"].figures[0]``.
    cases : mapping
        Unused.
    """
    ship = params["ship"]
    tf = io.read_table(paths.input("transfer_functions"), "transfer_functions").to_pandas()
    (figure,) = PLOTS["plot_linear"].figures
    plot_transfer_functions(
        tf, Path(paths.root) / figure, length_m=ship["length_m"], breadth_m=ship["breadth_m"],
        water_density_kg_m3=ship["water_density_kg_m3"], froude_number=params["speed"]["froude_number"],
    )


if __name__ == "__main__":
    raise SystemExit(main("plot_linear"))
