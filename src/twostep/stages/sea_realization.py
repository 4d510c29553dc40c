"""Stage ``sea_realization`` (per realization of a sea state): the two-step method on a long irregular record.

Step 1 is linear, so one realization of a sea state is a sum over the transfer functions: the
stage reads ``transfer_functions.csv``, interpolates the heave, pitch and the bending moments at
the Table 3 stations onto the components of the record (:func:`twostep.seastate.record_grid`,
random complex amplitudes of the seeded wave, :func:`twostep.seastate.wave_components`) and builds
by one inverse FFT per series the relative motion, its substantial rate Dr/Dt and its rate in the
ship's frame at every forebody strip, and the linear Table 3 records. Step 2 runs unchanged on
that record: :func:`twostep.slamming.slam_strips` (the strips, contours and impact added mass of
the hull and hydro stages), the modal response of the wet modes from rest, the whipping moment at
the stations, and its superposition on the linear moment. Writes the slam events, the records'
statistics (``responses.csv``), the moment's peaks per wave cycle (``peaks.csv``) and a stretch
around the largest slam (``largest_slam.csv``); the long records themselves are not written (a
3-hour record at 0.01 s is 10^6 samples a series).
"""

from __future__ import annotations

import logging
import math
from typing import Mapping

import numpy as np

from twostep import GRAVITY_M_S2, io, seastate, slamming, whipping
from twostep.quantities import ITEMS, STATIONS, VBM_STATIONS, station_x_m
from twostep.response import transfer_function
from twostep.stages import Paths, main
from twostep.stages.slamming import event_columns, forebody_mask, strip_sections
from twostep.stages.whipping import modal_model
from twostep.strips import Strips

log = logging.getLogger(__name__)

#: Half the length of the stretch of record written around the largest slam [s]: about three
#: encounter periods of the sea states that slam, and ten periods of the 2-node mode's decay.
HISTORY_HALF_WINDOW_S = 30.0


# --------------------------------------------------------------------------- step 1
def linear_model(params: Mapping, paths: Paths) -> dict:
    """The transfer functions step 1 needs, at the wave frequencies of the table's wavelengths.

    Returns
    -------
    dict
        ``length_m``, ``speed_m_s``, ``x_g_m``; ``omega`` (n_w,) wave frequencies [rad/s],
        increasing; ``heave`` [m/m] and ``pitch`` [rad/m] (n_w,), bow down; ``vbm`` (3, n_w) the
        bending moment at the stations of :data:`twostep.quantities.STATIONS` [N m/m];
        ``x_cuts_m`` (3,) their positions.
    """
    length = float(params["ship"]["length_m"])
    speed = float(params["speed"]["froude_number"]) * math.sqrt(GRAVITY_M_S2 * length)
    tf = io.read_table(paths.input("transfer_functions"), "transfer_functions")
    ratios = np.unique(np.asarray(tf["wavelength_over_length"], float))[::-1]  # longest first: omega increasing
    omega = np.sqrt(2.0 * np.pi * GRAVITY_M_S2 / (ratios * length))
    cuts = np.array(list(station_x_m(length).values()))
    heave = np.array([transfer_function(tf, r, "heave") for r in ratios])
    pitch = np.array([transfer_function(tf, r, "pitch") for r in ratios])
    vbm = np.array([transfer_function(tf, r, "bending_moment", cuts) for r in ratios]).T
    rows = np.flatnonzero(np.asarray(tf["quantity"]) == "heave")
    x_g = float(np.asarray(tf["x_m"], float)[rows[0]])
    return {"length_m": length, "speed_m_s": speed, "x_g_m": x_g, "omega": omega, "heave": heave, "pitch": pitch,
            "vbm": vbm, "x_cuts_m": cuts}


def transfer_at(lm: Mapping, omega) -> dict:
    """Heave, pitch and the station moments of ``lm`` (:func:`linear_model`) interpolated to ``omega``
    (:func:`twostep.seastate.interpolate_transfer`, each about its own position)."""
    stack = np.vstack([lm["heave"], lm["pitch"], lm["vbm"]])
    x_ref = np.concatenate([[lm["x_g_m"], lm["x_g_m"]], lm["x_cuts_m"]])
    h = seastate.interpolate_transfer(lm["omega"], stack, x_ref, omega)
    return {"heave": h[0], "pitch": h[1], "vbm": h[2:]}


def point_transfer(lm: Mapping, h: Mapping, omega, x_m) -> dict:
    """Per unit wave amplitude at the points ``x_m`` (n_x,) and the frequencies ``omega`` (n_w,):
    wave ``zeta``, relative motion ``r``, its substantial rate ``v`` (Dr/Dt) and ship-frame rate
    ``r_dot`` (:func:`twostep.seastate.relative_motion_transfer`), vertical acceleration ``acc``;
    each (n_x, n_w), the conventions of :class:`twostep.response.CaseResponse`."""
    omega = np.asarray(omega, float)
    rm = seastate.relative_motion_transfer(h["heave"], h["pitch"], x_m, x_g_m=lm["x_g_m"], omega_rad_s=omega,
                                           speed_m_s=lm["speed_m_s"])
    zeta = np.exp(1j * (omega**2 / GRAVITY_M_S2)[None, :] * np.asarray(x_m, float)[:, None])
    omega_e = seastate.encounter_omega(omega, lm["speed_m_s"])
    return {"zeta": zeta, "r": rm["r"], "v": rm["substantial"], "r_dot": rm["rate"], "acc": -(omega_e**2) * (rm["r"] + zeta)}


def item_transfer(lm: Mapping, h: Mapping, omega) -> dict[str, np.ndarray]:
    """The transfer function of every Table 3 item at ``omega``, in the unit of :data:`ITEMS` per metre
    of wave amplitude (pitch in degrees, moments in kN m)."""
    ends = point_transfer(lm, h, omega, [lm["length_m"], 0.0])  # FP, AP
    out = {
        "PITCH": h["pitch"] * (180.0 / np.pi),
        "RwFP": ends["r"][0], "RwAP": ends["r"][1],
        "VaFP": ends["acc"][0], "VaAP": ends["acc"][1],
    }
    for item, station in VBM_STATIONS.items():
        out[item] = h["vbm"][list(STATIONS).index(station)] / 1e3
    return {item: out[item] for item in ITEMS}


def spectrum_of(sea: Mapping):
    """The wave spectrum S(omega) [m^2 s/rad] of sea state ``sea`` as a function of omega."""
    return lambda omega: seastate.wave_spectrum(
        omega, hs_m=sea["hs_m"], tp_s=sea["tp_s"], kind=sea["spectrum"], gamma=sea["gamma"]
    )


# --------------------------------------------------------------------------- one realization
def forebody_sections(params: Mapping, paths: Paths) -> tuple[Strips, list]:
    """The strips and the :class:`~twostep.slamming.StripSection` of every forebody strip."""
    p, length = params["slamming"], float(params["ship"]["length_m"])
    strips = Strips.from_columns(io.read_table(paths.input("sections"), "sections"))
    keep = forebody_mask(strips.x_m, length_m=length, forebody_from_x_over_l=p["forebody_from_x_over_l"])
    impact = io.read_table(paths.input("impact_added_mass"), "impact_added_mass")
    contours = io.read_table(paths.input("contours"), "contours")
    secs = strip_sections(
        strips, impact, contours, strips.strip[keep], strips.x_m[keep],
        bottom_height_over_draught=p["bottom_height_over_draught"], min_deadrise_deg=p["min_deadrise_deg"],
        tolerance_m=1e-6 * length + 1e-6,
    )
    return strips, secs


def records(params: Mapping, paths: Paths, sea: Mapping, secs: list, lm: Mapping | None = None) -> dict:
    """The linear records of one realization of sea state ``sea`` (a realization's parameters).

    Returns
    -------
    dict
        ``t`` (nt,) [s]; ``r``, ``v``, ``r_dot`` (n_strips, nt) at the forebody strips ``secs``
        [m, m/s]; ``items`` item -> (nt,) record in the unit of :data:`ITEMS`; ``wave_fp`` (nt,)
        [m]; ``grid`` (:func:`twostep.seastate.record_grid`).
    """
    lm = linear_model(params, paths) if lm is None else lm
    dt = float(params["linear"]["time_step_s"])
    grid = seastate.record_grid(sea["duration_s"], dt, lm["omega"][0], lm["omega"][-1], lm["speed_m_s"])
    c = seastate.wave_components(grid, spectrum_of(sea), [int(sea["seed"]), int(sea["realization"])])
    h = transfer_at(lm, grid.omega)
    x = np.array([s.x_m for s in secs])
    pt = point_transfer(lm, h, grid.omega, np.concatenate([x, [lm["length_m"]]]))
    items = item_transfer(lm, h, grid.omega)
    n = x.size
    coefficients = np.vstack([pt["r"][:n], pt["v"][:n], pt["r_dot"][:n], pt["zeta"][n:], np.array(list(items.values()))])
    rec = seastate.synthesize(coefficients * c[None, :], grid, grid.n_samples)
    return {
        "t": np.arange(grid.n_samples) * dt, "r": rec[:n], "v": rec[n : 2 * n], "r_dot": rec[2 * n : 3 * n],
        "wave_fp": rec[3 * n], "items": dict(zip(items, rec[3 * n + 1 :])), "grid": grid,
    }


def whipping_moments(params: Mapping, paths: Paths, t, load_fb, secs, strips: Strips, x_cuts_m) -> np.ndarray:
    """Whipping moment (nt, n_cuts) [N m] at ``x_cuts_m`` from rest under the forebody loads
    ``load_fb`` (n_fb, nt) [N/m] of the strips ``secs``: the rigid and the elastic modes of the
    moment (``whipping.n_elastic_modes``), as the whipping stage's
    (:func:`twostep.whipping.whipping_moments`, without the every-strip arrays)."""
    mm = modal_model(params, paths, with_accelerations=False)
    res = whipping.whipping_moments(t, load_fb, strips.index(np.array([s.strip for s in secs])), **mm["model"],
                                    x_cuts_m=np.asarray(x_cuts_m), inertia_modes=mm["vbm"], initial_state="rest")
    return res["moment_nm"]


def responses_table(rec: Mapping, moments_two_step: Mapping, duration_s: float) -> dict:
    """The ``sea_responses`` columns: the linear records' mean, std and extremes, the two-step extremes of the moments."""
    items = list(ITEMS)
    lin = [rec["items"][i] for i in items]
    two = [moments_two_step.get(i) for i in items]
    nan = float("nan")
    return {
        "item": np.array(items, dtype=object), "unit": np.array([ITEMS[i] for i in items], dtype=object),
        "mean_linear": np.array([x.mean() for x in lin]), "std_linear": np.array([x.std() for x in lin]),
        "max_linear_hog": np.array([x.max() for x in lin]), "max_linear_sag": np.array([-x.min() for x in lin]),
        "max_two_step_hog": np.array([nan if x is None else x.max() for x in two]),
        "max_two_step_sag": np.array([nan if x is None else -x.min() for x in two]),
        "duration_s": np.full(len(items), float(duration_s)),
    }


def peaks_table(t, rec: Mapping, moments_two_step: Mapping) -> dict:
    """The ``sea_cycle_peaks`` columns of every moment (:func:`twostep.seastate.cycle_peaks`)."""
    cols: dict[str, list] = {k: [] for k in ("item", "cycle", "t_start_s", "t_end_s", "linear_hog_knm", "linear_sag_knm",
                                             "two_step_hog_knm", "two_step_sag_knm")}
    for item in VBM_STATIONS:
        pk = seastate.cycle_peaks(rec["items"][item], moments_two_step[item])
        n = len(pk["start"])
        cols["item"] += [item] * n
        cols["cycle"] += list(range(n))
        cols["t_start_s"] += list(t[pk["start"]])
        cols["t_end_s"] += list(t[pk["end"]])
        cols["linear_hog_knm"] += list(pk["linear_hog"])
        cols["linear_sag_knm"] += list(-pk["linear_sag"])
        cols["two_step_hog_knm"] += list(pk["total_hog"])
        cols["two_step_sag_knm"] += list(-pk["total_sag"])
    return {k: np.array(v, dtype=object if k == "item" else (int if k == "cycle" else float)) for k, v in cols.items()}


def history_table(t, rec: Mapping, events: Mapping, load_fb, widths, whip_vbm5_knm) -> dict:
    """The ``sea_history`` columns: +-HISTORY_HALF_WINDOW_S around the largest bottom slam (or the
    largest two-step VBM5 if there is none)."""
    total = rec["items"]["VBM5"] + whip_vbm5_knm
    bottom = np.asarray(events["kind"]) == "bottom"
    if bottom.any():
        centre = float(events["t_s"][bottom][int(np.argmax(events["peak_force_kn_m"][bottom]))])
    else:
        centre = float(t[int(np.argmax(np.abs(total)))])
    rows = np.abs(t - centre) <= HISTORY_HALF_WINDOW_S
    return {
        "t_s": t[rows], "wave_fp_m": rec["wave_fp"][rows], "relative_motion_fp_m": rec["items"]["RwFP"][rows],
        "slam_force_kn": (np.asarray(widths) @ load_fb[:, rows]) / 1e3,
        "vbm5_linear_knm": rec["items"]["VBM5"][rows], "vbm5_whipping_knm": whip_vbm5_knm[rows], "vbm5_two_step_knm": total[rows],
    }


def run_case(params: dict, paths: Paths, realization_id: str, sea: dict) -> None:
    """One realization: linear records, slam events and loads, whipping, the two-step moments."""
    p = params["slamming"]
    strips, secs = forebody_sections(params, paths)
    lm = linear_model(params, paths)
    rec = records(params, paths, sea, secs, lm)
    t, grid = rec["t"], rec["grid"]
    log.info(
        "realization %d of %s: Hs %.3g m, Tp %.3g s (%s), %.0f s at %.4g s (%d samples), %d components from %.4g to "
        "%.4g rad/s of encounter; %d forebody strips", sea["realization"], sea["sea_state"], sea["hs_m"], sea["tp_s"],
        sea["spectrum"], sea["duration_s"], params["linear"]["time_step_s"], t.size, grid.omega.size,
        grid.omega_e[0], grid.omega_e[-1], len(secs),
    )
    keys = ("threshold_velocity_coefficient", "bottom_model", "ochi_motter_k0", "momentum_slamming", "swell_up_factor")
    f_bottom, f_momentum, events = slamming.slam_strips(
        t, rec["r"], rec["v"], secs, relative_rate_m_s=rec["r_dot"], length_m=params["ship"]["length_m"],
        water_density_kg_m3=params["ship"]["water_density_kg_m3"], as_columns=True, **{k: p[k] for k in keys},
    )
    ev = event_columns(events)
    load_fb = f_bottom + f_momentum
    del f_bottom, f_momentum
    whip = whipping_moments(params, paths, t, load_fb, secs, strips, lm["x_cuts_m"]) / 1e3  # (nt, 3) kN m
    two_step = {item: rec["items"][item] + whip[:, list(STATIONS).index(st)] for item, st in VBM_STATIONS.items()}
    for kind in ("bottom", "bottom_entry", "momentum"):
        log.info("%s events: %d", kind, int((ev["kind"] == kind).sum()))
    for item in VBM_STATIONS:
        log.info("%s: linear std %.4g kN m, largest hogging %.4g and sagging %.4g kN m; two-step %.4g and %.4g kN m",
                 item, rec["items"][item].std(), rec["items"][item].max(), -rec["items"][item].min(), two_step[item].max(),
                 -two_step[item].min())
    widths = strips.width_m[strips.index(np.array([s.strip for s in secs]))]
    io.write_tables({
        "sea_slam_events": (ev, paths.output("sea_slam_events", realization_id)),
        "sea_responses": (responses_table(rec, two_step, sea["duration_s"]), paths.output("sea_responses", realization_id)),
        "sea_cycle_peaks": (peaks_table(t, rec, two_step), paths.output("sea_cycle_peaks", realization_id)),
        "sea_history": (history_table(t, rec, ev, load_fb, widths, whip[:, list(STATIONS).index("SS5")]),
                        paths.output("sea_history", realization_id)),
    })


if __name__ == "__main__":
    raise SystemExit(main("sea_realization"))
