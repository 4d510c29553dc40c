"""Tests of the irregular-sea physics (twostep.seastate): spectra, encounter frequency, transfer-function
interpolation, spectral moments, realizations and their statistics, Ochi's slam rate.

References used below:
- DNV-RP-C205, its section on wave spectra: the Pierson-Moskowitz and JONSWAP spectra, the normalisation
  1 - 0.287 ln(gamma), and the fits of Tz/Tp and T1/Tp in gamma (quoted as printed there).
- The Pierson-Moskowitz moments in closed form: with x = omega/omega_p,
  m_n = (Hs^2/16) omega_p^n (5/4)^(n/4) Gamma(1 - n/4) (substitute u = (5/4) x^-4).
- Rice (1944/45): crossing rates of a Gaussian process; Cartwright & Longuet-Higgins (1956); the
  exact expected maximum of N independent Rayleigh variables, int_0^inf 1 - (1 - e^{-x^2/2})^N dx.
- Bendat & Piersol (2010): the random error 1/(2 sqrt(B T)) of an rms estimate of band-limited
  white noise.
- The strip theory of twostep.strip, solved at frequencies the table does not hold, as the
  reference of the interpolation.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import integrate, special

from twostep import GRAVITY_M_S2 as G
from twostep import io, seastate, strip, waves
from twostep.config import ship_speed

L = 175.0
#: The sea state of these tests: the one recommended as the default (peak wavelength = L).
HS, TP, GAMMA = 5.8, 10.6, 3.3


def spectrum(w, hs=HS, tp=TP, kind="jonswap", gamma=GAMMA):
    return seastate.wave_spectrum(w, hs_m=hs, tp_s=tp, kind=kind, gamma=gamma)


def quad_moment(f, n, wp):
    """int_0^inf omega^n f(omega) d omega by adaptive quadrature, split at the peak."""
    g = lambda w: w**n * float(f(np.array(w)))  # noqa: E731
    a = integrate.quad(g, 0.0, wp, epsabs=0, epsrel=1e-12, limit=400)[0]
    b = integrate.quad(g, wp, np.inf, epsabs=0, epsrel=1e-12, limit=400)[0]
    return a + b


# --------------------------------------------------------------------------- spectra
@pytest.mark.parametrize("kind,gamma", [("pierson_moskowitz", 3.3), ("jonswap", 1.0), ("jonswap", 2.0),
                                        ("jonswap", 3.3), ("jonswap", 7.0), ("jonswap", 10.0)])
def test_spectrum_holds_hs_squared_over_16(kind, gamma):
    for hs, tp in ((1.0, 6.0), (5.8, 10.6), (12.0, 16.0)):
        m0 = quad_moment(lambda w: spectrum(w, hs, tp, kind, gamma), 0, 2 * np.pi / tp)
        assert abs(m0 / (hs**2 / 16) - 1) < 1e-6


def test_jonswap_normalisation_against_quadrature_and_dnv():
    for gamma in (1.0, 1.5, 2.0, 3.3, 5.0, 7.0):
        f = lambda x: 5 * x**-5 * np.exp(-1.25 * x**-4) * gamma ** seastate._peak_enhancement_exponent(np.array(x))  # noqa: E731
        i = integrate.quad(f, 0.05, 1, epsrel=1e-13, limit=400)[0] + integrate.quad(f, 1, np.inf, epsrel=1e-13, limit=400)[0]
        assert abs(seastate.jonswap_normalisation(gamma) * i - 1) < 1e-10
        if gamma <= 5:  # DNV's approximation: within 0.25 % here (1.8 % at gamma 7)
            assert abs(seastate.jonswap_normalisation(gamma) / (1 - 0.287 * math.log(gamma)) - 1) < 0.005
    assert np.allclose(seastate.jonswap_normalisation([1.0, 3.3]), [1.0, seastate.jonswap_normalisation(3.3)])


@pytest.mark.parametrize("kind,gamma", [("pierson_moskowitz", 1.0), ("jonswap", 3.3), ("jonswap", 7.0)])
def test_spectrum_peaks_at_2pi_over_tp(kind, gamma):
    wp = 2 * np.pi / TP
    s = spectrum(np.array([wp * (1 - 1e-3), wp, wp * (1 + 1e-3)]), kind=kind, gamma=gamma)
    assert s[1] > s[0] and s[1] > s[2]
    w = np.linspace(0.2, 3.0, 280001)
    assert abs(w[np.argmax(spectrum(w, kind=kind, gamma=gamma))] - wp) <= 1e-5


def test_pierson_moskowitz_is_jonswap_with_gamma_1():
    w = np.linspace(0, 4, 1001)
    assert np.array_equal(spectrum(w, kind="pierson_moskowitz"), spectrum(w, kind="jonswap", gamma=1.0))
    assert spectrum(np.array([0.0]))[0] == 0.0


def test_pierson_moskowitz_moments_closed_form():
    wp = 2 * np.pi / TP
    m = [quad_moment(lambda w: spectrum(w, kind="pierson_moskowitz"), n, wp) for n in (0, 1, 2)]
    exact = [HS**2 / 16 * wp**n * 1.25 ** (n / 4) * special.gamma(1 - n / 4) for n in (0, 1, 2)]
    assert np.allclose(m, exact, rtol=1e-8)
    tz = float(seastate.zero_crossing_period(m[0], m[2]))
    assert abs(tz / TP - 0.710) < 5e-4  # DNV-RP-C205: Tz = 0.710 Tp for Pierson-Moskowitz
    assert abs(2 * np.pi * m[0] / m[1] / TP - 0.772) < 5e-4  # and T1 = 0.772 Tp


@pytest.mark.parametrize("gamma", [1.0, 2.0, 3.3, 5.0])
def test_jonswap_period_ratios_against_dnv_fits(gamma):
    """DNV-RP-C205's cubic fits of Tz/Tp and T1/Tp in gamma (1 <= gamma < 7); they reproduce the
    exact ratios within 0.2 % (their own residual, largest at gamma = 1), so 0.3 % is the bound."""
    wp = 2 * np.pi / TP
    m = [quad_moment(lambda w: spectrum(w, gamma=gamma), n, wp) for n in (0, 1, 2)]
    tz = 2 * np.pi * math.sqrt(m[0] / m[2]) / TP
    t1 = 2 * np.pi * m[0] / m[1] / TP
    tz_dnv = 0.6673 + 0.05037 * gamma - 0.006230 * gamma**2 + 0.0003341 * gamma**3
    t1_dnv = 0.7303 + 0.04936 * gamma - 0.006556 * gamma**2 + 0.0003610 * gamma**3
    assert abs(tz / tz_dnv - 1) < 0.003 and abs(t1 / t1_dnv - 1) < 0.003
    if gamma == 3.3:
        assert abs(tz - 0.777) < 5e-4


def test_spectrum_rejects_bad_arguments():
    w = np.linspace(0, 2, 5)
    for kwargs, text in (
        (dict(hs_m=-1.0, tp_s=10.0, kind="jonswap"), "hs_m = -1.0"),
        (dict(hs_m=5.0, tp_s=0.0, kind="jonswap"), "tp_s = 0.0"),
        (dict(hs_m=5.0, tp_s=10.0, kind="jonswap", gamma=0.5), "gamma = 0.5"),
        (dict(hs_m=5.0, tp_s=10.0, kind="bretschneider"), "kind = 'bretschneider'"),
        (dict(hs_m=float("nan"), tp_s=10.0, kind="jonswap"), "hs_m = nan"),
    ):
        with pytest.raises(ValueError, match=text):
            seastate.wave_spectrum(w, **kwargs)
    with pytest.raises(ValueError, match="omega_rad_s"):
        seastate.wave_spectrum([-1.0], hs_m=1.0, tp_s=10.0, kind="jonswap")


# --------------------------------------------------------------------------- encounter frequency
def test_encounter_frequency_matches_waves_and_inverts():
    U = 0.25 * math.sqrt(G * L)
    lam = np.linspace(0.2, 3.0, 29) * L
    w = waves.wave_frequency(lam)
    we = seastate.encounter_omega(w, U)
    assert np.allclose(we, waves.encounter_frequency(lam, U), rtol=1e-13)
    assert np.allclose(seastate.wave_omega(we, U), w, rtol=1e-13)
    assert np.allclose(seastate.wave_omega(we, 0.0), we)
    h = 1e-6
    fd = (seastate.encounter_omega(w + h, U) - seastate.encounter_omega(w - h, U)) / (2 * h)
    assert np.allclose(seastate.encounter_jacobian(w, U), fd, rtol=1e-8)


# --------------------------------------------------------------------------- the S175
@pytest.fixture(scope="module")
def s175(tmp_path_factory):
    """The default S175 through hull, hydro and transfer_functions; the strip model, its speed, the
    table and the strip theory at the midpoints (in omega) of the table's frequencies."""
    from conftest import Pipeline, s175_config

    from twostep.stages import transfer_functions as tf_stage

    p = Pipeline(tmp_path_factory.mktemp("seastate"), s175_config())
    p.hull().hydro().transfer_functions()
    hull = tf_stage.read_strip_hull(p.paths, length_m=L, water_density_kg_m3=p.cfg["ship"]["water_density_kg_m3"])
    U = ship_speed(p.cfg)
    tf = io.read_table(p.path("transfer_functions"), "transfer_functions")
    w_tab, _ = seastate.table_transfer(tf, "heave")
    w_mid = 0.5 * (w_tab[:-1] + w_tab[1:])
    mid = strip.solve(hull, 2 * np.pi * G / w_mid**2, speed_m_s=U)
    w_dense = np.linspace(w_tab[0], w_tab[-1], 1601)
    dense = strip.solve(hull, 2 * np.pi * G / w_dense**2, speed_m_s=U)
    return dict(hull=hull, U=U, tf=tf, w_tab=w_tab, mid=mid, dense=dense)


def s175_quantities(s175):
    """name -> (table TF (n_tab,), position for the rotation, strip solution -> TF)."""
    tf, hull = s175["tf"], s175["hull"]
    return {
        "heave": (seastate.table_transfer(tf, "heave")[1][0], hull.x_g_m, lambda s: s.heave),
        "pitch": (seastate.table_transfer(tf, "pitch")[1][0], hull.x_g_m, lambda s: s.pitch),
        "r_fp": (seastate.table_transfer(tf, "relative_motion", [L])[1][0], L, lambda s: s.relative_motion([L])[:, 0]),
        "vbm_ss5": (seastate.table_transfer(tf, "bending_moment", [0.5 * L])[1][0], 0.5 * L,
                    lambda s: s.sectional_loads([0.5 * L])[1][:, 0]),
    }


def test_table_transfer_reads_the_strip_solution(s175):
    sol = strip.solve(s175["hull"], 2 * np.pi * G / s175["w_tab"] ** 2, speed_m_s=s175["U"])
    for name, (h, _, of) in s175_quantities(s175).items():
        assert np.allclose(h, of(sol), rtol=1e-9, atol=1e-12 * np.max(np.abs(h))), name


def test_interpolated_transfer_functions_at_the_midpoints(s175):
    """The cubic interpolation of the default 60-wavelength grid against the strip theory at the
    midpoints: measured max ||H| error| / max |H|: heave 0.02 %, pitch 0.07 %, r_FP 0.37 %,
    VBM_SS5 0.63 % (the last two in the last interval, lambda/L 0.30-0.35). Bound: 1 %."""
    w_mid = s175["mid"].omega_rad_s
    for name, (h, x, of) in s175_quantities(s175).items():
        exact = of(s175["mid"])
        got = seastate.interpolate_transfer(s175["w_tab"], h, x, w_mid)
        assert np.max(np.abs(np.abs(got) - np.abs(exact))) / np.max(np.abs(exact)) < 0.01, name
        # the same without the wave's rotation taken out fails for the bow quantities (15 % at the FP)
        if name == "r_fp":
            plain = seastate.interpolate_transfer(s175["w_tab"], h, 0.0, w_mid)
            assert np.max(np.abs(plain - exact)) / np.max(np.abs(exact)) > 0.05


def test_interpolated_moments_against_the_strip_theory(s175):
    """m0, m2 of r_FP and VBM_SS5 from the interpolated table against the strip theory at 1601
    frequencies, same dense grid: measured within 0.1 % (m2 of r_FP at Hs 4 m, Tp 9 s). Bound 0.3 %."""
    w = s175["dense"].omega_rad_s
    we = s175["dense"].omega_e_rad_s
    for hs, tp in ((4.0, 9.0), (HS, TP), (8.0, 13.0)):
        s = spectrum(w, hs, tp)
        for name in ("r_fp", "vbm_ss5"):
            h, x, of = s175_quantities(s175)[name]
            got = seastate.spectral_moments(w, we, seastate.interpolate_transfer(s175["w_tab"], h, x, w), s, (0, 2))
            ref = seastate.spectral_moments(w, we, of(s175["dense"]), s, (0, 2))
            assert np.all(np.abs(got / ref - 1) < 0.003), (name, hs, tp, got / ref - 1)


def test_interpolation_is_exact_at_the_nodes_and_does_not_extrapolate(s175):
    h, x, _ = s175_quantities(s175)["r_fp"]
    w = s175["w_tab"]
    assert np.allclose(seastate.interpolate_transfer(w, h, x, w), h, rtol=1e-12, atol=1e-14)
    assert np.allclose(seastate.interpolate_transfer(w[::-1], h[::-1], x, w), h, rtol=1e-12, atol=1e-14)
    with pytest.raises(ValueError, match="outside the table's band"):
        seastate.interpolate_transfer(w, h, x, [w[-1] * 1.01])
    with pytest.raises(ValueError, match="appears twice"):
        seastate.interpolate_transfer(np.r_[w, w[3]], np.r_[h, h[3]], x, w)


def test_relative_motion_from_heave_and_pitch_is_the_strip_theorys(s175):
    sol = s175["mid"]
    x = np.array([0.6 * L, 0.9 * L, L])
    out = seastate.relative_motion_transfer(sol.heave, sol.pitch, x, x_g_m=s175["hull"].x_g_m,
                                            omega_rad_s=sol.omega_rad_s, speed_m_s=s175["U"])
    assert np.allclose(out["r"], sol.relative_motion(x).T, rtol=1e-12, atol=1e-14)
    assert np.allclose(out["substantial"], sol.relative_velocity(x).T, rtol=1e-12, atol=1e-14)
    assert np.allclose(out["rate"], 1j * sol.omega_e_rad_s * sol.relative_motion(x).T, rtol=1e-12, atol=1e-14)


# --------------------------------------------------------------------------- realizations
def test_spectral_moments_of_the_wave_do_not_depend_on_the_speed():
    w = np.linspace(0.05, 6.0, 20001)
    s = spectrum(w)
    for U in (0.0, 10.0):
        m = seastate.spectral_moments(w, seastate.encounter_omega(w, U), np.ones(w.size), s)
        assert abs(m[0] / (HS**2 / 16) - 1) < 1e-4
    m_e = seastate.spectral_moments(w, seastate.encounter_omega(w, 10.0), np.ones((1, w.size)), s, (2,))
    we, s_e = seastate.encounter_spectrum(w, np.ones(w.size), s, 10.0)
    assert m_e.shape == (1, 1) and abs(integrate.trapezoid(we**2 * s_e, we) / m_e[0, 0] - 1) < 1e-4


def test_synthesis_is_the_sum_of_its_components():
    grid = seastate.record_grid(600.0, 0.25, 0.3, 1.2, 8.0)
    c = seastate.wave_components(grid, spectrum, seed=7)
    h = np.vstack([np.ones(grid.omega.size), 0.3 * np.exp(1j * grid.omega)])
    rec = seastate.synthesize(h * c, grid)
    t = grid.time_s()
    direct = np.real((h * c) @ np.exp(1j * np.outer(grid.omega_e, t)))
    assert rec.shape == (2, grid.n_samples) and np.allclose(rec, direct, rtol=0, atol=1e-12 * np.abs(direct).max())
    assert np.array_equal(seastate.synthesize(c, grid), rec[0])
    assert np.array_equal(seastate.wave_components(grid, spectrum, seed=7), c)
    assert not np.allclose(seastate.wave_components(grid, spectrum, seed=8), c)
    assert np.allclose(grid.omega_e, seastate.encounter_omega(grid.omega, 8.0))
    assert np.allclose(np.diff(grid.omega_e), 2 * np.pi / (grid.n_fft * grid.time_step_s))


def table_moments(s175, name, hs=HS, tp=TP):
    """m0, m2 of a quantity on the table's own grid (trapezoid), and its encounter spectrum there."""
    w = s175["w_tab"]
    if name == "wave":
        h = np.ones(w.size)
    else:
        h = s175_quantities(s175)[name][0]
    s = spectrum(w, hs, tp)
    we, s_e = seastate.encounter_spectrum(w, h, s, s175["U"])
    return seastate.spectral_moments(w, we, h, s, (0, 2)), we, s_e


def realization(s175, names, duration_s, time_step_s, seed, hs=HS, tp=TP):
    w = s175["w_tab"]
    grid = seastate.record_grid(duration_s, time_step_s, w[0], w[-1], s175["U"])
    c = seastate.wave_components(grid, lambda om: spectrum(om, hs, tp), seed)
    rows = []
    for name in names:
        if name == "wave":
            rows.append(c)
        else:
            h, x, _ = s175_quantities(s175)[name]
            rows.append(seastate.interpolate_transfer(w, h, x, grid.omega) * c)
    return grid, seastate.synthesize(np.array(rows), grid)


NAMES = ("wave", "heave", "pitch", "r_fp", "vbm_ss5")


def test_realization_std_matches_the_spectral_moment(s175):
    """3 hours at 0.01 s: the sample std of every response against sqrt(m0) on the table's own grid
    (an independent integral), within 3 standard errors of std_sampling_error (1.4 % to 2.2 % here;
    measured deviations +0.9 % to +1.6 %, 0.6 to 1.0 standard errors).
    The heave record's spectrum ends abruptly at the band's low-frequency edge, where its
    transfer function is still large: the band is the record's, so is the integral."""
    grid, rec = realization(s175, NAMES, 3 * 3600.0, 0.01, seed=2024)
    assert grid.n_samples == 1_080_000
    for i, name in enumerate(NAMES):
        m, we, s_e = table_moments(s175, name)
        se = seastate.std_sampling_error(we, s_e, grid.duration_s)
        assert 0.005 < se < 0.05
        assert abs(rec[i].std() / math.sqrt(m[0]) - 1) < 3 * se, (name, rec[i].std() / math.sqrt(m[0]) - 1, se)


def test_realization_zero_crossing_period(s175):
    grid, rec = realization(s175, ("r_fp", "vbm_ss5"), 3 * 3600.0, 0.05, seed=11)
    for i, name in enumerate(("r_fp", "vbm_ss5")):
        m, _, _ = table_moments(s175, name)
        expected = grid.duration_s / float(seastate.zero_crossing_period(m[0], m[1]))
        n_up = np.count_nonzero((rec[i][:-1] < 0) & (rec[i][1:] >= 0))
        # zero up-crossings are more regular than Poisson events: 3 sqrt(N) bounds their scatter
        assert abs(n_up - expected) < 3 * math.sqrt(expected), (name, n_up, expected)


def test_the_encounter_jacobian_matters(s175):
    """The wave at the AP seen from the ship: the record's variance is the sea's in the band; amplitudes
    taken with S(omega) d omega_e instead (no Jacobian) would make it int S J d omega, 2.4 times
    larger (std 35 % off, 26 standard errors)."""
    grid, rec = realization(s175, ("wave",), 3 * 3600.0, 0.05, seed=5)
    m, we, s_e = table_moments(s175, "wave")
    se = seastate.std_sampling_error(we, s_e, grid.duration_s)
    w = s175["w_tab"]
    s = spectrum(w)
    wrong = integrate.trapezoid(s * seastate.encounter_jacobian(w, s175["U"]), w)
    assert abs(rec[0].std() / math.sqrt(m[0]) - 1) < 3 * se
    assert abs(rec[0].std() / math.sqrt(wrong) - 1) > 10 * se


def test_std_sampling_error_against_repeated_realizations():
    """The scatter of the sample std over 400 independent 20-minute records against the formula; its
    estimate from 400 samples has a relative error of 1/sqrt(2 x 399) = 3.5 %, the bound is 3 of them.
    Band-limited white noise: Bendat & Piersol's 1/(2 sqrt(B T))."""
    U, T = 6.0, 1200.0
    grid = seastate.record_grid(T, 0.5, 0.3, 1.3, U)
    we_d = np.linspace(grid.omega_e[0], grid.omega_e[-1], 4001)
    w_d = seastate.wave_omega(we_d, U)
    _, s_e = seastate.encounter_spectrum(w_d, np.ones(w_d.size), spectrum(w_d), U)
    predicted = seastate.std_sampling_error(we_d, s_e, grid.duration_s)
    m0 = integrate.trapezoid(s_e, we_d)
    stds = np.array([seastate.synthesize(seastate.wave_components(grid, spectrum, seed), grid).std()
                     for seed in range(400)])
    measured = stds.std(ddof=1) / math.sqrt(m0)
    assert abs(measured / predicted - 1) < 3 * 0.035, (measured, predicted)
    band = np.linspace(1.0, 2.0, 101)
    b_hz = 1.0 / (2 * np.pi)
    assert np.isclose(seastate.std_sampling_error(band, np.ones(band.size), 3600.0), 1 / (2 * math.sqrt(b_hz * 3600.0)))


def test_record_grid_rejects_bad_input():
    with pytest.raises(ValueError, match="Nyquist"):
        seastate.record_grid(600.0, 2.0, 0.3, 1.1, 10.0)
    with pytest.raises(ValueError, match="omega_min"):
        seastate.record_grid(600.0, 0.1, 1.1, 0.3, 10.0)
    with pytest.raises(ValueError, match="duration_s = -1"):
        seastate.record_grid(-1.0, 0.1, 0.3, 1.1, 10.0)
    with pytest.raises(ValueError, match="no FFT bin"):
        seastate.record_grid(10.0, 0.1, 0.50, 0.51, 0.0)
    grid = seastate.record_grid(600.0, 0.1, 0.3, 1.1, 10.0)
    with pytest.raises(ValueError, match="components"):
        seastate.synthesize(np.ones(3), grid)


# --------------------------------------------------------------------------- peaks
def gaussian_bump(w0, sigma):
    return lambda w: np.exp(-0.5 * ((np.asarray(w) - w0) / sigma) ** 2) / (math.sqrt(2 * np.pi) * sigma)


def test_narrow_band_cycle_maxima_are_rayleigh_and_the_test_has_power():
    """Cycle maxima of a 20-hour record, every ceil(tau*/Tz)-th cycle (peak_decorrelation_time: the
    maxima of neighbouring cycles share their wave group). Narrow (Gaussian spectrum, width 5 %
    of its centre): KS accepts the Rayleigh law of scale sqrt(m0) (20 seeds: every p > 0.05), and
    rejects a scale 10 % too large; a broad spectrum (flat over 0.3-3 rad/s, epsilon 0.6):
    rejected."""
    for name, s, band in (("narrow", gaussian_bump(1.0, 0.05), (0.7, 1.3)),
                          ("broad", lambda w: np.where((w >= 0.3) & (w <= 3.0), 1 / 2.7, 0.0), (0.3, 3.0))):
        grid = seastate.record_grid(20 * 3600.0, 0.2, band[0], band[1], 0.0)
        wd = np.linspace(band[0], band[1], 4001)
        m0, m2 = integrate.trapezoid(s(wd), wd), integrate.trapezoid(wd**2 * s(wd), wd)
        step = math.ceil(seastate.peak_decorrelation_time(wd, s(wd)) / seastate.zero_crossing_period(m0, m2))
        x = seastate.synthesize(seastate.wave_components(grid, s, seed=3), grid)
        peaks = seastate.cycle_peaks(x)
        hog, sag = peaks["linear_hog"][::step], -peaks["linear_sag"][::step]
        assert hog.size > 1000
        if name == "narrow":
            assert step >= 4
            assert seastate.rayleigh_fit(hog, m0).pvalue > 0.01
            assert seastate.rayleigh_fit(sag, m0).pvalue > 0.01
            assert seastate.rayleigh_fit(hog, 1.1**2 * m0).pvalue < 1e-3
        else:
            assert seastate.rayleigh_fit(hog, m0).pvalue < 1e-6


def test_rayleigh_expected_maximum_against_exact_order_statistics():
    """E[max of N independent Rayleigh(1)] exactly, int 1 - (1 - e^{-x^2/2})^N dx, against the asymptotic
    form: it is 1.9 % high at N = 10, 0.42 % at 1000, 0.16 % at 1e5 (error ~ 1/(ln N)^2)."""
    for n, bound in ((10, 0.02), (1000, 0.005), (100000, 0.002)):
        exact = integrate.quad(lambda x: 1 - (1 - math.exp(-x * x / 2)) ** n, 0, 50, limit=400,
                               points=[math.sqrt(2 * math.log(n))])[0]
        got = float(seastate.rayleigh_expected_maximum(4.0, 4.0 * (2 * np.pi) ** 2, n))  # Tz = 1 s, sqrt(m0) = 2
        assert 0 < got / (2 * exact) - 1 < bound
    with pytest.raises(ValueError, match="cycles"):
        seastate.rayleigh_expected_maximum(1.0, 1.0, 1.0)


def test_rayleigh_exceedance_and_plotting_positions():
    from scipy import stats

    x = np.linspace(0, 5, 11)
    assert np.allclose(seastate.rayleigh_exceedance(x, 2.0), stats.rayleigh.sf(x, scale=math.sqrt(2.0)))
    v, q = seastate.plotting_positions([3.0, 1.0, 2.0])
    assert np.array_equal(v, [1.0, 2.0, 3.0]) and np.allclose(q, [0.75, 0.5, 0.25])


def test_cycle_peaks_of_a_known_signal():
    t = np.arange(4000) * 0.01 + 0.003  # samples 3 ms after the zero up-crossings at 0, 10, 20, 30 s and the peaks
    x = np.sin(2 * np.pi * t / 10) * np.where(t < 20, 1.0, 2.0)  # the first cycle starts at sample 0: not whole
    total = x.copy()
    total[2600] += 5.0  # a whipping spike in the third cycle, on its sagging half
    p = seastate.cycle_peaks(x, total)
    assert np.array_equal(p["start"], [1000, 2000]) and np.array_equal(p["end"], [2000, 3000])
    assert np.allclose(p["linear_hog"], [1.0, 2.0], atol=1e-3) and np.array_equal(p["linear_hog_index"], [1250, 2250])
    assert np.allclose(p["linear_sag"], [-1.0, -2.0], atol=1e-3) and np.array_equal(p["linear_sag_index"], [1750, 2750])
    assert np.allclose(p["total_hog"], [x[1250], x[2600] + 5.0]) and np.array_equal(p["total_hog_index"], [1250, 2600])
    assert np.array_equal(p["total_sag"], p["linear_sag"]) and np.array_equal(p["total_sag_index"], [1750, 2750])
    empty = seastate.cycle_peaks(np.zeros(100), np.zeros(100))
    assert all(v.size == 0 for v in empty.values()) and "total_hog" in empty


# --------------------------------------------------------------------------- slams
def test_ochi_rate_limits():
    m0, m2 = 4.0, 9.0
    assert np.isclose(seastate.ochi_slam_rate(m0, m2, 0.0, 0.0), 1 / seastate.zero_crossing_period(m0, m2))
    assert np.isclose(seastate.ochi_slam_rate(m0, m2, 3.0, 0.0), seastate.crossing_rate(m0, m2, 3.0))
    # independence: the emergence rate times the probability that the rate exceeds v among the crossings
    assert np.isclose(seastate.ochi_slam_rate(m0, m2, 3.0, 2.0), seastate.crossing_rate(m0, m2, 3.0) * math.exp(-4 / 18))
    assert np.array_equal(seastate.ochi_slam_rate([0.0, 4.0], [0.0, 9.0], 1.0, 1.0) > 0, [False, True])
    with pytest.raises(ValueError, match="threshold_velocity_m_s"):
        seastate.ochi_slam_rate(m0, m2, 1.0, -1.0)


@pytest.fixture(scope="module")
def fp_slams(s175):
    """40 independent 3-hour records of the relative motion at the FP and its ship-frame rate, and
    the counts of down-crossings of (level, rate) pairs in each."""
    w = s175["w_tab"]
    h, x, _ = s175_quantities(s175)["r_fp"]
    grid = seastate.record_grid(3 * 3600.0, 0.05, w[0], w[-1], s175["U"])
    hr = seastate.interpolate_transfer(w, h, x, grid.omega)
    m, _, _ = table_moments(s175, "r_fp")
    s0, s2 = math.sqrt(m[0]), math.sqrt(m[1])
    levels = [(s0, 0.0), (2 * s0, s2), (9.44, 0.093 * math.sqrt(G * L)), (2.2 * s0, 0.5 * s2)]
    counts = np.zeros((40, len(levels)))
    for seed in range(40):
        c = seastate.wave_components(grid, spectrum, seed)
        r, rate = seastate.synthesize(np.stack([hr * c, 1j * grid.omega_e * hr * c]), grid)
        for j, (d, v) in enumerate(levels):
            counts[seed, j] = seastate.count_crossings(r, rate, d, v, grid.time_step_s).size
    return dict(m=m, levels=levels, counts=counts, duration=grid.duration_s)


def test_ochi_rate_matches_the_counted_slams(fp_slams):
    """Ochi's closed form against the down-crossings of level d with slope below -v counted in the
    records (independent computations of the same rate), for four (d, v) including the S175's FP
    keel depth and Ochi's threshold: within 3 Poisson errors of the total count over one 3-hour
    record and over the 40."""
    m, T = fp_slams["m"], fp_slams["duration"]
    for j, (d, v) in enumerate(fp_slams["levels"]):
        nu = float(seastate.ochi_slam_rate(m[0], m[1], d, v))
        assert nu * T > 50
        n = fp_slams["counts"][:, j]
        assert abs(n[0] / T - nu) < 3 * seastate.slam_rate_sampling_error(nu, T), (d, v)
        assert abs(n.mean() / T - nu) < 3 * seastate.slam_rate_sampling_error(nu, 40 * T), (d, v)


def test_slam_counts_are_nearly_poisson(fp_slams):
    """The variance over mean of the counts at the slam levels (d >= 2 sigma, v > 0) across the 40
    records: wave groups cluster the slams, so it lies above 1 (1.5 and 1.9 measured over 200 and
    300 records by benchmarks/seastate_choice.py and another seed set; 1.05-1.14 here); its
    estimate from 40 records has a relative error of 25 % or more, and the bounds are 0.9 and 3."""
    counts = fp_slams["counts"][:, 1:]
    dispersion = counts.var(axis=0, ddof=1) / counts.mean(axis=0)
    assert np.all((dispersion > 0.9) & (dispersion < 3.0)), dispersion


def test_vanishing_sea_state_gives_nothing(s175):
    grid, rec = realization(s175, ("wave", "r_fp", "vbm_ss5"), 3600.0, 0.05, seed=1, hs=0.0)
    assert np.all(rec == 0.0)
    assert seastate.count_crossings(rec[1], rec[1], 9.44, 3.85, grid.time_step_s).size == 0
    assert all(v.size == 0 for v in seastate.cycle_peaks(rec[2], rec[2]).values())
    m, we, s_e = table_moments(s175, "r_fp", hs=0.0)
    assert np.all(m == 0.0)
    assert seastate.ochi_slam_rate(m[0], m[1], 9.44, 3.85) == 0.0
    assert seastate.crossing_rate(m[0], m[1], 9.44) == 0.0
    assert seastate.rayleigh_expected_maximum(m[0], m[1], 3600.0) == 0.0
    assert np.isnan(seastate.zero_crossing_period(m[0], m[1]))
