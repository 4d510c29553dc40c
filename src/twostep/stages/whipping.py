"""Stage ``whipping`` (per case): the hull girder's modal response to the slam loads.

Reads the slam loads and events of the case (``slam_loads.csv.gz``, ``slam_events.csv``), its time
axis and encounter period (``case.csv``), the wet modes and the wet mass of the modes stage
(``frequencies.csv``, ``shapes.csv``, ``wet_mass.csv``) and the strips (``sections.csv``); the damping
of every elastic mode comes from ``whipping.log_decrement`` here. The moments take the rigid modes
and ``whipping.n_elastic_modes`` elastic ones, the accelerations the rigid modes and the elastic ones
up to ``whipping.acceleration_cutoff_hz`` (:func:`acceleration_modes`); both sets are integrated
together. Writes ``whipping.csv`` (shear, moment and acceleration at the cuts and ends in the state of
``whipping.initial_state``, and the response from rest for the first-slam reading, with its window),
``whipping_sections.csv.gz`` (the moment and shear at every strip boundary over the steady cycle, or
the whole record with ``output.strip_histories``) and, with that option, ``whipping_modes.csv.gz``.
:func:`case_model` is shared with the stiffness scan. The physics is in :mod:`twostep.whipping`.
"""

from __future__ import annotations

import logging

import numpy as np

from twostep import io, superpose, whipping
from twostep.quantities import STATION_KEYS, station_x_m
from twostep.stages import Paths, case_scalars, main, table_enabled
from twostep.strips import Strips
from twostep.superpose import last_period

log = logging.getLogger(__name__)


def load_matrix(loads: io.Columns, strips: Strips, n_samples: int, time_step_s: float, rows=None) -> np.ndarray:
    """Total slam load per unit length (n_samples, n_strips) [N/m] from the ``slam_loads`` table.

    Rows are placed by their time index round(t / dt) (the table's times are written to 10
    significant digits) and their strip number; strips without rows carry no load. ``rows``
    (bool, one per table row) keeps only some rows.
    """
    it = np.rint(loads["t_s"] / time_step_s).astype(int)
    if it.size and (it.min() < 0 or it.max() >= n_samples):
        raise ValueError(f"slam loads: times {loads['t_s'].min()} to {loads['t_s'].max()} s outside the case's time axis")
    ix = strips.index(loads["strip"])
    total = (loads["f_bottom_kn_m"] + loads["f_momentum_kn_m"]) * 1e3
    keep = np.ones(it.size, bool) if rows is None else np.asarray(rows, bool)
    f = np.zeros((n_samples, len(strips)))
    np.add.at(f, (it[keep], ix[keep]), total[keep])
    return f


def cut_entry_rows(loads: io.Columns, events: io.Columns, record_s: float) -> np.ndarray:
    """Rows of the ``slam_loads`` table that belong to entry phases under way at the record's start.

    An event with ``complete = 0`` whose pulse starts in the first half of the record was cut by
    its start (one cut by the end starts within half a period of the end): its entry began in the
    cycle before t = 0. Every load of that strip up to the latest ``t_end_s`` of such events is
    that entry's (a strip's next entry comes half a period later at the earliest).
    """
    cut = (events["complete"].astype(int) == 0) & (events["t_start_s"] < 0.5 * record_s)
    out = np.zeros(loads["t_s"].size, bool)
    for strip in np.unique(events["strip"][cut]):
        t_end = events["t_end_s"][cut & (events["strip"] == strip)].max()
        out |= (loads["strip"] == strip) & (loads["t_s"] <= t_end + 1e-9 * max(1.0, record_s))
    return out


def kept_modes(freq: io.Columns, params: dict) -> np.ndarray:
    """Positions in the frequencies table of the modes used: rigid (if on) and the first elastic ones."""
    p = params["whipping"]
    n_elastic = int(p["n_elastic_modes"])
    mode = freq["mode"].astype(int)
    available = int((mode >= 2).sum())
    if n_elastic > available:
        raise ValueError(
            f"'whipping.n_elastic_modes' = {n_elastic}: expected at most the {available} elastic modes of the "
            "modes stage (raise 'modes.n_elastic_modes')"
        )
    keep = (mode < 2 + n_elastic) & ((mode >= 2) | bool(p["rigid_modes"]))
    return np.flatnonzero(keep)[np.argsort(mode[keep], kind="stable")]


def acceleration_modes(freq: io.Columns, params: dict) -> np.ndarray:
    """Positions in the frequencies table of the modes of the accelerations: rigid (if on) and every
    elastic mode with a wet frequency at or below ``whipping.acceleration_cutoff_hz``.

    Raises
    ------
    ValueError
        If no mode of the modes stage lies above the cut-off: modes beyond those computed might
        lie below it too.
    """
    p = params["whipping"]
    cutoff = float(p["acceleration_cutoff_hz"])
    mode, hz = freq["mode"].astype(int), freq["wet_hz"].astype(float)
    elastic = mode >= 2
    if not (hz[elastic] > cutoff).any():
        top = float(hz[elastic].max()) if elastic.any() else 0.0
        raise ValueError(
            f"'whipping.acceleration_cutoff_hz' = {cutoff:g} Hz: expected a value below the wet frequency of the "
            f"highest mode of the modes stage ({top:.4g} Hz, {int(elastic.sum())} elastic modes), so that every mode "
            "below the cut-off is known (raise 'modes.n_elastic_modes' or lower the cut-off)"
        )
    keep = (elastic & (hz <= cutoff)) | (~elastic & bool(p["rigid_modes"]))
    return np.flatnonzero(keep)[np.argsort(mode[keep], kind="stable")]


def mode_shapes_at(shapes: io.Columns, modes: np.ndarray, x_m: np.ndarray) -> np.ndarray:
    """Deflections (n_modes, n_x) of ``modes`` at ``x_m`` from the FE mode-shape table."""
    out = []
    for r in modes:
        rows = shapes["mode"] == r
        order = np.argsort(shapes["x_m"][rows], kind="stable")
        out.append(whipping.interpolate_shapes(shapes["x_m"][rows][order], shapes["deflection_m"][rows][order], x_m)[0])
    return np.array(out)


def wet_mass_of(wet: io.Columns, strips: Strips, where) -> np.ndarray:
    """Wet mass per unit length of every strip [kg/m] from the modes stage's ``wet_mass`` table."""
    out = np.full(len(strips), np.nan)
    out[strips.index(wet["strip"])] = wet["wet_mass_kg_m"]
    if np.isnan(out).any():
        raise ValueError(f"{where}: no wet mass for strip(s) {list(strips.strip[np.isnan(out)])}")
    return out


def case_model(params: dict, paths: Paths, case_id: str, sc: dict, *, with_accelerations: bool = True) -> dict:
    """The modal model of the modes stage and the slam loads of one case, as the whipping readings need them.

    Parameters
    ----------
    params : dict
        ``whipping`` (``log_decrement``, ``n_elastic_modes``, ``rigid_modes``, and with
        ``with_accelerations`` ``acceleration_cutoff_hz``), ``ship.length_m``.
    paths : Paths
        Reads ``sections``, ``mode_frequencies``, ``mode_shapes``, ``wet_mass``, ``slam_loads`` and
        ``slam_events`` of the case.
    case_id : str
    sc : dict
        The case's ``case.csv`` scalars (:func:`twostep.stages.case_scalars`).
    with_accelerations : bool
        Also integrate the modes of the accelerations (:func:`acceleration_modes`).

    Returns
    -------
    dict
        ``t`` [s]; ``load`` and ``load_first`` (nt, nx) [N/m]: every slam load, and the loads of
        the first-slam reading (without the entries under way at t = 0, :func:`cut_entry_rows`);
        ``first_window`` (nt,) bool (:func:`twostep.superpose.first_slam_window` of
        ``load_first``); ``model``: the keyword arguments of
        :func:`twostep.whipping.whipping_response` but the time, load and initial state
        (``x_m``, ``width_m``, ``wet_mass_kg_m``, ``shapes``, ``omega_rad_s``, ``zeta``,
        ``generalised_mass_kg``); ``vbm`` and ``acc`` (n_modes,) bool: the modes of the moment
        and of the accelerations; ``modes``, ``mode_names``, ``zeta`` (of the elastic modes),
        ``phi_ends`` (n_modes, 2: the shapes at the AP and FP), ``period`` [s].
    """
    n, dt = int(sc["n_samples"]), sc["time_step_s"]
    mm = modal_model(params, paths, with_accelerations=with_accelerations)
    t = np.arange(n) * dt
    loads = io.read_table(paths.input("slam_loads", case_id), "slam_loads")
    events = io.read_table(paths.input("slam_events", case_id), "slam_events")
    load = load_matrix(loads, mm["strips"], n, dt)
    cut = cut_entry_rows(loads, events, t[-1])
    load_first = load_matrix(loads, mm["strips"], n, dt, rows=~cut) if cut.any() else load
    period = sc["encounter_period_s"]
    return {
        "t": t, "load": load, "load_first": load_first, "period": period,
        "first_window": superpose.first_slam_window(t, (load_first != 0).any(axis=1), period),
        **{k: v for k, v in mm.items() if k != "strips"}, "n_cut_entry_loads": int(cut.sum()),
    }


def modal_model(params: dict, paths: Paths, *, with_accelerations: bool = True) -> dict:
    """The modal model of the modes stage as the whipping readings need it (:func:`case_model`
    without the loads): ``strips``, ``model``, ``vbm``, ``acc``, ``modes``, ``mode_names``, ``zeta``,
    ``phi_ends`` and ``edges`` (the strip boundaries) [m]."""
    strips = Strips.from_columns(io.read_table(paths.input("sections"), "sections"))
    freq = io.read_table(paths.input("mode_frequencies"), "mode_frequencies")
    shapes = io.read_table(paths.input("mode_shapes"), "mode_shapes")
    wet_mass = wet_mass_of(io.read_table(paths.input("wet_mass"), "wet_mass"), strips, paths.input("wet_mass"))
    vbm_pos = kept_modes(freq, params)
    acc_pos = acceleration_modes(freq, params) if with_accelerations else vbm_pos
    keep = np.union1d(vbm_pos, acc_pos)
    keep = keep[np.argsort(freq["mode"][keep].astype(int), kind="stable")]
    modes = freq["mode"][keep].astype(int)
    zeta = whipping.damping_ratio(params["whipping"]["log_decrement"])
    # shapes at the strip centres and, with no weight in the quadrature, at the AP and the FP
    length = float(params["ship"]["length_m"])
    x, width = strips.x_m, strips.width_m
    phi_all, gen_mass = whipping.strip_consistent_modes(
        mode_shapes_at(shapes, modes, np.concatenate([x, [0.0, length]])),
        np.concatenate([wet_mass * width, np.zeros(2)]),
        n_rigid=int((modes < 2).sum()),
    )
    return {
        "strips": strips,
        "model": {
            "x_m": x, "width_m": width, "wet_mass_kg_m": wet_mass, "shapes": phi_all[:, : x.size],
            "omega_rad_s": 2 * np.pi * freq["wet_hz"][keep], "zeta": np.where(modes >= 2, zeta, 0.0),
            "generalised_mass_kg": gen_mass,
        },
        "vbm": np.isin(keep, vbm_pos), "acc": np.isin(keep, acc_pos), "modes": modes,
        "mode_names": list(freq["name"][keep]), "zeta": zeta, "phi_ends": phi_all[:, x.size :],
        "edges": strips.edges_m,
    }


def response(params: dict, paths: Paths, case_id: str, sc: dict) -> dict:
    """The whipping response of one case, in the two readings of :mod:`twostep.superpose`.

    Returns the dict of :func:`twostep.whipping.whipping_response` (the response of
    ``whipping.initial_state``, moment and shear at SS2, SS5, SS7.5 and every strip boundary)
    with the entries of :func:`case_model` and ``cuts_named``, ``cuts_all`` (the strip
    boundaries), ``acc_ends`` (nt, 2: the acceleration at the AP and FP of the modes below the
    cut-off) and ``first``: the response from rest to ``load_first`` (moment and shear at the
    named cuts, ``acc_ends``).
    """
    cm = case_model(params, paths, case_id, sc)
    length = float(params["ship"]["length_m"])
    cuts_named = np.array(list(station_x_m(length).values()))
    edges = cm["edges"]
    res = whipping.whipping_response(
        cm["t"], cm["load"], **cm["model"], x_cuts_m=np.concatenate([cuts_named, edges]),
        initial_state=params["whipping"]["initial_state"], period_s=cm["period"], inertia_modes=cm["vbm"],
    )
    first = whipping.whipping_response(cm["t"], cm["load_first"], **cm["model"], x_cuts_m=cuts_named, initial_state="rest",
                                       inertia_modes=cm["vbm"])
    for r in (res, first):
        r["acc_ends"] = r["q_ddot"][:, cm["acc"]] @ cm["phi_ends"][cm["acc"]]  # (nt, 2): AP, FP
    res.update(cm, cuts_named=cuts_named, cuts_all=edges, first=first)
    return res


def tables(res: dict, paths: Paths, case_id: str, *, full: bool, period_s: float) -> dict:
    """The ``whipping``, ``whipping_sections`` and (with ``full``) ``whipping_modes`` tables of a case."""
    t, nn, cuts_all = res["t"], len(res["cuts_named"]), res["cuts_all"]
    v, mo = res["shear_n"], res["moment_nm"]
    whip = {"t_s": t}
    for i, key in enumerate(STATION_KEYS.values()):
        whip[f"vbm_{key}_knm"] = mo[:, i] / 1e3
    for i, key in enumerate(STATION_KEYS.values()):
        whip[f"shear_{key}_kn"] = v[:, i] / 1e3
    whip["acceleration_ap_m_s2"] = res["acc_ends"][:, 0]
    whip["acceleration_fp_m_s2"] = res["acc_ends"][:, 1]
    first = res["first"]
    for i, key in enumerate(STATION_KEYS.values()):
        whip[f"vbm_{key}_first_slam_knm"] = first["moment_nm"][:, i] / 1e3
    whip["acceleration_ap_first_slam_m_s2"] = first["acc_ends"][:, 0]
    whip["acceleration_fp_first_slam_m_s2"] = first["acc_ends"][:, 1]
    whip["first_slam_window"] = res["first_window"].astype(int)
    rows = np.ones(t.size, bool) if full else last_period(t, period_s)
    ts = t[rows]
    sections = {
        "t_s": np.repeat(ts, cuts_all.size),
        "x_m": np.tile(cuts_all, ts.size),
        "vbm_knm": mo[rows, nn:].ravel() / 1e3,
        "shear_kn": v[rows, nn:].ravel() / 1e3,
    }
    out = {"whipping": (whip, paths.output("whipping", case_id)), "whipping_sections": (sections, paths.output("whipping_sections", case_id))}
    if full:
        modal = {
            "t_s": np.tile(t, len(res["modes"])),
            "mode": np.repeat(res["modes"], t.size),
            "coordinate_m": res["q"].T.ravel(),
            "velocity_m_s": res["q_dot"].T.ravel(),
            "acceleration_m_s2": res["q_ddot"].T.ravel(),
            "modal_force_n": res["modal_force"].T.ravel(),
        }
        out["whipping_modes"] = (modal, paths.output("whipping_modes", case_id))
    return out


def run_case(params: dict, paths: Paths, case_id: str, case: dict) -> None:
    """Whipping of one case: modal response to the slam loads, shear and moment by force summation."""
    sc = case_scalars(paths, case_id)
    res = response(params, paths, case_id, sc)
    mo, nn = res["moment_nm"], len(res["cuts_named"])
    peak = max(np.abs(mo).max(), 1e-300)
    names = np.array(res["mode_names"])
    window = res["t"][res["first_window"]]
    log.info(
        "%d slam-load samples, %d modes (%s), damping ratio %.6f (log decrement %g), initial state %s; "
        "moment of %s, accelerations of %s (wet frequency <= %g Hz); peak whipping VBM %.4g kN m; "
        "moment left at the ends %.3g %% of the peak",
        res["t"].size, len(res["modes"]), ", ".join(names), res["zeta"], params["whipping"]["log_decrement"],
        params["whipping"]["initial_state"], ", ".join(names[res["vbm"]]), ", ".join(names[res["acc"]]),
        params["whipping"]["acceleration_cutoff_hz"], peak / 1e3,
        100 * max(abs(mo[:, nn]).max(), abs(mo[:, -1]).max()) / peak,
    )
    log.info(
        "first-slam reading from rest over %.4g to %.4g s; %d load samples of entries under way at t = 0 left out; "
        "peak first-slam whipping VBM5 %.4g kN m",
        window[0], window[-1], res["n_cut_entry_loads"], np.abs(res["first"]["moment_nm"][:, 1]).max() / 1e3,
    )
    full = table_enabled("whipping_modes", params)
    io.write_tables(tables(res, paths, case_id, full=full, period_s=sc["encounter_period_s"]))


if __name__ == "__main__":
    raise SystemExit(main("whipping"))
