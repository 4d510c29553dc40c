"""Time of step 2 (slamming, modal response, whipping moments) on a 3-hour irregular record of the S175.

Builds, from a finished run's tables (``--results``, default ``/work/main/results``), a realization
of the forebody relative motion r, relative velocity Dr/Dt and ship-frame rate dr/dt of every strip
with x >= ``slamming.forebody_from_x_over_l`` L in head seas at the run's speed: a JONSWAP spectrum
(Hs 6 m, Tp 11 s, gamma 3.3 by default) cut to the wave frequencies of the transfer-function table,
a few hundred components with random phases at encounter frequencies on the grid of the record's
FFT (so that one inverse FFT per strip makes the record; this is a benchmark's record, not the
spectral synthesis of the sea-state stages). The heave and pitch of each component are
interpolated in the wave frequency (real and imaginary parts) between the table's wavelengths and
combined as :class:`twostep.response.CaseResponse` does. The strips, contours and impact added
mass are read as ``twostep.stages.slamming`` reads them, the modes as ``twostep.stages.whipping``
does (rigid modes, ``whipping.n_elastic_modes`` for the moments, those up to
``whipping.acceleration_cutoff_hz`` for the accelerations).

Then it times, next to a fixed reference loop (``sum(i * i for i in range(10**7))``) run in the
same process:

* ``slamming``: :func:`twostep.slamming.slam_strips` on the record (forces and events, as columns);
* ``import scipy.signal``: what the filters of the modal integration cost a job to import, beyond
  numpy (a sea-state job imports scipy's FFT, interpolation and statistics anyway, which makes the
  difference smaller);
* ``whipping_moments``: :func:`twostep.whipping.whipping_moments` (modal accelerations, whipping
  moment and shear at SS2, SS5, SS7.5, accelerations at the AP and FP, from rest); with ``--full``
  also the regular-wave stage's chain :func:`twostep.whipping.whipping_response` on the
  (nt, n_strips) load, for comparison (about 1 GB more memory);

and prints the cpu seconds of each, the events of each kind, and with ``--memory`` the peak of the
arrays allocated by each part (tracemalloc, in a second pass). Run with an older twostep (the
``PYTHONPATH`` of its ``src``) it times what that version has (``whipping_response`` when there is
no ``whipping_moments``).

    .venv/bin/python benchmarks/bench_long_record.py [--hours 3] [--components 300] [--seed 1] [--full] [--memory]
"""

from __future__ import annotations

import argparse
import collections
import importlib
import inspect
import math
import time
import tracemalloc
from pathlib import Path

import numpy as np

from twostep import GRAVITY_M_S2, io, slamming, whipping
from twostep.config import load_config
from twostep.quantities import station_x_m
from twostep.response import case_response
from twostep.stages import Paths
from twostep.stages import slamming as slam_stage
from twostep.stages import whipping as whip_stage
from twostep.strips import Strips

#: JONSWAP peak-enhancement factor gamma and the spectral widths sigma below and above the peak
#: (the standard values of DNV-RP-C205, sec. 3.5.5).
GAMMA, SIGMA_A, SIGMA_B = 3.3, 0.07, 0.09


def jonswap(omega_rad_s, hs_m: float, tp_s: float, gamma: float = GAMMA) -> np.ndarray:
    """JONSWAP wave spectrum S(omega) [m^2 s/rad] (DNV-RP-C205 eq. 3.5.5, Pierson-Moskowitz times gamma^r)."""
    w = np.asarray(omega_rad_s, float)
    wp = 2 * np.pi / tp_s
    pm = 5.0 / 16.0 * hs_m**2 * wp**4 * w**-5.0 * np.exp(-1.25 * (w / wp) ** -4.0)
    sigma = np.where(w <= wp, SIGMA_A, SIGMA_B)
    return (1 - 0.287 * math.log(gamma)) * pm * gamma ** np.exp(-0.5 * ((w - wp) / (sigma * wp)) ** 2)


def forebody_record(results: Path, config: dict, *, hours: float, n_components: int, seed: int, hs_m: float, tp_s: float):
    """Time axis (nt,), forebody strips and centres (n,), and r, Dr/Dt, dr/dt (n, nt) of one realization."""
    length = float(config["ship"]["length_m"])
    speed = config["speed"]["froude_number"] * math.sqrt(GRAVITY_M_S2 * length)
    dt = float(config["linear"]["time_step_s"])
    tf = io.read_table(results / "linear/transfer_functions.csv", "transfer_functions")
    ratios = np.unique(tf["wavelength_over_length"])
    resp = [case_response(tf, wavelength_over_length=r, height_m=2.0, length_m=length, speed_m_s=speed) for r in ratios]
    resp.sort(key=lambda c: c.omega_rad_s)
    w_tab = np.array([c.omega_rad_s for c in resp])
    heave_tab, pitch_tab = np.array([c.heave for c in resp]), np.array([c.pitch for c in resp])
    x_g = resp[0].x_g_m

    nt = int(round(hours * 3600 / dt)) // 2 * 2
    t = np.arange(nt) * dt
    dwe = 2 * np.pi / (nt * dt)
    # components evenly spaced in wave frequency over the table's range, snapped to FFT bins of encounter frequency
    w_lin = np.linspace(w_tab[0], w_tab[-1], n_components)
    bins = np.unique(np.rint((w_lin + w_lin**2 * speed / GRAVITY_M_S2) / dwe).astype(int))
    we = bins * dwe
    w = (np.sqrt(1 + 4 * speed * we / GRAVITY_M_S2) - 1) * GRAVITY_M_S2 / (2 * speed)
    w = np.clip(w, w_tab[0], w_tab[-1])
    edges = np.concatenate([[w[0]], 0.5 * (w[1:] + w[:-1]), [w[-1]]])
    amp = np.sqrt(2 * jonswap(w, hs_m, tp_s) * np.diff(edges))
    phase = np.random.default_rng(seed).uniform(0, 2 * np.pi, w.size)
    k = w**2 / GRAVITY_M_S2
    heave = np.interp(w, w_tab, heave_tab.real) + 1j * np.interp(w, w_tab, heave_tab.imag)
    pitch = np.interp(w, w_tab, pitch_tab.real) + 1j * np.interp(w, w_tab, pitch_tab.imag)

    strips = Strips.from_columns(io.read_table(results / "hull/sections.csv", "sections"))
    fb = slam_stage.forebody_mask(strips.x_m, length_m=length, forebody_from_x_over_l=config["slamming"]["forebody_from_x_over_l"])
    ids, x = strips.strip[fb], strips.x_m[fb]
    s = heave[None, :] - (x[:, None] - x_g) * pitch[None, :]
    zeta = np.exp(1j * k[None, :] * x[:, None])
    c = amp * np.exp(1j * phase)
    out = []
    for q in (s - zeta, 1j * we * s + speed * pitch - 1j * w * zeta):
        spec = np.zeros((x.size, nt // 2 + 1), complex)
        spec[:, bins] = q * c * (nt / 2)
        out.append(np.fft.irfft(spec, n=nt, axis=1))
    r, v = out
    spec = np.zeros((x.size, nt // 2 + 1), complex)
    spec[:, bins] = 1j * we * (s - zeta) * c * (nt / 2)
    r_dot = np.fft.irfft(spec, n=nt, axis=1)
    return t, ids, x, r, v, r_dot, strips


def modal_model(results: Path, config: dict, strips: Strips) -> dict:
    """The wet modes on the strips as the whipping stage builds them (:func:`twostep.stages.whipping.modal_model`)."""
    return whip_stage.modal_model(config, Paths(results.parent))


def reference_loop() -> float:
    t0 = time.process_time()
    sum(i * i for i in range(10**7))
    return time.process_time() - t0


def timed(fn, memory: bool):
    """(result, cpu seconds, peak MB of the arrays allocated or None)."""
    if memory:
        tracemalloc.start()
    t0 = time.process_time()
    out = fn()
    dt = time.process_time() - t0
    peak = None
    if memory:
        peak = tracemalloc.get_traced_memory()[1] / 1e6
        tracemalloc.stop()
    return out, dt, peak


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--results", type=Path, default=Path("/work/main/results"))
    ap.add_argument("--config", type=Path, default=Path("/work/main/config.yaml"))
    ap.add_argument("--hours", type=float, default=3.0)
    ap.add_argument("--components", type=int, default=300)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--hs", type=float, default=6.0)
    ap.add_argument("--tp", type=float, default=11.0)
    ap.add_argument("--full", action="store_true", help="also time whipping_response on the full load matrix")
    ap.add_argument("--memory", action="store_true", help="peak memory of each part (tracemalloc, a second pass)")
    a = ap.parse_args()
    config = load_config(a.config)
    ship, opts = config["ship"], dict(config["slamming"])
    length, rho = float(ship["length_m"]), float(ship["water_density_kg_m3"])

    t0 = time.process_time()
    t, ids, x, r, v, r_dot, strips = forebody_record(a.results, config, hours=a.hours, n_components=a.components,
                                                     seed=a.seed, hs_m=a.hs, tp_s=a.tp)
    impact = io.read_table(a.results / "hydro/impact_added_mass.csv", "impact_added_mass")
    contours = io.read_table(a.results / "hull/contours.csv", "contours")
    secs = slam_stage.strip_sections(strips, impact, contours, ids, x, bottom_height_over_draught=opts["bottom_height_over_draught"],
                                     min_deadrise_deg=opts["min_deadrise_deg"], tolerance_m=1e-6 * length + 1e-6)
    mm = modal_model(a.results, config, strips)
    t_record = time.process_time() - t0
    i_fp = int(np.argmax(x))
    print(f"record: {t.size} samples ({t[-1] / 3600:.2f} h, dt {t[1] - t[0]:g} s), {len(secs)} forebody strips "
          f"(x {x.min():.1f} to {x.max():.1f} m); std of r at x = {x[i_fp]:.1f} m {r[i_fp].std():.3f} m, "
          f"draught {secs[i_fp].draught_m:.2f} m; built in {t_record:.2f} s")

    keys = ("threshold_velocity_coefficient", "bottom_model", "ochi_motter_k0", "momentum_slamming", "swell_up_factor")

    columns = "as_columns" in inspect.signature(slamming.slam_strips).parameters

    def slam():
        return slamming.slam_strips(t, r, v, secs, relative_rate_m_s=r_dot, length_m=length, water_density_kg_m3=rho,
                                    **{k: opts[k] for k in keys}, **({"as_columns": True} if columns else {}))

    cuts = np.array(list(station_x_m(length).values()))
    fb_index = strips.index(ids)

    def whip(f_fb):
        return whipping.whipping_moments(t, f_fb, fb_index, **mm["model"], x_cuts_m=cuts, inertia_modes=mm["vbm"],
                                         point_shapes=mm["phi_ends"], acceleration_modes=mm["acc"], initial_state="rest")

    def whip_full(f_fb):
        load = np.zeros((t.size, len(strips)))
        load[:, fb_index] = f_fb.T
        res = whipping.whipping_response(t, load, **mm["model"], x_cuts_m=cuts, initial_state="rest", inertia_modes=mm["vbm"])
        res["acc_ends"] = res["q_ddot"][:, mm["acc"]] @ mm["phi_ends"][mm["acc"]]
        return res

    ref0 = reference_loop()
    (f_bot, f_mom, events), t_slam, _ = timed(slam, False)
    f_fb = f_bot + f_mom
    del f_bot, f_mom
    parts = {"slamming": t_slam}
    _, parts["import scipy.signal"], _ = timed(lambda: importlib.import_module("scipy.signal"), False)
    if hasattr(whipping, "whipping_moments"):
        res, parts["whipping_moments"], _ = timed(lambda: whip(f_fb), False)
    if a.full or not hasattr(whipping, "whipping_moments"):
        res_full, parts["whipping_response"], _ = timed(lambda: whip_full(f_fb), False)
        if "whipping_moments" in parts:
            for key, ref_key in (("moment_nm", "moment_nm"), ("shear_n", "shear_n"), ("acceleration_m_s2", "acc_ends")):
                ref = res_full[ref_key]
                print(f"  {key}: whipping_moments against whipping_response, max difference "
                      f"{np.abs(res[key] - ref).max() / max(np.abs(ref).max(), 1e-300):.2e} of the largest")
        del res_full
    ref1 = reference_loop()
    kinds = collections.Counter(events["kind"] if columns else [e["kind"] for e in events])
    print(f"events: {dict(kinds)}")
    print(f"reference loop: {ref0:.2f} s before, {ref1:.2f} s after")
    for name, sec in parts.items():
        print(f"{name:>20}: {sec:6.2f} s cpu  ({sec / (0.5 * (ref0 + ref1)):.2f} reference loops)")
    if a.memory:
        peaks = {"slamming": timed(slam, True)[2]}
        if hasattr(whipping, "whipping_moments"):
            peaks["whipping_moments"] = timed(lambda: whip(f_fb), True)[2]
        if a.full or not hasattr(whipping, "whipping_moments"):
            peaks["whipping_response"] = timed(lambda: whip_full(f_fb), True)[2]
        for name, mb in peaks.items():
            print(f"{name:>20}: peak {mb:7.0f} MB of arrays allocated (tracemalloc; inputs of {r.nbytes * 3 / 1e6:.0f} MB not counted)")


if __name__ == "__main__":
    main()
