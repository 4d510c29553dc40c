"""The default sea state of the S175 (issue #13): Ochi's bottom-slam rates at the forebody strips in
head-sea JONSWAP sea states, and what the transfer-function band does to the relative motion's
moments. From a finished default run (results/linear/transfer_functions.csv, results/hull/,
results/hydro/), read only. Run from the repository:

    .venv/bin/python benchmarks/seastate_choice.py [--hs 5.0] [--tp 10.5] [--gamma 3.3]

Prints (1) Ochi's slams per hour (twostep.seastate.ochi_slam_rate: keel emergence at the strip's
keel depth, re-entry faster than slamming.threshold_velocity_coefficient sqrt(g L)) at the most
slamming forebody strip and summed over the forebody, for Hs 3-8 m and Tp 8-14 s; (2) for the
sea state of --hs/--tp, the rate at every forebody strip; (3) the wave variance outside the
table's band of wave frequencies, and m0, m2 of the relative motion (m2: the variance of dr/dt in
the ship's frame) at the FP and at the most slamming strip with the band cut at higher wave
frequencies: the strip theory solved again beyond lambda/L = 0.3 as long as the hydro table's
encounter frequencies reach, and beyond that the short-wave limit of the relative motion, r = -zeta
(a ship that no longer moves), with Ochi's rate for each cut-off; (4) the midpoint check of the
cubic interpolation of the transfer functions at the table's grid.
"""

from __future__ import annotations

import argparse
import logging
import math
from pathlib import Path

import numpy as np

from twostep import GRAVITY_M_S2, io, seastate, strip
from twostep.config import load_config, ship_speed
from twostep.slamming import threshold_velocity
from twostep.stages import Paths
from twostep.stages import transfer_functions as tf_stage

REPO = Path(__file__).resolve().parents[1]
#: Points of the dense wave-frequency grid on which the moments are integrated (the trapezoid
#: error of the moments is below 1e-5 at this resolution over the table's band).
N_DENSE = 4000


def band_moments(w, we, h, s):
    return seastate.spectral_moments(w, we, h, s, orders=(0, 2))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--hs", type=float, default=5.0, help="Hs of the sea state of (2)-(3) [m]")
    ap.add_argument("--tp", type=float, default=10.5, help="Tp of the sea state of (2)-(3) [s]")
    ap.add_argument("--gamma", type=float, default=3.3, help="JONSWAP gamma [-]")
    args = ap.parse_args()
    logging.disable(logging.CRITICAL)

    cfg = load_config(REPO / "config.yaml")
    L = float(cfg["ship"]["length_m"])
    U = ship_speed(cfg)
    v_star = threshold_velocity(L, cfg["slamming"]["threshold_velocity_coefficient"])
    tf = io.read_table(REPO / "results/linear/transfer_functions.csv", "transfer_functions")
    sec = io.read_table(REPO / "results/hull/sections.csv", "sections")
    fore = np.asarray(sec["x_m"]) >= cfg["slamming"]["forebody_from_x_over_l"] * L
    x_fore = np.asarray(sec["x_m"])[fore]
    keel_depth = np.asarray(sec["draught_m"])[fore]  # T(x) = ship draught - keel height of the strip

    w_tab, h_r = seastate.table_transfer(tf, "relative_motion", x_fore)
    w_dense = np.linspace(w_tab[0], w_tab[-1], N_DENSE)
    we_dense = seastate.encounter_omega(w_dense, U)
    r_dense = seastate.interpolate_transfer(w_tab, h_r, x_fore, w_dense)

    print(f"S175 at U = {U:.3f} m/s, threshold v* = {v_star:.3f} m/s, {fore.sum()} forebody strips "
          f"x = {x_fore[0]:.1f} .. {x_fore[-1]:.1f} m, keel depth {keel_depth[0]:.2f} .. {keel_depth[-1]:.2f} m")
    print(f"table band: omega {w_tab[0]:.4f} .. {w_tab[-1]:.4f} rad/s (lambda/L 3.0 .. 0.3), "
          f"omega_e {seastate.encounter_omega(w_tab[0], U):.4f} .. {seastate.encounter_omega(w_tab[-1], U):.4f} rad/s")

    # (1) the scan
    hs_list = [3.0, 4.0, 5.0, 6.0, 7.0, 8.0]
    tp_list = [8.0, 9.0, 10.0, 10.5, 11.0, 12.0, 13.0, 14.0]
    print(f"\n(1) Ochi bottom slams per hour, JONSWAP gamma {args.gamma}, in the table's band: "
          "max over the forebody strips (its x/L) / sum over the strips")
    print("  Hs\\Tp " + "".join(f"{tp:>17.1f}" for tp in tp_list))
    for hs in hs_list:
        cells = []
        for tp in tp_list:
            s = seastate.wave_spectrum(w_dense, hs_m=hs, tp_s=tp, kind="jonswap", gamma=args.gamma)
            m = band_moments(w_dense, we_dense, r_dense, s)
            nu = 3600 * seastate.ochi_slam_rate(m[:, 0], m[:, 1], keel_depth, v_star)
            i = int(np.argmax(nu))
            cells.append(f"{nu[i]:6.1f} ({x_fore[i] / L:.2f})/{nu.sum():5.0f}")
        print(f"  {hs:4.1f}  " + "".join(f"{c:>17}" for c in cells))

    # (2) the chosen sea state along the bow
    hs, tp = args.hs, args.tp
    s = seastate.wave_spectrum(w_dense, hs_m=hs, tp_s=tp, kind="jonswap", gamma=args.gamma)
    m = band_moments(w_dense, we_dense, r_dense, s)
    nu = 3600 * seastate.ochi_slam_rate(m[:, 0], m[:, 1], keel_depth, v_star)
    emerge = 3600 * seastate.crossing_rate(m[:, 0], m[:, 1], keel_depth)
    tz = seastate.zero_crossing_period(m[:, 0], m[:, 1])
    print(f"\n(2) Hs {hs} m, Tp {tp} s, JONSWAP {args.gamma}: per forebody strip")
    print("    x_m   x/L  keel_depth_m  sigma_r_m  sigma_rdot_m_s  Tz_s  emergences/h  slams/h  slams/cycle")
    for j in range(x_fore.size):
        print(f"  {x_fore[j]:6.1f} {x_fore[j] / L:5.2f} {keel_depth[j]:12.2f} {math.sqrt(m[j, 0]):10.3f} "
              f"{math.sqrt(m[j, 1]):15.3f} {tz[j]:5.2f} {emerge[j]:13.1f} {nu[j]:8.2f} {nu[j] / 3600 * tz[j]:12.4f}")
    j_max = int(np.argmax(nu))

    # (3) the band
    wp = 2 * math.pi / tp
    m0_wave = hs**2 / 16

    def spec(w):
        return seastate.wave_spectrum(w, hs_m=hs, tp_s=tp, kind="jonswap", gamma=args.gamma)

    w_all = np.linspace(1e-3, 60 * wp, 400000)
    s_all = spec(w_all)
    below = np.trapezoid(np.where(w_all < w_tab[0], s_all, 0), w_all) / m0_wave
    above = np.trapezoid(np.where(w_all > w_tab[-1], s_all, 0), w_all) / m0_wave
    print(f"\n(3) wave variance outside the band: below omega {w_tab[0]:.3f}: {below:.2e}, above {w_tab[-1]:.3f} "
          f"rad/s (lambda < 0.3 L): {above:.4f} of Hs^2/16")

    paths = Paths(REPO)
    hull = tf_stage.read_strip_hull(paths, length_m=L, water_density_kg_m3=float(cfg["ship"]["water_density_kg_m3"]))
    we_hydro_max = float(np.max(io.read_table(REPO / "results/hydro/sectional_coefficients.csv",
                                              "sectional_coefficients")["omega_rad_s"]))
    w_hydro = float(seastate.wave_omega(we_hydro_max, U))
    x_probe = np.array([L, x_fore[j_max]])
    depth_probe = np.array([float(np.asarray(sec["draught_m"])[-1]), keel_depth[j_max]])
    w_ext = np.linspace(w_tab[0], w_hydro, 3000)
    sol = strip.solve(hull, 2 * math.pi * GRAVITY_M_S2 / w_ext**2, speed_m_s=U,
                      formulation=cfg["linear"]["formulation"], smith_correction=bool(cfg["linear"]["smith_correction"]))
    r_ext = sol.relative_motion(x_probe).T  # (2, n)
    print(f"    strip theory solved to omega {w_hydro:.3f} rad/s (omega_e {we_hydro_max} rad/s, the hydro table's "
          f"top; lambda/L {2 * math.pi * GRAVITY_M_S2 / w_hydro**2 / L:.3f}); |r| there: FP {abs(r_ext[0, -1]):.3f}, "
          f"x {x_probe[1]:.1f} m {abs(r_ext[1, -1]):.3f}; beyond it r = -zeta (|r| = 1)")
    print("    cut-off omega_c   lambda_c/L  m0(r_FP)/band  m2(r_FP)/band  m0(r_j)/band  m2(r_j)/band  "
          "slams/h at x_j   (j: the most slamming strip, x = %.1f m)" % x_probe[1])
    base = None
    for wc in [w_tab[-1], 1.25, w_hydro, 2.0, 2.5, 3.0, 4.0, 6.0]:
        w1 = w_ext[w_ext <= wc]
        parts = [band_moments(w1, seastate.encounter_omega(w1, U), r_ext[:, : w1.size], spec(w1))]
        if wc > w_hydro:
            w2 = np.linspace(w_hydro, wc, 20000)
            h2 = -np.exp(1j * (w2**2 / GRAVITY_M_S2)[None, :] * x_probe[:, None])
            parts.append(band_moments(w2, seastate.encounter_omega(w2, U), h2, spec(w2)))
        mm = sum(parts)
        if base is None:
            base = mm
        rate = 3600 * seastate.ochi_slam_rate(mm[1, 0], mm[1, 1], depth_probe[1], v_star)
        print(f"    {wc:14.3f} {2 * math.pi * GRAVITY_M_S2 / wc**2 / L:11.3f} {mm[0, 0] / base[0, 0]:14.4f} "
              f"{mm[0, 1] / base[0, 1]:14.4f} {mm[1, 0] / base[1, 0]:13.4f} {mm[1, 1] / base[1, 1]:13.4f} {rate:14.2f}")
    a_g = float(seastate.jonswap_normalisation(args.gamma))
    slope = (U / GRAVITY_M_S2) ** 2 * a_g * 5 / 16 * hs**2 * wp**4
    print(f"    omega^-5 tail with |r| = 1: d m2 / d ln(omega_c) -> (U/g)^2 A_gamma (5/16) Hs^2 omega_p^4 = {slope:.4f} m^2/s^2 "
          f"(band m2 at the FP {base[0, 1]:.4f} m^2/s^2)")

    # (4) interpolation at the grid's midpoints
    order = np.argsort(w_tab)
    w_mid = 0.5 * (w_tab[order][:-1] + w_tab[order][1:])
    sol_mid = strip.solve(hull, 2 * math.pi * GRAVITY_M_S2 / w_mid**2, speed_m_s=U,
                          formulation=cfg["linear"]["formulation"], smith_correction=bool(cfg["linear"]["smith_correction"]))
    _, h_fp = seastate.table_transfer(tf, "relative_motion", [L])
    _, h_m5 = seastate.table_transfer(tf, "bending_moment", [0.5 * L])
    for name, h, x, exact in (("r at FP", h_fp, L, sol_mid.relative_motion([L])[:, 0]),
                              ("VBM at SS5", h_m5, 0.5 * L, sol_mid.sectional_loads([0.5 * L])[1][:, 0])):
        got = seastate.interpolate_transfer(w_tab, h, x, w_mid)[0]
        err = np.abs(np.abs(got) - np.abs(exact)) / np.max(np.abs(exact))
        print(f"(4) {name}: cubic interpolation at the {w_mid.size} midpoints, max ||H| error| / max|H| = {err.max():.2e}")

    # (5) the scatter of the slam counts, and (6) the cost of a realization
    n_rec = 200
    grid = seastate.record_grid(3 * 3600.0, 0.05, w_tab[0], w_tab[-1], U)
    h_j = seastate.interpolate_transfer(w_tab, h_r[j_max], x_fore[j_max], grid.omega)
    counts = np.zeros(n_rec)
    for seed in range(n_rec):
        c = seastate.wave_components(grid, spec, seed)
        r, rate = seastate.synthesize(np.stack([h_j * c, 1j * grid.omega_e * h_j * c]), grid)
        counts[seed] = seastate.count_crossings(r, rate, keel_depth[j_max], v_star, grid.time_step_s).size
    expected = float(seastate.ochi_slam_rate(m[j_max, 0], m[j_max, 1], keel_depth[j_max], v_star)) * grid.duration_s
    print(f"(5) slams at x = {x_fore[j_max]:.1f} m in {n_rec} 3-hour records (dt 0.05 s): mean {counts.mean():.2f} "
          f"(Ochi {expected:.2f}, z of the mean {(counts.mean() - expected) / math.sqrt(expected / n_rec):+.2f}), "
          f"variance / mean {counts.var(ddof=1) / counts.mean():.3f} (+- {math.sqrt(2 / (n_rec - 1)):.3f})")

    import time

    grid = seastate.record_grid(3 * 3600.0, 0.01, w_tab[0], w_tab[-1], U)
    n_series = 60
    t0 = time.perf_counter()
    c = seastate.wave_components(grid, spec, 1)
    coeff = seastate.interpolate_transfer(w_tab, np.resize(h_r, (n_series, w_tab.size)),
                                          np.resize(x_fore, n_series), grid.omega) * c
    t1 = time.perf_counter()
    seastate.synthesize(coeff, grid)
    t2 = time.perf_counter()
    ref = time.perf_counter()
    for _ in range(n_series):
        np.sin(np.arange(grid.n_samples) * 0.1)
    t_ref = time.perf_counter() - ref
    print(f"(6) {n_series} series of 3 h at dt 0.01 s ({grid.n_samples} samples, {grid.bins.size} components): "
          f"components and interpolation {t1 - t0:.3f} s, synthesis {t2 - t1:.3f} s; reference loop (np.sin of "
          f"{grid.n_samples} samples, {n_series} times) {t_ref:.3f} s")


if __name__ == "__main__":
    main()
