"""Plots of the hydro stage: sectional coefficients against frequency, impact added mass against immersion.

Run by the ``plot_hydro`` rule, or as a module::

    python -m twostep.plots.hydro --config config.yaml [--root DIR]
"""

from __future__ import annotations

import logging

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from twostep import GRAVITY_M_S2, io  # noqa: E402
from twostep.stages import PLOTS, Paths, main  # noqa: E402

log = logging.getLogger(__name__)


def _pick(strips: np.ndarray, x: np.ndarray, targets_x: list[float]) -> list[int]:
    out = []
    for tx in targets_x:
        s = int(strips[np.argmin(np.abs(x - tx))])
        if s not in out:
            out.append(s)
    return out


def plot_coefficients(coeffs, sections, path, *, length_m: float, rho_kg_m3: float) -> None:
    """a33 and b33 (Vugts' non-dimensional forms) against omega' = omega sqrt(B/2g) for a few sections.

    a33' = a33/(rho A), b33' = b33/(rho A) sqrt(B/2g), A the section area at the design draught.
    Sections near square stations 1, 2.5, 5, 7.5 and 9 (x = n L/10).
    """
    strips = sections["strip"].to_numpy()
    x = sections["x_m"].to_numpy()
    chosen = _pick(strips, x, [0.1 * length_m, 0.25 * length_m, 0.5 * length_m, 0.75 * length_m, 0.9 * length_m])
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), constrained_layout=True)
    for s in chosen:
        row = sections[sections["strip"] == s].iloc[0]
        if row["area_m2"] <= 0:
            continue
        c = coeffs[coeffs["strip"] == s]
        scale = np.sqrt(row["breadth_m"] / (2 * GRAVITY_M_S2))
        w = c["omega_rad_s"].to_numpy() * scale
        label = f"x/L = {row['x_m'] / length_m:.3f} (B/T = {row['breadth_m'] / row['draught_m']:.2f})"
        axes[0].plot(w, c["a33_kg_m"] / (rho_kg_m3 * row["area_m2"]), label=label)
        axes[1].plot(w, c["b33_kg_m_s"] / (rho_kg_m3 * row["area_m2"]) * scale, label=label)
    axes[0].set_ylabel(r"$a_{33}/(\rho A)$ [-]")
    axes[1].set_ylabel(r"$b_{33}/(\rho A)\,\sqrt{B/2g}$ [-]")
    for ax in axes:
        ax.set_xlabel(r"$\omega\sqrt{B/2g}$ [-]")
        ax.grid(True, alpha=0.3)
    axes[0].set_ylim(bottom=0)
    axes[0].legend(fontsize=8)
    fig.suptitle("Heave added mass and damping of S175 sections (Ursell-Tasai, close-fit mapping)")
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_impact(impact, sections, path, *, length_m: float) -> None:
    """m_inf and dm_inf/dd against the immersion d for the bow sections (x > 0.8 L)."""
    bow = sections[sections["x_m"] > 0.8 * length_m]["strip"].to_numpy()
    if bow.size > 6:
        bow = bow[np.linspace(0, bow.size - 1, 6).round().astype(int)]
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), constrained_layout=True)
    for s in bow:
        t = impact[impact["strip"] == s]
        label = f"x/L = {t['x_m'].iloc[0] / length_m:.3f}"
        axes[0].plot(t["draught_m"], t["m_inf_kg_m"] / 1e3, label=label)
        axes[1].plot(t["draught_m"], t["dm_inf_dd_kg_m2"] / 1e3, label=label)
    axes[0].set_ylabel(r"$m_\infty$ [t/m]")
    axes[1].set_ylabel(r"$dm_\infty/dd$ [t/m$^2$]")
    for ax in axes:
        ax.set_xlabel("immersion d from the keel [m]")
        ax.grid(True, alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.suptitle("Infinite-frequency added mass of the bow sections against immersion")
    fig.savefig(path, dpi=120)
    plt.close(fig)


def run(params: dict, paths: Paths, cases: dict) -> None:
    """Draw both figures of ``PLOTS["plot_hydro"]`` from the hydro stage's tables and the sections.

    ``params``: ``ship.length_m`` and ``ship.water_density_kg_m3``; ``cases`` is not used.
    """
    fig_coefficients, fig_impact = (paths.root / f for f in PLOTS["plot_hydro"].figures)
    coeffs = io.read_frame(paths.input("sectional_coefficients"), "sectional_coefficients")
    impact = io.read_frame(paths.input("impact_added_mass"), "impact_added_mass")
    sections = io.read_frame(paths.input("sections"), "sections")
    for p in (fig_coefficients, fig_impact):
        p.parent.mkdir(parents=True, exist_ok=True)
    ship = params["ship"]
    length_m = float(ship["length_m"])
    plot_coefficients(coeffs, sections, fig_coefficients, length_m=length_m, rho_kg_m3=float(ship["water_density_kg_m3"]))
    plot_impact(impact, sections, fig_impact, length_m=length_m)
    log.info("wrote %s, %s", fig_coefficients, fig_impact)


if __name__ == "__main__":
    raise SystemExit(main("plot_hydro"))
