"""Stage ``whipping`` (per case): the hull girder's modal response to the slam loads.

Reads the slam loads of the case (``slam_loads.csv.gz``), its time axis and encounter period
(``case.csv``), the wet modes and the wet mass of the modes stage (``frequencies.csv``,
``shapes.csv``, ``wet_mass.csv``) and the strips (``sections.csv``); the damping of every elastic
mode comes from ``whipping.log_decrement`` here. Writes ``whipping.csv`` (shear, moment and the
acceleration of the modes at the cuts and ends), ``whipping_sections.csv.gz`` (the moment and shear
at every strip boundary over the steady cycle, or the whole record with ``output.strip_histories``)
and, with that option, ``whipping_modes.csv.gz``. The physics is in :mod:`twostep.whipping`.
"""

from __future__ import annotations

import logging

import numpy as np

from twostep import io, whipping
from twostep.quantities import STATION_KEYS, station_x_m
from twostep.stages import Paths, case_scalars, main, table_enabled
from twostep.strips import Strips
from twostep.superpose import last_period

log = logging.getLogger(__name__)


def load_matrix(loads: io.Columns, strips: Strips, n_samples: int, time_step_s: float) -> np.ndarray:
    """Total slam load per unit length (n_samples, n_strips) [N/m] from the ``slam_loads`` table.

    Rows are placed by their time index round(t / dt) (the table's times are written to 10
    significant digits) and their strip number; strips without rows carry no load.
    """
    it = np.rint(loads["t_s"] / time_step_s).astype(int)
    if it.size and (it.min() < 0 or it.max() >= n_samples):
        raise ValueError(f"slam loads: times {loads['t_s'].min()} to {loads['t_s'].max()} s outside the case's time axis")
    ix = strips.index(loads["strip"])
    total = (loads["f_bottom_kn_m"] + loads["f_momentum_kn_m"]) * 1e3
    f = np.zeros((n_samples, len(strips)))
    np.add.at(f, (it, ix), total)
    return f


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


def response(params: dict, paths: Paths, case_id: str, sc: dict) -> dict:
    """The whipping response of one case: the modal model of the modes stage under its slam loads.

    Returns the dict of :func:`twostep.whipping.whipping_response` with ``t``, ``modes``,
    ``mode_names``, ``zeta``, ``phi_ends`` (the shapes at the AP and FP), ``cuts_named`` and
    ``cuts_all`` (the strip boundaries) added.
    """
    n, dt = int(sc["n_samples"]), sc["time_step_s"]
    strips = Strips.from_columns(io.read_table(paths.input("sections"), "sections"))
    freq = io.read_table(paths.input("mode_frequencies"), "mode_frequencies")
    shapes = io.read_table(paths.input("mode_shapes"), "mode_shapes")
    wet_mass = wet_mass_of(io.read_table(paths.input("wet_mass"), "wet_mass"), strips, paths.input("wet_mass"))
    keep = kept_modes(freq, params)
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
    t = np.arange(n) * dt
    f = load_matrix(io.read_table(paths.input("slam_loads", case_id), "slam_loads"), strips, n, dt)
    cuts_named = np.array(list(station_x_m(length).values()))
    res = whipping.whipping_response(
        t, f, x_m=x, width_m=width, wet_mass_kg_m=wet_mass, shapes=phi_all[:, : x.size],
        omega_rad_s=2 * np.pi * freq["wet_hz"][keep],
        zeta=np.where(modes >= 2, zeta, 0.0),
        generalised_mass_kg=gen_mass,
        x_cuts_m=np.concatenate([cuts_named, strips.edges_m]),
        initial_state=params["whipping"]["initial_state"], period_s=sc["encounter_period_s"],
    )
    res.update(t=t, modes=modes, mode_names=list(freq["name"][keep]), zeta=zeta, phi_ends=phi_all[:, x.size :],
               cuts_named=cuts_named, cuts_all=strips.edges_m)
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
    acc_ends = res["q_ddot"] @ res["phi_ends"]  # (nt, 2): AP, FP
    whip["acceleration_ap_m_s2"] = acc_ends[:, 0]
    whip["acceleration_fp_m_s2"] = acc_ends[:, 1]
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
    log.info(
        "%d slam-load samples, %d modes (%s), damping ratio %.6f (log decrement %g), initial state %s; "
        "peak whipping VBM %.4g kN m; moment left at the ends %.3g %% of the peak",
        res["t"].size, len(res["modes"]), ", ".join(res["mode_names"]), res["zeta"], params["whipping"]["log_decrement"],
        params["whipping"]["initial_state"], peak / 1e3, 100 * max(abs(mo[:, nn]).max(), abs(mo[:, -1]).max()) / peak,
    )
    full = table_enabled("whipping_modes", params)
    io.write_tables(tables(res, paths, case_id, full=full, period_s=sc["encounter_period_s"]))


if __name__ == "__main__":
    raise SystemExit(main("whipping"))
