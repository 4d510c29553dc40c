"""Plot of the slamming stage: the bow relative motion with the slam instants, and the impact
force against time and x (a heat map), per wave case.

The relative motion of the most forward strip is rebuilt from ``response.csv`` and ``case.csv``
with :func:`twostep.response.harmonic_history`, as the slamming stage does. No pandas.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from twostep import io  # noqa: E402
from twostep.response import harmonic_history, time_axis  # noqa: E402
from twostep.stages import PLOTS, Paths, main  # noqa: E402


def bow_relative_motion(response, case) -> tuple[int, float, np.ndarray, np.ndarray]:
    """Strip number, x [m], times [s] and relative motion [m] of the most forward strip of ``response``.

    ``response`` and ``case`` are the ``response`` and ``case`` tables of the case (columns).
    """
    wave = {str(q): float(v) for q, v in zip(case["quantity"], case["value"])}
    rm = response.where(response["quantity"] == "relative_motion")
    i = int(np.argmax(rm["x_m"]))
    t = time_axis(int(wave["n_samples"]), wave["time_step_s"])
    r = harmonic_history(rm["real"][i] + 1j * rm["imag"][i], wave["wave_amplitude_m"], wave["encounter_omega_rad_s"],
                         wave["phase_origin_rad"], t)
    return int(rm["strip"][i]), float(rm["x_m"][i]), t, r


def _load_grid(loads) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Times, positions and the total force (bottom + momentum) on the (x, t) grid of the load table."""
    total = loads["f_bottom_kn_m"] + loads["f_momentum_kn_m"]
    xs, ix = np.unique(loads["x_m"], return_inverse=True)
    ts, it = np.unique(loads["t_s"], return_inverse=True)
    grid = np.full((xs.size, ts.size), np.nan)
    grid[ix.ravel(), it.ravel()] = total
    return ts, xs, grid


def plot_slamming(bow, draught_m: float, deck_m: float, events, loads, path, *, title: str = "") -> None:
    """Relative motion of the most forward strip with the slams marked; impact-force heat map.

    Parameters
    ----------
    bow : tuple
        Strip number, x [m], times [s] and relative motion [m] of the strip
        (:func:`bow_relative_motion`).
    draught_m : float
        Local draught of the strip [m].
    deck_m : float
        Deck immersion of the strip, the top of its impact table [m].
    events, loads : mapping of str to ndarray
        The ``slam_events`` and ``slam_loads`` tables (columns).
    path : str or path-like
        PNG file to write.
    title : str
        Figure title (the case id).
    """
    strip, x, t_r, r = bow
    fig, (ax_r, ax_f) = plt.subplots(2, 1, figsize=(10, 8), sharex=True, gridspec_kw={"height_ratios": [1, 1.2]})
    ax_r.plot(t_r, r, color="k", lw=1.0, label=f"relative motion, strip {strip} (x = {x:.1f} m)")
    ax_r.axhline(draught_m, color="tab:red", ls="--", lw=0.8, label=f"keel emerges (r = T = {draught_m:.2f} m)")
    ax_r.axhline(draught_m - deck_m, color="tab:blue", ls="--", lw=0.8, label=f"water at the deck (r = {draught_m - deck_m:.2f} m)")
    kind, mine = events["kind"], events["strip"] == strip
    for k, marker, colour in (("bottom", "v", "tab:red"), ("momentum", "o", "tab:orange")):
        t_e = events["t_s"][mine & (kind == k)]
        if len(t_e):
            ax_r.plot(t_e, np.interp(t_e, t_r, r), marker, color=colour, ls="none", label=f"{k} slam of this strip ({len(t_e)})")
    bottom_any = events["t_s"][kind == "bottom"]
    if len(bottom_any):
        ax_r.vlines(np.unique(bottom_any), 0, 1, transform=ax_r.get_xaxis_transform(), color="tab:red", alpha=0.15, lw=0.8)
    ax_r.set_ylabel("relative motion, hull up [m]")
    ax_r.grid(True, alpha=0.3)
    ax_r.legend(loc="upper right", fontsize=7)
    ax_r.set_title(f"Slamming {title}: {int((kind == 'bottom').sum())} bottom and "
                   f"{int((kind == 'momentum').sum())} momentum events (red lines: bottom slams at any strip)")

    t, xs, grid = _load_grid(loads)
    # equally spaced in t and x: an image is the heat map, and far cheaper to draw than a mesh
    dt = t[1] - t[0] if t.size > 1 else 1.0
    dx = xs[1] - xs[0] if xs.size > 1 else 1.0
    mesh = ax_f.imshow(grid, origin="lower", aspect="auto", interpolation="nearest", cmap="magma_r",
                       extent=(t[0] - dt / 2, t[-1] + dt / 2, xs[0] - dx / 2, xs[-1] + dx / 2))
    fig.colorbar(mesh, ax=ax_f, label="impact force, bottom + momentum [kN/m]")
    ax_f.set_ylabel("x from AP [m]")
    ax_f.set_xlabel("t [s]")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def run(params: dict, paths: Paths, cases: dict) -> None:
    """Draw the slamming figure of every case of ``cases`` (``PLOTS["plot_slamming"]``)."""
    sections = io.read_table(paths.input("sections"), "sections")
    impact = io.read_table(paths.input("impact_added_mass"), "impact_added_mass")
    (template,) = PLOTS["plot_slamming"].figures
    for case_id in cases:
        bow = bow_relative_motion(io.read_table(paths.input("response", case_id), "response"),
                                  io.read_table(paths.input("case", case_id), "case"))
        draught = float(sections["draught_m"][sections["strip"] == bow[0]][0])
        deck = float(impact["draught_m"][impact["strip"] == bow[0]].max())
        path = Path(paths.root) / template.format(case=case_id)
        path.parent.mkdir(parents=True, exist_ok=True)
        plot_slamming(bow, draught, deck, io.read_table(paths.input("slam_events", case_id), "slam_events"),
                      io.read_table(paths.input("slam_loads", case_id), "slam_loads"), path, title=case_id)


if __name__ == "__main__":
    raise SystemExit(main("plot_slamming"))
