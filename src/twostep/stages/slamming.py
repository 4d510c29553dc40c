"""Stage ``slamming`` (per wave case): slam events and impact loads of the forebody strips.

Reads the case (``case.csv``) and the complex amplitudes of its linear response
(``response.csv``) of the linear stage, the strips and contours of the hull stage and the impact
added mass of the hydro stage; rebuilds the relative motion r and relative velocity Dr/Dt of every
forebody strip (x >= ``slamming.forebody_from_x_over_l`` L) with
:func:`twostep.response.harmonic_history`, the linear stage's own arithmetic, so that the histories
are those of ``relative_motion.csv.gz`` (written with ``output.strip_histories``) to the last bit; runs :func:`twostep.slamming.slam_strips`;
writes ``slam_events`` and ``slam_loads``. No pandas: the stage runs once per case, and pandas'
import costs more than the physics.

Run it without Snakemake with ``python -m twostep.stages.slamming --config config.yaml``.
"""

from __future__ import annotations

import logging
from typing import Mapping

import numpy as np

from twostep import io, slamming
from twostep.response import harmonic_history, time_axis
from twostep.slamming import SlammingError, StripSection
from twostep.stages import Paths, case_scalars, main
from twostep.strips import Strips

log = logging.getLogger(__name__)


# --------------------------------------------------------------------------- inputs
def forebody_mask(x_m, *, length_m: float, forebody_from_x_over_l: float) -> np.ndarray:
    """Which of the strips at ``x_m`` [m] are examined: x >= forebody_from_x_over_l L (bool mask).

    Raises
    ------
    SlammingError
        If none is.
    """
    x = np.asarray(x_m, float)
    x_min = forebody_from_x_over_l * length_m
    keep = x >= x_min - 1e-9 * length_m
    if not keep.any():
        span = f"x_m {x.min():.3f} to {x.max():.3f} m" if x.size else "no strip"
        raise SlammingError(
            f"'slamming.forebody_from_x_over_l' = {forebody_from_x_over_l!r}: response.csv has no relative motion "
            f"at a strip with x_m >= {x_min:.3f} m (its strips span {span})"
        )
    return keep


def forebody_histories(response: io.Columns, case: Mapping[str, float], *, length_m: float, forebody_from_x_over_l: float):
    """Relative motion and velocity histories of the forebody strips, rebuilt from their amplitudes.

    Parameters
    ----------
    response : Columns
        The ``response`` table of the case (rows ``relative_motion`` and ``relative_velocity``).
    case : mapping
        :func:`twostep.stages.case_scalars` of the case.
    length_m : float
        Lpp [m].
    forebody_from_x_over_l : float
        Aft end of the strips examined, x/Lpp [-].

    Returns
    -------
    t_s : ndarray, shape (nt,)
        The case's time axis [s].
    strip, x_m : ndarray, shape (n,)
        Strip numbers (ascending) and centres [m] of the strips with x_m >= forebody_from_x_over_l L.
    r, v, r_dot : ndarray, shape (n, nt)
        Relative motion [m], relative velocity Dr/Dt [m/s] (the rate the water passing the section
        sees) and the rate of the relative motion at a fixed point of the ship,
        :math:`\\partial r/\\partial t = \\mathrm{Re}[i\\omega_e \\hat r\\, e^{i\\omega_e t}]` (Ochi's) [m/s].
    """
    rows = {}
    for quantity in ("relative_motion", "relative_velocity"):
        sel = response.where(response["quantity"] == quantity)
        rows[quantity] = sel.where(np.argsort(sel["strip"], kind="stable"))
    rm, rv = rows["relative_motion"], rows["relative_velocity"]
    if not (np.array_equal(rm["strip"], rv["strip"]) and np.array_equal(rm["x_m"], rv["x_m"])):
        raise SlammingError("response.csv: the relative_motion and relative_velocity rows are not of the same strips")
    x = np.asarray(rm["x_m"], float)
    keep = forebody_mask(x, length_m=length_m, forebody_from_x_over_l=forebody_from_x_over_l)
    t = time_axis(int(case["n_samples"]), case["time_step_s"])
    wave = (case["wave_amplitude_m"], case["encounter_omega_rad_s"], case["phase_origin_rad"], t)
    r = harmonic_history(rm["real"][keep] + 1j * rm["imag"][keep], *wave)
    v = harmonic_history(rv["real"][keep] + 1j * rv["imag"][keep], *wave)
    r_dot = harmonic_history(1j * case["encounter_omega_rad_s"] * (rm["real"][keep] + 1j * rm["imag"][keep]), *wave)
    return t, np.asarray(rm["strip"][keep], int), x[keep], r, v, r_dot


def strip_sections(
    strips: Strips,
    impact: Mapping[str, np.ndarray],
    contours: Mapping[str, np.ndarray],
    strip_ids,
    x_m,
    *,
    bottom_height_over_draught: float,
    min_deadrise_deg: float,
    tolerance_m: float,
) -> list[StripSection]:
    """The :class:`~twostep.slamming.StripSection` of each of the strips ``strip_ids`` at ``x_m`` [m].

    ``impact`` and ``contours`` are the ``impact_added_mass`` and ``contours`` tables (columns);
    every strip must be one of ``strips`` with at least two rows in each, at the same x_m to
    ``tolerance_m`` [m].
    """
    where = {int(s): i for i, s in enumerate(strips.strip)}
    imp_strip, con_strip = np.asarray(impact["strip"]), np.asarray(contours["strip"])
    out = []
    for s, x_rel in zip(np.asarray(strip_ids, int), np.asarray(x_m, float)):
        if s not in where:
            raise SlammingError(
                f"strip {s} of response.csv is not in sections.csv (strips {strips.strip.min()}..{strips.strip.max()})"
            )
        i, x_s = where[s], float(strips.x_m[where[s]])
        tab = np.flatnonzero(imp_strip == s)
        tab = tab[np.argsort(impact["draught_m"][tab], kind="stable")]
        if len(tab) < 2:
            raise SlammingError(f"impact_added_mass.csv: strip {s} has {len(tab)} rows; expected the immersions from 0 to the deck")
        con = np.flatnonzero(con_strip == s)
        if len(con) < 2:
            raise SlammingError(f"contours.csv: strip {s} has {len(con)} points; expected its contour from keel to deck")
        for name, x in (("impact_added_mass.csv", impact["x_m"][tab[0]]), ("contours.csv", contours["x_m"][con[0]])):
            if abs(x - x_s) > tolerance_m:
                raise SlammingError(f"{name}: strip {s} at x_m = {float(x)!r}; expected {x_s!r} as in sections.csv (same hull strips)")
        if abs(x_rel - x_s) > tolerance_m:
            raise SlammingError(f"response.csv: strip {s} at x_m = {float(x_rel)!r}; sections.csv has {x_s!r}")
        out.append(StripSection.from_strip(
            strips, i, impact["draught_m"][tab], impact["m_inf_kg_m"][tab], contours["z_m"][con],
            contours["half_breadth_m"][con], bottom_height_over_draught=bottom_height_over_draught,
            min_deadrise_deg=min_deadrise_deg,
        ))
    return out


# --------------------------------------------------------------------------- tables
def event_columns(events) -> dict[str, np.ndarray]:
    """The events of :func:`twostep.slamming.slam_strips` (records, or columns with ``as_columns``)
    as the ``slam_events`` columns, in time order (then strip, then kind; stable), forces in kN."""
    def col(key, dtype=float):
        if isinstance(events, dict):
            return np.asarray(events[key]).astype(dtype)
        return np.array([e[key] for e in events], dtype=dtype)

    strip, t, kind = col("strip", int), col("t_s"), col("kind", object)
    kind_rank = np.unique(kind, return_inverse=True)[1].ravel() if len(kind) else np.zeros(0, int)
    order = np.lexsort((kind_rank, strip, t))
    out = {
        "strip": strip, "x_m": col("x_m"), "kind": kind, "t_s": t, "t_start_s": col("t_start_s"),
        "t_end_s": col("t_end_s"), "entry_velocity_m_s": col("entry_velocity_m_s"),
        "threshold_rate_m_s": col("threshold_rate_m_s"),
        "peak_force_kn_m": col("peak_force_n_m") / 1e3, "impulse_kn_s_m": col("impulse_n_s_m") / 1e3,
        "deadrise_deg": col("deadrise_deg"), "time_above_deck_s": col("time_above_deck_s"),
        "complete": col("complete", int),
    }
    return {"event": np.arange(strip.size), **{k: a[order] for k, a in out.items()}}


def load_columns(t_s, sections: list[StripSection], f_bottom_n_m, f_momentum_n_m) -> dict[str, np.ndarray]:
    """The forces (n, nt) [N/m] as the ``slam_loads`` columns, by time, then strip, in kN/m: the
    samples where a strip carries a force (every other strip and sample carries none)."""
    n, nt = len(sections), len(t_s)
    cols = {
        "t_s": np.repeat(np.asarray(t_s, float), n),
        "strip": np.tile(np.array([s.strip for s in sections], int), nt),
        "x_m": np.tile(np.array([s.x_m for s in sections], float), nt),
        "f_bottom_kn_m": (f_bottom_n_m / 1e3).T.ravel(),
        "f_momentum_kn_m": (f_momentum_n_m / 1e3).T.ravel(),
    }
    loaded = (cols["f_bottom_kn_m"] != 0.0) | (cols["f_momentum_kn_m"] != 0.0)
    return {c: v[loaded] for c, v in cols.items()}


def slam_tables(t_s, strip_ids, x_m, r, v, strips: Strips, impact, contours, *, length_m, water_density_kg_m3, r_dot=None,
                **options):
    """The ``slam_events`` and ``slam_loads`` columns of one case.

    ``t_s`` (nt,), ``strip_ids`` and ``x_m`` (n,), ``r``, ``v`` and ``r_dot`` (n, nt) as
    :func:`forebody_histories` returns them (strips aft of the forebody are dropped here; without
    ``r_dot`` the threshold is tested on ``v``); ``options`` the keys of the ``slamming`` config
    section.
    """
    slamming.check_options(options["bottom_model"], options["ochi_motter_k0"])
    keep = forebody_mask(x_m, length_m=length_m, forebody_from_x_over_l=options["forebody_from_x_over_l"])
    order = np.argsort(np.asarray(strip_ids)[keep], kind="stable")
    strip_ids, x_m = np.asarray(strip_ids)[keep][order], np.asarray(x_m, float)[keep][order]
    r, v = np.asarray(r, float)[keep][order], np.asarray(v, float)[keep][order]
    r_dot = v if r_dot is None else np.asarray(r_dot, float)[keep][order]
    secs = strip_sections(
        strips, impact, contours, strip_ids, x_m, bottom_height_over_draught=options["bottom_height_over_draught"],
        min_deadrise_deg=options["min_deadrise_deg"], tolerance_m=1e-6 * length_m + 1e-6,
    )
    negative = sum(int((np.diff(s.table_m_inf_kg_m) < 0).sum()) for s in secs)
    if negative:
        log.warning("impact_added_mass.csv: m_inf decreases with the immersion in %d intervals of the forebody: no "
                    "momentum force there", negative)
    keys = ("threshold_velocity_coefficient", "bottom_model", "ochi_motter_k0", "momentum_slamming", "swell_up_factor")
    f_bottom, f_momentum, events = slamming.slam_strips(
        t_s, r, v, secs, relative_rate_m_s=r_dot, length_m=length_m, water_density_kg_m3=water_density_kg_m3, **{k: options[k] for k in keys},
    )
    return event_columns(events), load_columns(t_s, secs, f_bottom, f_momentum)


def log_events(events: Mapping[str, np.ndarray]) -> None:
    """Log the events of each kind and warn where the water stood above the deck."""
    for kind in ("bottom", "bottom_entry", "momentum"):
        m = events["kind"] == kind
        if m.any():
            peak = events["peak_force_kn_m"][m]
            log.info(
                "%s events: %d at %d strips; peak force max %.1f kN/m at x = %.2f m; impulse max %.2f kN s/m; "
                "entry velocity %.3f to %.3f m/s",
                kind, int(m.sum()), len(np.unique(events["strip"][m])), peak.max(), events["x_m"][m][int(np.argmax(peak))],
                events["impulse_kn_s_m"][m].max(), events["entry_velocity_m_s"][m].min(), events["entry_velocity_m_s"][m].max(),
            )
        else:
            log.info("%s events: none", kind)
    if len(events["strip"]):
        strips = np.unique(events["strip"])
        deck = np.array([events["time_above_deck_s"][events["strip"] == s].max() for s in strips])
        if deck.max() > 0:
            log.warning(
                "water above the deck at %d strips (up to %.2f s per cycle at strip %d): green water is outside the method",
                int((deck > 0).sum()), deck.max(), int(strips[np.argmax(deck)]),
            )


# --------------------------------------------------------------------------- stage
def run_case(params: Mapping, paths: Paths, case_id: str, case: Mapping) -> None:
    """The slamming stage of one wave case.

    Parameters
    ----------
    params : mapping
        :func:`twostep.stages.stage_params` of ``slamming``: the ``slamming`` section and
        ``ship.length_m``, ``ship.water_density_kg_m3``.
    paths : Paths
        Where the tables are.
    case_id : str
        The case id.
    case : mapping
        The case of :func:`twostep.config.cases` (not used: ``case.csv`` holds what is needed).
    """
    options = dict(params["slamming"])
    length_m, rho = float(params["ship"]["length_m"]), float(params["ship"]["water_density_kg_m3"])
    slamming.check_options(options["bottom_model"], options["ochi_motter_k0"])
    wave = case_scalars(paths, case_id)
    t, ids, x, r, v, r_dot = forebody_histories(
        io.read_table(paths.input("response", case_id), "response"), wave,
        length_m=length_m, forebody_from_x_over_l=options["forebody_from_x_over_l"],
    )
    strips = Strips.from_columns(io.read_table(paths.input("sections"), "sections"))
    impact = io.read_table(paths.input("impact_added_mass"), "impact_added_mass")
    contours = io.read_table(paths.input("contours"), "contours")
    events, loads = slam_tables(t, ids, x, r, v, strips, impact, contours, length_m=length_m, water_density_kg_m3=rho,
                                r_dot=r_dot, **options)
    log_events(events)
    io.write_tables({
        "slam_events": ({c: events[c] for c in io.columns("slam_events")}, paths.output("slam_events", case_id)),
        "slam_loads": ({c: loads[c] for c in io.columns("slam_loads")}, paths.output("slam_loads", case_id)),
    })


if __name__ == "__main__":
    raise SystemExit(main("slamming"))
