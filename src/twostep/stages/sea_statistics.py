"""Stage ``sea_statistics`` (once per run): the short-term statistics of every sea state.

For every sea state of ``sea_states``: the spectral moments of the linear Table 3 responses over
the encounter frequency (the transfer functions of ``transfer_functions.csv`` and the wave
spectrum, :func:`twostep.seastate.spectral_moments`) with the Rayleigh expectations they give,
beside the sample values of its realizations (``responses.csv`` of each); the largest linear and
two-step moments and the whipping factors; the bottom-slam rate of every forebody strip counted in
the realizations against Ochi's closed form from the same spectra; and every realization's cycle
peaks in one table. Writes ``sea_state.csv``, ``statistics.csv``, ``slam_rates.csv`` and
``peaks.csv`` in ``results/seastates/<id>/``.
"""

from __future__ import annotations

import logging
import math
from typing import Mapping

import numpy as np

from twostep import io, seastate, slamming
from twostep.config import realization_id
from twostep.quantities import ITEMS, VBM_STATIONS
from twostep.stages import Paths, case_values, main
from twostep.stages.sea_realization import item_transfer, linear_model, point_transfer, spectrum_of, transfer_at
from twostep.stages.slamming import forebody_mask
from twostep.strips import Strips

log = logging.getLogger(__name__)

#: Points of the uniform wave-frequency grid of the spectral moments over the transfer functions'
#: band: the JONSWAP peak (relative width 0.07) of the default sea state spans about 40 of them.
N_MOMENT_FREQUENCIES = 4001


def spectral_model(lm: Mapping, x_m) -> dict:
    """What the moments of every sea state take and no sea state changes: the uniform wave-frequency
    grid over the band of the transfer functions (:data:`N_MOMENT_FREQUENCIES`), its encounter
    frequencies, the transfer functions of the Table 3 items there (``items``, item -> (n,)) and those
    of the relative motion and its ship-frame rate at the points ``x_m`` (``r``, ``r_dot``, (n_x, n))."""
    omega = np.linspace(lm["omega"][0], lm["omega"][-1], N_MOMENT_FREQUENCIES)
    h = transfer_at(lm, omega)
    pt = point_transfer(lm, h, omega, x_m)
    return {"omega": omega, "omega_e": seastate.encounter_omega(omega, lm["speed_m_s"]),
            "items": item_transfer(lm, h, omega), "r": pt["r"], "r_dot": pt["r_dot"]}


def sea_state_table(sea: Mapping, lm: Mapping, model: Mapping, params: Mapping) -> dict:
    """The ``sea_state`` table (quantity, value, unit) of sea state ``sea`` (``model``: :func:`spectral_model`)."""
    omega, omega_e = model["omega"], model["omega_e"]
    total = sea["hs_m"] ** 2 / 16.0  # the spectrum's m0 over 0 .. inf (twostep.seastate.wave_spectrum)
    m = seastate.spectral_moments(omega, omega_e, np.ones(omega.size), spectrum_of(sea)(omega))  # of the wave itself
    band = float(m[0])
    grid = seastate.record_grid(sea["duration_s"], float(params["linear"]["time_step_s"]), lm["omega"][0], lm["omega"][-1],
                                lm["speed_m_s"])
    rows = [
        ("hs_m", sea["hs_m"], "m"), ("tp_s", sea["tp_s"], "s"), ("gamma", sea["gamma"] if sea["spectrum"] == "jonswap" else 1.0, "-"),
        ("speed_m_s", lm["speed_m_s"], "m/s"), ("omega_min_rad_s", omega[0], "rad/s"), ("omega_max_rad_s", omega[-1], "rad/s"),
        ("encounter_omega_min_rad_s", omega_e[0], "rad/s"), ("encounter_omega_max_rad_s", omega_e[-1], "rad/s"),
        ("wave_variance_m2", total, "m^2"), ("wave_variance_in_band_m2", band, "m^2"),
        ("variance_fraction_in_band", band / total, "-"), ("hs_in_band_m", 4.0 * math.sqrt(band), "m"),
        ("wave_tz_s", seastate.zero_crossing_period(m[0], m[1]), "s"), ("n_components", float(grid.omega.size), "-"),
        ("time_step_s", float(params["linear"]["time_step_s"]), "s"), ("duration_s", float(sea["duration_s"]), "s"),
        ("realizations", float(sea["realizations"]), "-"), ("seed", float(sea["seed"]), "-"),
    ]
    return {
        "quantity": np.array([r[0] for r in rows], dtype=object),
        "value": np.array([float(r[1]) for r in rows]),
        "unit": np.array([r[2] for r in rows], dtype=object),
    }


def statistics_table(sea: Mapping, lm: Mapping, model: Mapping, responses: list[Mapping]) -> dict:
    """The ``sea_statistics`` columns of sea state ``sea`` from the spectra (``model``: :func:`spectral_model`)
    and the realizations' ``responses``."""
    omega = model["omega"]
    s = spectrum_of(sea)(omega)
    items = list(ITEMS)
    h = np.array([model["items"][i] for i in items])
    m = seastate.spectral_moments(omega, model["omega_e"], h, s)  # (n_items, 3)
    duration = float(sea["duration_s"])
    # the response spectra over the encounter frequency, for the sampling error of the std
    omega_e, s_e = seastate.encounter_spectrum(omega, h, s, lm["speed_m_s"])
    err = seastate.std_sampling_error(omega_e, s_e, duration * len(responses))

    def over(col, fn):
        return np.array([fn([float(r[col][r["item"] == i][0]) for r in responses]) for i in items])

    std = np.sqrt(over("std_linear", lambda v: float(np.mean(np.square(v)))))
    lin_hog, lin_sag = over("max_linear_hog", max), over("max_linear_sag", max)
    moments = np.isin(items, list(VBM_STATIONS))
    two_hog = np.where(moments, over("max_two_step_hog", lambda v: max(v) if all(np.isfinite(v)) else np.nan), np.nan)
    two_sag = np.where(moments, over("max_two_step_sag", lambda v: max(v) if all(np.isfinite(v)) else np.nan), np.nan)
    return {
        "item": np.array(items, dtype=object), "unit": np.array([ITEMS[i] for i in items], dtype=object),
        "m0": m[:, 0], "m2": m[:, 1], "m4": m[:, 2],
        "significant_amplitude": seastate.significant_amplitude(m[:, 0]),
        "tz_s": seastate.zero_crossing_period(m[:, 0], m[:, 1]),
        "expected_max_linear": seastate.rayleigh_expected_maximum(m[:, 0], m[:, 1], duration),
        "sim_std_linear": std, "sim_std_error": err,
        "max_linear_hog": lin_hog, "max_linear_sag": lin_sag,
        "max_two_step_hog": two_hog, "max_two_step_sag": two_sag,
        "whipping_factor_hog": two_hog / lin_hog, "whipping_factor_sag": two_sag / lin_sag,
    }


def slam_rates_table(sea: Mapping, lm: Mapping, model: Mapping, params: Mapping, forebody: Mapping,
                     events: list[Mapping]) -> dict:
    """The ``sea_slam_rates`` columns: the bottom slams counted per forebody strip (``forebody``: their
    ``strip``, ``x_m``, ``draught_m``, the points of ``model``) and Ochi's rate."""
    p = params["slamming"]
    ids, x, draught = forebody["strip"], forebody["x_m"], forebody["draught_m"]
    c = float(p["swell_up_factor"])
    m = seastate.spectral_moments(model["omega"], model["omega_e"], c * np.stack([model["r"], model["r_dot"]]),
                                  spectrum_of(sea)(model["omega"]), orders=(0,))[..., 0]
    m_r, m_rd = m  # the variances of r and of its ship-frame rate, per strip
    v_star = slamming.threshold_velocity(lm["length_m"], p["threshold_velocity_coefficient"])
    hours = float(sea["duration_s"]) * len(events) / 3600.0
    slammed = np.concatenate([np.asarray(e["strip"])[np.asarray(e["kind"]) == "bottom"] for e in events])
    counts = np.array([int(np.sum(slammed == sid)) for sid in ids])
    return {
        "strip": ids.astype(int), "x_m": x, "draught_m": draught, "sigma_r_m": np.sqrt(m_r), "sigma_r_dot_m_s": np.sqrt(m_rd),
        "threshold_velocity_m_s": np.full(x.size, v_star), "slams": counts, "slams_per_hour_simulated": counts / hours,
        "standard_error_per_hour": np.sqrt(counts) / hours,
        "slams_per_hour_ochi": 3600.0 * seastate.ochi_slam_rate(m_r, m_rd, draught, v_star),
    }


def peaks_all(peaks: list[Mapping]) -> dict:
    """Every realization's ``sea_cycle_peaks`` in one table with its number."""
    cols = {k: np.concatenate([np.asarray(p[k]) for p in peaks]) for k in peaks[0]}
    return {"realization": np.concatenate([np.full(len(p["cycle"]), k + 1) for k, p in enumerate(peaks)]), **cols}


def run(params: dict, paths: Paths, cases: dict) -> None:
    """The statistics of every sea state of ``params['sea_states']``."""
    lm = linear_model(params, paths)
    strips = Strips.from_columns(io.read_table(paths.input("sections"), "sections"))
    keep = forebody_mask(strips.x_m, length_m=lm["length_m"],
                         forebody_from_x_over_l=params["slamming"]["forebody_from_x_over_l"])
    forebody = {"strip": strips.strip[keep], "x_m": strips.x_m[keep], "draught_m": strips.draught_m[keep]}
    model = spectral_model(lm, forebody["x_m"])
    out = {}
    for sea in params["sea_states"]:
        sid = sea["id"]
        rids = [realization_id(sid, k) for k in range(1, int(sea["realizations"]) + 1)]
        responses = [io.read_table(paths.input("sea_responses", r), "sea_responses") for r in rids]
        events = [io.read_table(paths.input("sea_slam_events", r), "sea_slam_events") for r in rids]
        peaks = [io.read_table(paths.input("sea_cycle_peaks", r), "sea_cycle_peaks") for r in rids]
        info = sea_state_table(sea, lm, model, params)
        stats = statistics_table(sea, lm, model, responses)
        rates = slam_rates_table(sea, lm, model, params, forebody, events)
        frac = case_values(info)["variance_fraction_in_band"]
        log.info("sea state %s: %d realizations of %.0f s; %.1f %% of the wave variance within the transfer functions' band",
                 sid, len(rids), sea["duration_s"], 100 * frac)
        for i, item in enumerate(stats["item"]):
            log.info("%s: sqrt(m0) %.4g, sample std %.4g (%+.2f %%, standard error %.2f %%) %s", item, math.sqrt(stats["m0"][i]),
                     stats["sim_std_linear"][i], 100 * (stats["sim_std_linear"][i] / math.sqrt(stats["m0"][i]) - 1),
                     100 * stats["sim_std_error"][i], stats["unit"][i])
        j = int(np.argmax(rates["slams_per_hour_ochi"]))
        log.info("bottom slams at x = %.2f m: %.1f per hour simulated (+- %.1f), %.1f per hour by Ochi", rates["x_m"][j],
                 rates["slams_per_hour_simulated"][j], rates["standard_error_per_hour"][j], rates["slams_per_hour_ochi"][j])
        out[sid] = {
            "sea_state": (info, paths.output("sea_state", sid)),
            "sea_statistics": (stats, paths.output("sea_statistics", sid)),
            "sea_slam_rates": (rates, paths.output("sea_slam_rates", sid)),
            "sea_peaks": (peaks_all(peaks), paths.output("sea_peaks", sid)),
        }
    for tables in out.values():  # every sea state computed before any table is written
        io.write_tables(tables)


if __name__ == "__main__":
    raise SystemExit(main("sea_statistics"))
