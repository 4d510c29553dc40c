"""Irregular head seas: wave spectra, response spectra and moments, realizations and their statistics.

Step 1 of the two-step method is linear, so in an irregular sea its every response is the sum of
its regular-wave responses (St. Denis & Pierson 1953). This module holds that
spectral and statistical physics as pure numpy functions; the sea-state stages read the transfer
functions, call these and write the tables.

Conventions (as :mod:`twostep.waves` and :mod:`twostep.response`)
------------------------------------------------------------------
Head seas, deep water. A wave component of frequency omega (wave number k = omega^2/g) is met at
the encounter frequency omega_e = omega + k U (:func:`encounter_omega`), one to one for U >= 0.
Transfer functions H(omega) are complex amplitudes per unit wave amplitude with the phase referred
to the wave crest at the AP: a wave component zeta(x, t) = Re[c e^{i(omega_e t + k x)}] gives the
response Re[H c e^{i omega_e t}]. An irregular sea is the sum over components j with complex wave
amplitudes c_j at the AP (:func:`wave_components`), and every linear response of one realization
is ``Re sum_j H(omega_j) c_j exp(i omega_e_j t)`` with the same c_j (:func:`synthesize`), so that
all responses of one realization see the same sea. The rate in the ship's frame of any response
(e.g. Ochi's dr/dt of the relative motion at a fixed point of the ship) has the transfer function
i omega_e H.

Spectra are one-sided: m0 = int_0^inf S(omega) d omega is the variance. A spectrum over the wave
frequency S(omega) [m^2 s/rad] and over the encounter frequency S_e(omega_e) hold the same variance
in the same band, S_e = S / (d omega_e / d omega) (:func:`encounter_jacobian`).

References
----------
.. [1] DNV, DNV-RP-C205 Environmental conditions and environmental loads, the section on wave
   spectra (Pierson-Moskowitz and JONSWAP, the Tz/Tp and T1/Tp relations).
.. [2] ITTC, 1978. Report of the Seakeeping Committee. Proc. 15th ITTC, The Hague (the ITTC
   two-parameter, Bretschneider, spectrum).
.. [3] Tucker, M.J., Challenor, P.G., Carter, D.J.T., 1984. Numerical simulation of a random sea:
   a common error and its effect upon wave group statistics. Applied Ocean Research 6(2), 118-122.
.. [4] Cartwright, D.E., Longuet-Higgins, M.S., 1956. The statistical distribution of the maxima
   of a random function. Proc. R. Soc. London A 237, 212-232.
.. [5] Ochi, M.K., 1964. Prediction of occurrence and severity of ship slamming at sea. Proc. 5th
   Symposium on Naval Hydrodynamics, ONR, Bergen, 545-596.
.. [6] Ochi, M.K., Motter, L.E., 1973. Prediction of slamming characteristics and hull responses
   for ship design. Trans. SNAME 81, 144-176.
.. [7] Rice, S.O., 1944/1945. Mathematical analysis of random noise. Bell System Technical
   Journal 23, 282-332 and 24, 46-156.
.. [8] Bendat, J.S., Piersol, A.G., 2010. Random Data: Analysis and Measurement Procedures, 4th
   ed. Wiley, ch. 8 (random error of mean-square estimates).
.. [9] St. Denis, M., Pierson, W.J., 1953. On the motions of ships in confused seas. Trans.
   SNAME 61, 280-357.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Mapping

import numpy as np
import scipy.fft
import scipy.integrate
import scipy.interpolate
import scipy.stats

from twostep import GRAVITY_M_S2


#: The wave spectra of :func:`wave_spectrum`.
SPECTRA = ("jonswap", "pierson_moskowitz")

#: JONSWAP peak width below and above the peak frequency [-] (Hasselmann et al. 1973; DNV-RP-C205).
JONSWAP_SIGMA_LOW = 0.07
JONSWAP_SIGMA_HIGH = 0.09

#: Half-widths, in units of the peak width sigma * omega_p, of the interval over which the JONSWAP
#: normalisation integrates the peak enhancement: at 12 sigma the enhancement gamma^exp(-72) - 1
#: is below 1e-30 of ln(gamma), so the interval holds the whole of it.
_JONSWAP_SPAN_SIGMAS = 12.0

#: Gauss-Legendre nodes on each side of the peak for the JONSWAP normalisation: the integrand
#: is a smooth bump spanning about 30 nodes at this resolution, integrated to rounding error
#: (1e-14 against adaptive quadrature; the tests require 1e-10).
_JONSWAP_NODES = 96

#: Euler-Mascheroni constant, the mean of the Gumbel distribution [-].
EULER_GAMMA = 0.5772156649015329

#: Horizon of :func:`peak_decorrelation_time` in mean zero-crossing periods: a spectrum narrower
#: than 1/200 of its frequency (a correlation longer than 200 cycles) is not a sea state's.
_DECORRELATION_HORIZON_TZ = 200.0

#: Number of series inverse-transformed in one call of :func:`synthesize`: bounds the memory of
#: the complex spectra (16 series of a 3-hour record at 0.01 s: 140 MB) while batching the FFTs.
SYNTHESIS_BATCH = 16


# --------------------------------------------------------------------------- checks
def _positive(name: str, value, *, allow_zero: bool = False) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} = {value!r}: expected a number") from None
    ok = np.isfinite(v) and (v >= 0 if allow_zero else v > 0)
    if not ok:
        raise ValueError(f"{name} = {value!r}: expected a finite value {'>= 0' if allow_zero else '> 0'}")
    return v


def _check(name: str, values, ok, expected: str) -> np.ndarray:
    """``values`` as a float array; ValueError naming ``name``, the first value failing ``ok`` and ``expected``."""
    v = np.asarray(values, dtype=float)
    bad = ~(np.isfinite(v) & ok(v))
    if np.any(bad):
        raise ValueError(f"{name} = {float(v[bad].ravel()[0])!r}: expected {expected}")
    return v


def _frequencies(name: str, omega) -> np.ndarray:
    w = np.asarray(omega, dtype=float)
    if np.any(~np.isfinite(w)) or np.any(w < 0):
        bad = float(w[~np.isfinite(w) | (w < 0)].ravel()[0])
        raise ValueError(f"{name}: value {bad!r}: expected finite frequencies >= 0 [rad/s]")
    return w


# --------------------------------------------------------------------------- wave spectra
def _pierson_moskowitz(w: np.ndarray, hs: float, wp: float) -> np.ndarray:
    out = np.zeros_like(w)
    pos = w > 0
    x = wp / w[pos]
    out[pos] = 5.0 / 16.0 * hs**2 / wp * x**5 * np.exp(-1.25 * x**4)
    return out


def _peak_enhancement_exponent(x: np.ndarray) -> np.ndarray:
    """exp(-(x - 1)^2 / (2 sigma^2)) with x = omega/omega_p and sigma 0.07 below, 0.09 above the peak."""
    sigma = np.where(x <= 1.0, JONSWAP_SIGMA_LOW, JONSWAP_SIGMA_HIGH)
    return np.exp(-0.5 * ((x - 1.0) / sigma) ** 2)


@lru_cache(maxsize=4)
def _gauss_legendre(n: int) -> tuple[np.ndarray, np.ndarray]:
    return np.polynomial.legendre.leggauss(n)


@lru_cache(maxsize=64)
def _jonswap_normalisation_scalar(gamma: float) -> float:
    return float(jonswap_normalisation(np.array([gamma]))[0])


def jonswap_normalisation(gamma) -> np.ndarray:
    """The factor A_gamma that makes the JONSWAP spectrum hold m0 = Hs^2/16 exactly [-].

    Parameters
    ----------
    gamma : array_like
        Peak enhancement factor(s), >= 1 [-].

    Returns
    -------
    ndarray
        A_gamma = 1 / I(gamma), with I the variance of the un-normalised spectrum S_PM gamma^r
        over that of S_PM (:func:`wave_spectrum`); 1 for gamma = 1.

    Notes
    -----
    With x = omega/omega_p the Pierson-Moskowitz part integrates analytically,
    5 int_0^inf x^-5 exp(-5/4 x^-4) dx = 1, so

    .. math:: I(\\gamma) = 1 + 5 \\int_0^\\infty x^{-5} e^{-\\frac54 x^{-4}}
              \\left(\\gamma^{r(x)} - 1\\right) dx,
              \\qquad r(x) = e^{-(x-1)^2 / (2\\sigma^2)}.

    The second integrand is a bump of width sigma about x = 1; it is integrated by
    Gauss-Legendre quadrature over x = 1 - 12 sigma_a .. 1 and 1 .. 1 + 12 sigma_b (split at the
    peak, where r has a jump in its second derivative), to rounding error. DNV-RP-C205's
    approximation 1 - 0.287 ln(gamma) agrees to within 1 % for gamma up to 7.
    """
    g = np.asarray(gamma, dtype=float)
    if np.any(~np.isfinite(g)) or np.any(g < 1):
        bad = float(g[~np.isfinite(g) | (g < 1)].ravel()[0])
        raise ValueError(f"gamma = {bad!r}: expected a finite peak enhancement factor >= 1")
    t, wt = _gauss_legendre(_JONSWAP_NODES)
    total = np.zeros(g.shape)
    lng = np.log(g)[..., None]
    for lo, hi in ((1.0 - _JONSWAP_SPAN_SIGMAS * JONSWAP_SIGMA_LOW, 1.0),
                   (1.0, 1.0 + _JONSWAP_SPAN_SIGMAS * JONSWAP_SIGMA_HIGH)):
        x = 0.5 * (hi - lo) * t + 0.5 * (hi + lo)
        f = 5.0 * x**-5 * np.exp(-1.25 * x**-4) * np.expm1(lng * _peak_enhancement_exponent(x))
        total = total + 0.5 * (hi - lo) * np.sum(wt * f, axis=-1)
    return 1.0 / (1.0 + total)


def wave_spectrum(omega_rad_s, *, hs_m: float, tp_s: float, kind: str, gamma: float = 3.3) -> np.ndarray:
    """One-sided wave spectrum S(omega) of a sea state [m^2 s/rad].

    Parameters
    ----------
    omega_rad_s : array_like
        Wave (absolute) frequencies, >= 0 [rad/s].
    hs_m : float
        Significant wave height Hs = 4 sqrt(m0), >= 0 (0: calm water, S = 0) [m].
    tp_s : float
        Peak period Tp = 2 pi / omega_p, > 0 [s].
    kind : {"jonswap", "pierson_moskowitz"}
        The spectrum (:data:`SPECTRA`).
    gamma : float
        JONSWAP peak enhancement factor, >= 1 (1 gives Pierson-Moskowitz); not used by
        ``pierson_moskowitz`` [-].

    Returns
    -------
    ndarray
        S(omega), shape of ``omega_rad_s``; S(0) = 0.

    Notes
    -----
    Pierson-Moskowitz in the two-parameter (Bretschneider, ITTC 1978) form of DNV-RP-C205,
    with omega_p = 2 pi / Tp:

    .. math:: S_{PM}(\\omega) = \\frac{5}{16} H_s^2 \\omega_p^4 \\omega^{-5}
              \\exp\\left[-\\frac54 \\left(\\frac{\\omega}{\\omega_p}\\right)^{-4}\\right],

    which holds m0 = Hs^2/16 exactly. JONSWAP (Hasselmann et al. 1973, DNV-RP-C205):

    .. math:: S_J(\\omega) = A_\\gamma S_{PM}(\\omega)\\,
              \\gamma^{\\exp[-(\\omega - \\omega_p)^2 / (2 \\sigma^2 \\omega_p^2)]},

    sigma = 0.07 for omega <= omega_p and 0.09 above, with A_gamma from
    :func:`jonswap_normalisation` (the exact factor, not DNV's 1 - 0.287 ln gamma), so that m0 =
    Hs^2/16 to rounding error for every gamma.

    References
    ----------
    .. [1] DNV, DNV-RP-C205 Environmental conditions and environmental loads (wave spectra).
    .. [2] Hasselmann, K. et al., 1973. Measurements of wind-wave growth and swell decay during
       the Joint North Sea Wave Project (JONSWAP). Dtsch. Hydrogr. Z. A8(12).
    .. [3] ITTC, 1978. Report of the Seakeeping Committee, 15th ITTC, The Hague.
    """
    hs = _positive("hs_m", hs_m, allow_zero=True)
    tp = _positive("tp_s", tp_s)
    if kind not in SPECTRA:
        raise ValueError(f"kind = {kind!r}: expected one of {', '.join(SPECTRA)}")
    w = _frequencies("omega_rad_s", omega_rad_s)
    wp = 2.0 * np.pi / tp
    s = _pierson_moskowitz(w, hs, wp)
    if kind == "jonswap":
        try:
            gm = float(gamma)
        except (TypeError, ValueError):
            raise ValueError(f"gamma = {gamma!r}: expected a number >= 1") from None
        if not (np.isfinite(gm) and gm >= 1):
            raise ValueError(f"gamma = {gamma!r}: expected a finite peak enhancement factor >= 1")
        a = _jonswap_normalisation_scalar(gm)
        s = a * s * gm ** _peak_enhancement_exponent(w / wp)
    return s


# --------------------------------------------------------------------------- encounter frequency
def encounter_omega(omega_rad_s, speed_m_s: float) -> np.ndarray:
    """Encounter frequency in head seas, deep water, omega_e = omega + omega^2 U / g [rad/s].

    The same as :func:`twostep.waves.encounter_frequency` (omega + k U, k = omega^2/g), written in
    the wave frequency.

    Parameters
    ----------
    omega_rad_s : array_like
        Wave frequencies, >= 0 [rad/s].
    speed_m_s : float
        Forward speed U, >= 0 [m/s].
    """
    w = _frequencies("omega_rad_s", omega_rad_s)
    u = _positive("speed_m_s", speed_m_s, allow_zero=True)
    return w + w**2 * u / GRAVITY_M_S2


def encounter_jacobian(omega_rad_s, speed_m_s: float) -> np.ndarray:
    """d omega_e / d omega = 1 + 2 omega U / g in head seas [-]: S_e(omega_e) = S(omega) / this.

    Parameters
    ----------
    omega_rad_s : array_like
        Wave frequencies, >= 0 [rad/s].
    speed_m_s : float
        Forward speed U, >= 0 [m/s].
    """
    w = _frequencies("omega_rad_s", omega_rad_s)
    u = _positive("speed_m_s", speed_m_s, allow_zero=True)
    return 1.0 + 2.0 * w * u / GRAVITY_M_S2


def wave_omega(omega_e_rad_s, speed_m_s: float) -> np.ndarray:
    """The wave frequency met at the encounter frequency omega_e in head seas [rad/s].

    The positive root of omega^2 U/g + omega - omega_e = 0, written
    omega = 2 omega_e / (1 + sqrt(1 + 4 U omega_e / g)) (no cancellation at small U).

    Parameters
    ----------
    omega_e_rad_s : array_like
        Encounter frequencies, >= 0 [rad/s].
    speed_m_s : float
        Forward speed U, >= 0 [m/s].
    """
    we = _frequencies("omega_e_rad_s", omega_e_rad_s)
    u = _positive("speed_m_s", speed_m_s, allow_zero=True)
    return 2.0 * we / (1.0 + np.sqrt(1.0 + 4.0 * u * we / GRAVITY_M_S2))


# --------------------------------------------------------------------------- transfer functions
def table_transfer(tf: Mapping, quantity: str, x_m=None) -> tuple[np.ndarray, np.ndarray]:
    """A quantity's transfer functions at every wavelength of the transfer-function table.

    Parameters
    ----------
    tf : mapping of str to array
        The columns of the ``transfer_functions`` table (``io.read_table``).
    quantity : str
        heave, pitch, relative_motion, vertical_acceleration, shear_force or bending_moment.
    x_m : array_like, optional
        Positions from the AP [m] (:func:`twostep.response.transfer_function`: tabulated ones
        exactly, others interpolated in x); ``None`` for heave and pitch (at the CG).

    Returns
    -------
    omega_rad_s : ndarray, shape (n_tab,)
        Wave frequencies of the table's wavelengths, increasing [rad/s].
    h : ndarray, shape (n_x, n_tab) complex
        Transfer functions per unit wave amplitude, phase referred to the wave crest at the AP, in
        the table's unit; n_x = 1 when ``x_m`` is None.
    """
    from twostep import response

    ratio = np.asarray(tf["wavelength_over_length"], float)
    omega = np.asarray(tf["omega_rad_s"], float)
    ratios, first = np.unique(ratio, return_index=True)
    w = omega[first]
    cols = []
    for r in ratios:
        v = response.transfer_function(tf, float(r), quantity, x_m)
        cols.append(np.atleast_1d(v))
    h = np.stack(cols, axis=-1)
    order = np.argsort(w)
    return w[order], h[:, order]


def interpolate_transfer(omega_tab, h_tab, x_ref_m, omega_new, *, method: str = "cubic") -> np.ndarray:
    """Complex transfer functions tabulated at wave frequencies, interpolated to other frequencies.

    Parameters
    ----------
    omega_tab : array_like, shape (n_tab,)
        Wave frequencies of the table, distinct, in any order (not uniform: those of the
        lambda/L grid) [rad/s].
    h_tab : array_like, shape (n_q, n_tab) or (n_tab,), complex
        Transfer functions per unit wave amplitude, phase referred to the wave crest at the AP.
    x_ref_m : float or array_like, shape (n_q,)
        Position of each quantity from the AP [m]: its own position (relative motion,
        acceleration, the cut of a moment), the CG for heave and pitch.
    omega_new : array_like, shape (n_new,)
        Frequencies to interpolate to, inside the table's range [rad/s].
    method : {"cubic", "linear"}
        ``cubic``: a not-a-knot cubic spline through the real and imaginary parts (the default);
        ``linear``: piecewise linear, for comparison.

    Returns
    -------
    ndarray, shape (n_q, n_new) or (n_new,), complex
        H(omega_new), same convention.

    Raises
    ------
    ValueError
        If a frequency lies outside the table's range, the table holds a frequency twice or fewer
        than 4 (cubic) or 2 (linear) frequencies, or the shapes disagree.

    Notes
    -----
    A quantity at x responds mainly to the wave there, zeta(x) = e^{i k x} per unit amplitude
    at the AP, whose phase turns by several radians between the short-wave points of a
    lambda/L grid (k x = 21 rad at the FP of a 175 m ship for lambda/L = 0.3). The rotation is
    taken out, the smooth remainder H e^{-i k x_ref} interpolated (real and imaginary parts) and
    the rotation put back with k = omega_new^2 / g.
    """
    w = np.asarray(omega_tab, dtype=float)
    h = np.asarray(h_tab)
    one = h.ndim == 1
    h = np.atleast_2d(h)
    if w.ndim != 1 or h.shape[-1] != w.size:
        raise ValueError(f"h_tab shape {np.shape(h_tab)} does not match omega_tab shape {np.shape(omega_tab)}")
    x = np.broadcast_to(np.asarray(x_ref_m, dtype=float), h.shape[:1])
    if method not in ("cubic", "linear"):
        raise ValueError(f"method = {method!r}: expected 'cubic' or 'linear'")
    need = 4 if method == "cubic" else 2
    if w.size < need:
        raise ValueError(f"omega_tab: {w.size} frequencies; the {method} interpolation needs at least {need}")
    order = np.argsort(w)
    w, h = w[order], h[:, order]
    if np.any(np.diff(w) <= 0):
        raise ValueError(f"omega_tab: frequency {float(w[1:][np.diff(w) <= 0][0])!r} rad/s appears twice")
    wn = np.asarray(omega_new, dtype=float)
    tol = 1e-12 * w[-1]
    out_of = (wn < w[0] - tol) | (wn > w[-1] + tol) | ~np.isfinite(wn)
    if np.any(out_of):
        raise ValueError(
            f"omega_new = {float(wn[out_of].ravel()[0])!r} rad/s lies outside the table's band "
            f"[{float(w[0])!r}, {float(w[-1])!r}] rad/s (no extrapolation)"
        )
    wn_c = np.clip(wn, w[0], w[-1])
    k_tab = w**2 / GRAVITY_M_S2
    smooth = h * np.exp(-1j * k_tab[None, :] * x[:, None])
    if method == "cubic":
        val = scipy.interpolate.CubicSpline(w, smooth, axis=-1)(wn_c)
    else:
        val = np.stack([np.interp(wn_c, w, s.real) + 1j * np.interp(wn_c, w, s.imag) for s in smooth])
    out = val * np.exp(1j * (wn_c**2 / GRAVITY_M_S2)[None, :] * x[:, None])
    return out[0] if one else out


def relative_motion_transfer(heave, pitch, x_m, *, x_g_m: float, omega_rad_s, speed_m_s: float) -> dict:
    """Relative motion of a section and its rates, from heave and pitch, per unit wave amplitude.

    The same arithmetic as :class:`twostep.strip.StripSolution`, at any frequencies (e.g. heave
    and pitch interpolated by :func:`interpolate_transfer`): the wave part e^{i k x} is exact
    instead of interpolated.

    Parameters
    ----------
    heave : array_like, shape (n,), complex
        Heave at the CG [m/m].
    pitch : array_like, shape (n,), complex
        Pitch, bow-down positive [rad/m].
    x_m : array_like, shape (n_x,)
        Section positions from the AP [m].
    x_g_m : float
        CG from the AP [m].
    omega_rad_s : array_like, shape (n,)
        Wave frequencies [rad/s].
    speed_m_s : float
        Forward speed U [m/s].

    Returns
    -------
    dict of ndarray, shape (n_x, n), complex
        ``r``: r = s - zeta [m/m]; ``rate``: dr/dt in the ship's frame, i omega_e r (Ochi's rate,
        the slam threshold's) [(m/s)/m]; ``substantial``: Dr/Dt = i omega_e s + U eta5 - i omega
        zeta (the rate the 2-D section sees, the impact forces') [(m/s)/m].
    """
    w = _frequencies("omega_rad_s", omega_rad_s)
    we = encounter_omega(w, speed_m_s)
    x = np.atleast_1d(np.asarray(x_m, dtype=float))[:, None]
    eta3 = np.asarray(heave)[None, :]
    eta5 = np.asarray(pitch)[None, :]
    s = eta3 - (x - float(x_g_m)) * eta5
    zeta = np.exp(1j * (w**2 / GRAVITY_M_S2)[None, :] * x)
    r = s - zeta
    return {
        "r": r,
        "rate": 1j * we[None, :] * r,
        "substantial": 1j * we[None, :] * s + float(speed_m_s) * eta5 - 1j * w[None, :] * zeta,
    }


# --------------------------------------------------------------------------- spectral moments
def spectral_moments(omega, omega_e, h, s_wave, orders=(0, 2, 4)) -> np.ndarray:
    """Spectral moments of linear responses over the encounter frequency.

    Parameters
    ----------
    omega : array_like, shape (n,)
        Wave frequencies, increasing (any spacing) [rad/s].
    omega_e : array_like, shape (n,)
        Encounter frequencies of ``omega`` [rad/s].
    h : array_like, shape (..., n), complex
        Transfer functions per unit wave amplitude [unit/m].
    s_wave : array_like, shape (n,)
        Wave spectrum S(omega) [m^2 s/rad].
    orders : sequence of int
        Moment orders n.

    Returns
    -------
    ndarray, shape (..., len(orders))
        m_n = int omega_e^n |H|^2 S(omega) d omega [unit^2 (rad/s)^n], by the trapezoid rule over
        the wave frequency.

    Notes
    -----
    In head seas omega -> omega_e is one to one, so the integral over the encounter spectrum
    S_e(omega_e) d omega_e equals the integral over the wave frequency with S(omega) d omega, and
    the Jacobian drops out. m0 is the variance of the response, m2 that of its rate in the
    ship's frame, m4 that of its second derivative.
    """
    w = np.asarray(omega, dtype=float)
    we = np.asarray(omega_e, dtype=float)
    s = np.asarray(s_wave, dtype=float)
    h = np.asarray(h)
    if w.ndim != 1 or we.shape != w.shape or s.shape != w.shape or h.shape[-1] != w.size:
        raise ValueError(
            f"spectral_moments: omega {w.shape}, omega_e {we.shape}, s_wave {s.shape} and the last axis "
            f"of h {h.shape} must have the same length"
        )
    if np.any(np.diff(w) <= 0):
        raise ValueError("spectral_moments: omega must be increasing")
    p = np.abs(h) ** 2 * s
    return np.stack([scipy.integrate.trapezoid(we**int(n) * p, w, axis=-1) for n in orders], axis=-1)


def encounter_spectrum(omega, h, s_wave, speed_m_s: float) -> tuple[np.ndarray, np.ndarray]:
    """Response spectrum over the encounter frequency, S_e(omega_e) = |H|^2 S(omega) / (d omega_e/d omega).

    Parameters
    ----------
    omega : array_like, shape (n,)
        Wave frequencies [rad/s].
    h : array_like, shape (..., n), complex
        Transfer functions per unit wave amplitude [unit/m]; 1 for the wave itself.
    s_wave : array_like, shape (n,)
        Wave spectrum S(omega) [m^2 s/rad].
    speed_m_s : float
        Forward speed U [m/s] (head seas).

    Returns
    -------
    omega_e : ndarray, shape (n,)
        Encounter frequencies [rad/s].
    s_e : ndarray, shape (..., n)
        S_e [unit^2 s/rad]: int S_e d omega_e = int |H|^2 S d omega.
    """
    w = _frequencies("omega", omega)
    s = np.asarray(s_wave, dtype=float)
    return encounter_omega(w, speed_m_s), np.abs(np.asarray(h)) ** 2 * s / encounter_jacobian(w, speed_m_s)


def zero_crossing_period(m0, m2) -> np.ndarray:
    """Mean zero up-crossing period Tz = 2 pi sqrt(m0/m2) (Rice 1944) [s]; NaN where m2 = 0.

    Parameters
    ----------
    m0, m2 : array_like
        Spectral moments of orders 0 and 2 over the encounter frequency.
    """
    m0 = np.asarray(m0, dtype=float)
    m2 = np.asarray(m2, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(m2 > 0, 2.0 * np.pi * np.sqrt(m0 / np.where(m2 > 0, m2, 1.0)), np.nan)


def significant_amplitude(m0) -> np.ndarray:
    """Significant amplitude 2 sqrt(m0): the mean of the highest third of the amplitudes of a
    narrow-band Gaussian process (half the significant height 4 sqrt(m0)) [unit]."""
    return 2.0 * np.sqrt(np.asarray(m0, dtype=float))


def rayleigh_expected_maximum(m0, m2, duration_s) -> np.ndarray:
    """Expected largest maximum of a narrow-band Gaussian response over a duration [unit].

    Parameters
    ----------
    m0, m2 : array_like
        Spectral moments of orders 0 and 2 over the encounter frequency.
    duration_s : float or array_like
        Duration T [s].

    Returns
    -------
    ndarray
        sqrt(m0) [sqrt(2 ln N) + gamma_E / sqrt(2 ln N)], N = T / Tz the number of zero
        up-crossing cycles (:func:`zero_crossing_period`), gamma_E = 0.5772 (Euler); 0 where
        m0 = 0.

    Raises
    ------
    ValueError
        If N <= 1 where m0 > 0 (the asymptotic form needs many cycles).

    Notes
    -----
    The maxima of the N cycles are independent Rayleigh variables of scale sqrt(m0) for a
    narrow-band process; for large N their largest is Gumbel-distributed with mode
    sqrt(2 m0 ln N) and mean mode + gamma_E sqrt(m0 / (2 ln N)): the narrow-band (epsilon -> 0)
    asymptotic expansion of Cartwright & Longuet-Higgins (1956) with N the number of zero
    up-crossings, as used in ship design (Ochi 1973). Against the exact mean of the largest of N
    Rayleigh variables it is high by 1.9 % at N = 10, 0.42 % at N = 1000 and 0.16 % at N = 1e5.

    References
    ----------
    .. [1] Cartwright, D.E., Longuet-Higgins, M.S., 1956. The statistical distribution of the
       maxima of a random function. Proc. R. Soc. London A 237, 212-232.
    .. [2] Ochi, M.K., 1973. On prediction of extreme values. J. Ship Research 17(1), 29-37.
    """
    m0 = np.asarray(m0, dtype=float)
    m2 = np.asarray(m2, dtype=float)
    t = _check("duration_s", duration_s, lambda a: a > 0, "a finite duration > 0 [s]")
    live = m0 > 0
    with np.errstate(divide="ignore", invalid="ignore"):
        n = t / zero_crossing_period(np.where(live, m0, 1.0), np.where(live, m2, 1.0))
    if np.any(live & ~(n > 1)):
        raise ValueError(
            f"rayleigh_expected_maximum: duration_s = {duration_s!r} holds N = T/Tz = "
            f"{float(np.min(np.where(live, n, np.inf)))!r} cycles; expected more than 1"
        )
    with np.errstate(divide="ignore", invalid="ignore"):
        a = np.sqrt(2.0 * np.log(np.where(live, n, np.e)))
        return np.where(live, np.sqrt(np.where(live, m0, 0.0)) * (a + EULER_GAMMA / a), 0.0)


# --------------------------------------------------------------------------- realizations
@dataclass(frozen=True)
class RecordGrid:
    """The components of a realization on the FFT grid of its record (:func:`record_grid`).

    Attributes
    ----------
    n_samples : int
        Samples of the record; the times are t = k dt, k = 0 .. n_samples - 1 [-].
    n_fft : int
        Length of the inverse FFT, >= n_samples; the record repeats after n_fft dt [-].
    time_step_s : float
        dt [s].
    speed_m_s : float
        Forward speed U [m/s].
    d_omega_e : float
        Spacing of the components in encounter frequency, 2 pi / (n_fft dt) [rad/s].
    bins : ndarray of int, shape (n_comp,)
        FFT bins j of the components, omega_e = j d_omega_e.
    omega_e : ndarray, shape (n_comp,)
        Encounter frequencies of the components [rad/s].
    omega : ndarray, shape (n_comp,)
        Their wave frequencies [rad/s].
    jacobian : ndarray, shape (n_comp,)
        d omega_e / d omega there [-].
    """

    n_samples: int
    n_fft: int
    time_step_s: float
    speed_m_s: float
    d_omega_e: float
    bins: np.ndarray
    omega_e: np.ndarray
    omega: np.ndarray
    jacobian: np.ndarray

    @property
    def duration_s(self) -> float:
        """Length of the record n_samples dt [s]."""
        return self.n_samples * self.time_step_s

    def time_s(self) -> np.ndarray:
        """The record's times k dt [s]."""
        return np.arange(self.n_samples) * self.time_step_s


def record_grid(duration_s: float, time_step_s: float, omega_min: float, omega_max: float, speed_m_s: float) -> RecordGrid:
    """The components of a record: every FFT bin whose wave frequency lies in a band.

    Parameters
    ----------
    duration_s : float
        Record length T [s]; the record has round(T/dt) samples.
    time_step_s : float
        Time step dt [s].
    omega_min, omega_max : float
        Band of wave frequencies with components (that of the transfer-function table), 0 <=
        omega_min < omega_max [rad/s].
    speed_m_s : float
        Forward speed U [m/s] (head seas).

    Returns
    -------
    RecordGrid

    Raises
    ------
    ValueError
        For a non-positive duration or time step, an empty band, a band reaching the Nyquist
        frequency pi/dt, or a band holding no bin.

    Notes
    -----
    The components lie at omega_e = j 2 pi / (n_fft dt), n_fft = the next fast FFT length >=
    n_samples, so the record does not repeat within its length and the sum over the components
    is one inverse real FFT per series (:func:`synthesize`). The wave frequencies follow from
    the encounter frequencies (:func:`wave_omega`); components are spaced uniformly in omega_e,
    not omega.
    """
    t = _positive("duration_s", duration_s)
    dt = _positive("time_step_s", time_step_s)
    lo = _positive("omega_min", omega_min, allow_zero=True)
    hi = _positive("omega_max", omega_max)
    if not lo < hi:
        raise ValueError(f"omega_min = {omega_min!r}, omega_max = {omega_max!r}: expected omega_min < omega_max")
    u = _positive("speed_m_s", speed_m_s, allow_zero=True)
    n = int(round(t / dt))
    if n < 2:
        raise ValueError(f"duration_s = {duration_s!r} with time_step_s = {time_step_s!r}: fewer than 2 samples")
    n_fft = scipy.fft.next_fast_len(n, real=True)
    dwe = 2.0 * np.pi / (n_fft * dt)
    we_lo, we_hi = (float(v) for v in encounter_omega(np.array([lo, hi]), u))
    nyquist = np.pi / dt
    if we_hi >= nyquist:
        raise ValueError(
            f"time_step_s = {time_step_s!r}: the band reaches the encounter frequency {we_hi!r} rad/s, "
            f"at or above the Nyquist frequency pi/dt = {nyquist!r} rad/s"
        )
    j_lo = max(1, int(np.ceil(we_lo / dwe * (1 - 1e-12))))
    j_hi = min(int(np.floor(we_hi / dwe * (1 + 1e-12))), (n_fft - 1) // 2)  # below the Nyquist bin
    bins = np.arange(j_lo, j_hi + 1)
    if bins.size == 0:
        raise ValueError(
            f"duration_s = {duration_s!r}: no FFT bin (spacing {dwe!r} rad/s) between the encounter "
            f"frequencies {we_lo!r} and {we_hi!r} rad/s; expected a longer record"
        )
    we = bins * dwe
    w = np.clip(wave_omega(we, u), lo, hi)
    return RecordGrid(n_samples=n, n_fft=n_fft, time_step_s=dt, speed_m_s=u, d_omega_e=dwe, bins=bins,
                      omega_e=we, omega=w, jacobian=encounter_jacobian(w, u))


def wave_components(grid: RecordGrid, spectrum, seed) -> np.ndarray:
    """Complex amplitudes c_j of the wave at the AP for one realization [m].

    Parameters
    ----------
    grid : RecordGrid
        The components (:func:`record_grid`).
    spectrum : callable or array_like, shape (n_comp,)
        The wave spectrum S(omega) [m^2 s/rad]: a function of the wave frequency [rad/s], or its
        values at ``grid.omega``.
    seed : int or numpy.random.SeedSequence
        Seed of ``numpy.random.default_rng``; the same seed gives the same realization.

    Returns
    -------
    ndarray, shape (n_comp,), complex
        c_j = sqrt(S(omega_j) / J_j * d omega_e) (a_j + i b_j), a_j and b_j independent standard
        normal, J_j = d omega_e/d omega. The wave at the AP is zeta(0, t) = Re sum_j c_j
        e^{i omega_e_j t}, a response with transfer function H is Re sum_j H(omega_j) c_j
        e^{i omega_e_j t}.

    Notes
    -----
    E|c_j|^2 / 2 = S_e(omega_e_j) d omega_e with the encounter spectrum S_e = S / J: the record
    has the variance of the sea in the band. The amplitude |c_j| is Rayleigh-distributed and the
    phase uniform (random amplitudes and phases, Tucker, Challenor & Carter 1984), so that the
    realization is a sample of the Gaussian process and its statistics (the sample variance,
    the wave groups, the slam counts) scatter as those of a measured record; deterministic
    amplitudes sqrt(2 S d omega) with random phases underestimate that scatter.

    References
    ----------
    .. [1] Tucker, M.J., Challenor, P.G., Carter, D.J.T., 1984. Numerical simulation of a random
       sea: a common error and its effect upon wave group statistics. Applied Ocean Research
       6(2), 118-122.
    """
    s = spectrum(grid.omega) if callable(spectrum) else np.asarray(spectrum, dtype=float)
    s = np.asarray(s, dtype=float)
    if s.shape != grid.omega.shape:
        raise ValueError(f"spectrum: {s.shape} values for {grid.omega.size} components")
    if np.any(~np.isfinite(s)) or np.any(s < 0):
        raise ValueError("spectrum: expected finite values >= 0 [m^2 s/rad]")
    rng = np.random.default_rng(seed)
    ab = rng.standard_normal((2, grid.omega.size))
    return np.sqrt(s / grid.jacobian * grid.d_omega_e) * (ab[0] + 1j * ab[1])


def synthesize(coefficients, grid: RecordGrid, n_samples: int | None = None, *, workers: int = 1) -> np.ndarray:
    """Real records Re sum_j C_j exp(i omega_e_j t) at t = k dt, by inverse real FFT.

    Parameters
    ----------
    coefficients : array_like, shape (n_q, n_comp) or (n_comp,), complex
        Complex amplitudes of the components: H(omega_j) c_j for a response, i omega_e_j H c_j
        for its rate in the ship's frame [unit].
    grid : RecordGrid
        The components (:func:`record_grid`).
    n_samples : int, optional
        Samples returned, at most ``grid.n_fft``; default ``grid.n_samples``.
    workers : int
        Threads of ``scipy.fft.irfft``.

    Returns
    -------
    ndarray, shape (n_q, n_samples) or (n_samples,)
        The records [unit].

    Notes
    -----
    With X_j = (n_fft / 2) C_j at the components' bins and 0 elsewhere, irfft gives
    x_k = (1/n_fft) [X_0 + 2 Re sum_{0<j<n_fft/2} X_j e^{2 pi i j k / n_fft}] = Re sum_j C_j
    e^{i omega_e_j k dt}, exactly (no bin at 0 or the Nyquist frequency). The series are
    transformed :data:`SYNTHESIS_BATCH` at a time.
    """
    c = np.asarray(coefficients)
    one = c.ndim == 1
    c = np.atleast_2d(c)
    if c.shape[-1] != grid.bins.size:
        raise ValueError(f"coefficients: {c.shape[-1]} components for a grid of {grid.bins.size}")
    n = grid.n_samples if n_samples is None else int(n_samples)
    if not 0 < n <= grid.n_fft:
        raise ValueError(f"n_samples = {n_samples!r}: expected 1 .. {grid.n_fft}")
    out = np.empty((c.shape[0], n))
    half = grid.n_fft // 2 + 1
    for i in range(0, c.shape[0], SYNTHESIS_BATCH):
        block = c[i:i + SYNTHESIS_BATCH]
        x = np.zeros((block.shape[0], half), dtype=complex)
        x[:, grid.bins] = block * (grid.n_fft / 2.0)
        out[i:i + block.shape[0]] = scipy.fft.irfft(x, n=grid.n_fft, axis=-1, workers=workers)[:, :n]
    return out[0] if one else out


# --------------------------------------------------------------------------- sampling errors
def std_sampling_error(omega_e, s_response_e, duration_s: float) -> float | np.ndarray:
    """Relative standard error of the sample standard deviation of a Gaussian record [-].

    Parameters
    ----------
    omega_e : array_like, shape (n,)
        Encounter frequencies, increasing [rad/s].
    s_response_e : array_like, shape (..., n)
        One-sided response spectrum over the encounter frequency S_e(omega_e) [unit^2 s/rad].
    duration_s : float
        Record length T (the total over independent realizations) [s].

    Returns
    -------
    float or ndarray, shape (...)
        std(sigma_hat) / sigma = (1/2) sqrt((2 pi / T) int S_e^2 d omega_e) / m0; NaN where m0 = 0.

    Notes
    -----
    The sample variance of a zero-mean stationary Gaussian record of length T much longer than
    its correlation time has Var[sigma_hat^2] = (2/T) int_{-inf}^{inf} R(tau)^2 d tau (Bendat &
    Piersol 2010, ch. 8). With R(tau) = int_0^inf S(omega) cos(omega tau) d omega for the one-sided
    S, Parseval gives int R^2 d tau = pi int_0^inf S^2 d omega, so
    Var[sigma_hat^2] = (2 pi / T) int S^2 d omega, and sigma_hat = sqrt(sigma_hat^2) has half its
    relative error. For band-limited white noise of bandwidth B [Hz] this is Bendat & Piersol's
    1/(2 sqrt(B T)). It is exact for the FFT realization of :func:`synthesize` over a whole
    period (the sample variance is then sum |C_j|^2 / 2, independent exponential terms).

    References
    ----------
    .. [1] Bendat, J.S., Piersol, A.G., 2010. Random Data: Analysis and Measurement Procedures,
       4th ed. Wiley, ch. 8.
    """
    we = np.asarray(omega_e, dtype=float)
    s = np.asarray(s_response_e, dtype=float)
    t = _positive("duration_s", duration_s)
    if we.ndim != 1 or s.shape[-1] != we.size:
        raise ValueError(f"std_sampling_error: omega_e {we.shape} and s_response_e {s.shape} disagree")
    m0 = scipy.integrate.trapezoid(s, we, axis=-1)
    s2 = scipy.integrate.trapezoid(s**2, we, axis=-1)
    with np.errstate(divide="ignore", invalid="ignore"):
        out = np.where(m0 > 0, 0.5 * np.sqrt(2.0 * np.pi / t * s2) / np.where(m0 > 0, m0, 1.0), np.nan)
    return float(out) if out.ndim == 0 else out


def slam_rate_sampling_error(rate_per_s, duration_s, dispersion: float = 1.0) -> np.ndarray:
    """Standard error of a rate of events counted in a record [1/s].

    Parameters
    ----------
    rate_per_s : array_like
        The expected (e.g. Ochi's) or the counted rate nu [1/s].
    duration_s : float or array_like
        Total record length T [s] (over all realizations).
    dispersion : float
        Variance over mean of the count, >= 0 [-]: 1 for Poisson counts (the default).

    Returns
    -------
    ndarray
        sqrt(dispersion nu / T): a Poisson count n = nu T has variance nu T. Times 3600 for a
        rate per hour.

    Notes
    -----
    Up-crossings of a high level by a Gaussian process tend to a Poisson process (Cramer &
    Leadbetter 1967, the Poisson limit of high-level crossings), so slam counts are nearly Poisson. Slams cluster in wave groups,
    which makes the scatter larger: over 200 three-hour realizations of the relative motion at
    the forward strip of the S175 (x = 172.8 m, Fn 0.25, JONSWAP Hs 5.8 m, Tp 10.6 s, 130 slams
    per record) the count of Ochi's slams had a variance 1.5 times its mean (seeds 0-199,
    ``benchmarks/seastate_choice.py``; 1.9 over seeds 1000-1299), a standard error 1.2 to 1.4
    times the Poisson one: pass ``dispersion`` of that order for a realistic error bar.

    References
    ----------
    .. [1] Cramer, H., Leadbetter, M.R., 1967. Stationary and Related Stochastic Processes.
       Wiley.
    """
    nu = _check("rate_per_s", rate_per_s, lambda a: a >= 0, "a finite rate >= 0 [1/s]")
    t = _check("duration_s", duration_s, lambda a: a > 0, "a finite duration > 0 [s]")
    k = _positive("dispersion", dispersion, allow_zero=True)
    return np.sqrt(k * nu / t)


def peak_decorrelation_time(omega_e, s_response_e, level: float = 0.05) -> float:
    """Lag beyond which the wave-group energy of a Gaussian process is nearly uncorrelated [s].

    Parameters
    ----------
    omega_e : array_like, shape (n,)
        Encounter frequencies, increasing [rad/s].
    s_response_e : array_like, shape (n,)
        One-sided spectrum over the encounter frequency [unit^2 s/rad].
    level : float
        Correlation below which two peaks count as independent, 0 < level < 1 [-].

    Returns
    -------
    float
        The smallest lag tau* such that |rho(tau)|^2 < level for all tau >= tau* up to the
        horizon (:data:`_DECORRELATION_HORIZON_TZ` Tz), with rho(tau) = int S e^{i omega tau}
        d omega / m0 for the spectrum linear between its points (integrated on a uniform grid of
        spacing at most pi / horizon, so that the discrete integral does not repeat itself
        within the horizon).

    Raises
    ------
    ValueError
        If the correlation does not fall below ``level`` within the horizon.

    Notes
    -----
    The squared envelope of a Gaussian process has the correlation |rho(tau)|^2 (Rice 1945),
    and successive cycle maxima of a narrow-band record share their wave group: they are far
    from independent, so a goodness-of-fit test on every cycle maximum overstates its
    significance (for a Gaussian spectrum of relative width 3 %, the KS test on every cycle
    maximum of a 3-hour record gave p < 0.05 against the true Rayleigh law in two of three
    records). Peaks taken every ceil(tau* / Tz) cycles are nearly
    independent; with ``level`` = 0.05 the KS p-values of a narrow-band record are those of
    independent samples (``tests/test_seastate.py``).

    References
    ----------
    .. [1] Rice, S.O., 1945. Mathematical analysis of random noise. Bell System Technical
       Journal 24, 46-156 (the envelope of a Gaussian process).
    """
    we = np.asarray(omega_e, dtype=float)
    s = np.asarray(s_response_e, dtype=float)
    if we.ndim != 1 or s.shape != we.shape or we.size < 2 or np.any(np.diff(we) <= 0):
        raise ValueError(f"peak_decorrelation_time: omega_e {we.shape} increasing and s_response_e {s.shape} of the same length")
    if not 0 < level < 1:
        raise ValueError(f"level = {level!r}: expected 0 < level < 1")
    m0 = scipy.integrate.trapezoid(s, we)
    m2 = scipy.integrate.trapezoid(s * we**2, we)
    if not (m0 > 0 and m2 > 0):
        raise ValueError("peak_decorrelation_time: the spectrum holds no variance")
    tz = 2 * np.pi * np.sqrt(m0 / m2)
    horizon = _DECORRELATION_HORIZON_TZ * tz
    # the spectrum, linear between its points, on a uniform grid fine enough for the horizon
    n = max(2001, int(np.ceil((we[-1] - we[0]) * horizon / np.pi)) + 1)
    grid = np.linspace(we[0], we[-1], n)
    s = np.interp(grid, we, s)
    we = grid
    tau = np.arange(0.0, horizon, tz / 8)
    rho2 = np.empty(tau.size)
    for i in range(0, tau.size, 256):
        t = tau[i:i + 256, None]
        rho2[i:i + 256] = np.abs(scipy.integrate.trapezoid(s[None, :] * np.exp(1j * t * we[None, :]), we, axis=-1) / m0) ** 2
    above = np.flatnonzero(rho2 >= level)
    if above[-1] == tau.size - 1:
        raise ValueError(
            f"peak_decorrelation_time: |rho|^2 still {rho2[-1]:.3g} >= level {level} at the horizon {horizon:.4g} s"
        )
    return float(tau[above[-1] + 1])


# --------------------------------------------------------------------------- crossings, slams
def crossing_rate(m0, m2, level) -> np.ndarray:
    """Mean rate of up-crossings of a level by a zero-mean Gaussian process (Rice 1944) [1/s].

    Parameters
    ----------
    m0 : array_like
        Variance of the process [unit^2].
    m2 : array_like
        Variance of its time derivative [(unit/s)^2].
    level : array_like
        The level [unit].

    Returns
    -------
    ndarray
        (1 / 2 pi) sqrt(m2 / m0) exp(-level^2 / (2 m0)); the down-crossings are as many. 0 where
        m0 = 0 (a process that does not move crosses no level; the zero level is not counted).
        For the relative motion r at a strip and level its keel depth T(x), the rate of keel
        emergences.
    """
    return ochi_slam_rate(m0, m2, level, 0.0)


def ochi_slam_rate(m0_r, m2_rdot, draught_m, threshold_velocity_m_s) -> np.ndarray:
    """Ochi's expected number of bottom slams per second at a section [1/s].

    Parameters
    ----------
    m0_r : array_like
        Variance of the relative motion r at the section (m0 of its spectrum) [m^2].
    m2_rdot : array_like
        Variance of its rate dr/dt in the ship's frame (m2 of the spectrum of r over the
        encounter frequency) [m^2/s^2].
    draught_m : array_like
        Depth of the section's keel below the still water T(x) [m].
    threshold_velocity_m_s : array_like
        Ochi's threshold re-entry velocity v* (:func:`twostep.slamming.threshold_velocity`)
        [m/s], >= 0.

    Returns
    -------
    ndarray
        nu = (1 / 2 pi) sqrt(m2 / m0) exp(-T^2 / (2 m0) - v*^2 / (2 m2)); 0 where m0 = 0.

    Notes
    -----
    A bottom slam is a re-entry of the emerged keel, r crossing T(x) downwards, with the
    immersion rate -dr/dt above v*. By Rice's formula the rate of such crossings is
    int_{v*}^inf v p(r = T, dr/dt = -v) dv. For a stationary process r and dr/dt are
    uncorrelated at the same instant; linear (Gaussian) r makes them independent, and the
    integral factorises into the density of r at T times int_{v*}^inf v p(v) dv, which gives
    the expression above (Ochi 1964; Ochi & Motter 1973, where it is written as the expected
    number of slams in the encounter period times the probability of emergence and
    threshold velocity, exp(-T^2/(2 m0) - v*^2/(2 m2))).

    References
    ----------
    .. [1] Ochi, M.K., 1964. Prediction of occurrence and severity of ship slamming at sea.
       Proc. 5th Symposium on Naval Hydrodynamics, ONR, Bergen, 545-596.
    .. [2] Ochi, M.K., Motter, L.E., 1973. Prediction of slamming characteristics and hull
       responses for ship design. Trans. SNAME 81, 144-176.
    .. [3] Rice, S.O., 1945. Mathematical analysis of random noise. Bell System Technical
       Journal 24, 46-156 (the expected number of crossings of a level).
    """
    nonneg = lambda a: a >= 0  # noqa: E731
    m0 = _check("m0_r", m0_r, nonneg, "a finite variance >= 0 [m^2]")
    m2 = _check("m2_rdot", m2_rdot, nonneg, "a finite variance >= 0 [m^2/s^2]")
    d = _check("draught_m", draught_m, lambda a: a == a, "a finite depth [m]")
    v = _check("threshold_velocity_m_s", threshold_velocity_m_s, nonneg, "a finite velocity >= 0 [m/s]")
    live = (m0 > 0) & (m2 > 0)
    m0s = np.where(live, m0, 1.0)
    m2s = np.where(live, m2, 1.0)
    rate = np.sqrt(m2s / m0s) / (2.0 * np.pi) * np.exp(-0.5 * d**2 / m0s - 0.5 * v**2 / m2s)
    return np.where(live, rate, 0.0)


def count_crossings(x, rate, level, threshold, time_step_s: float) -> np.ndarray:
    """Sample times of the down-crossings of a level by a record whose slope is below -threshold.

    Parameters
    ----------
    x : array_like, shape (n,)
        The record, e.g. the relative motion r [unit].
    rate : array_like, shape (n,)
        Its time derivative at the same samples, e.g. dr/dt in the ship's frame [unit/s].
    level : float
        The level, e.g. the keel depth T(x) [unit].
    threshold : float
        The slope -dx/dt must exceed at the crossing, e.g. Ochi's v* [unit/s].
    time_step_s : float
        dt [s].

    Returns
    -------
    ndarray
        Times [s] of the crossings (x[k] >= level > x[k+1], the crossing time and the rate
        interpolated linearly between the samples) with -rate > threshold: the bottom slams of
        :func:`ochi_slam_rate` for x = r. Its length over the duration is the counted rate.
    """
    x = np.asarray(x, dtype=float)
    v = np.asarray(rate, dtype=float)
    dt = _positive("time_step_s", time_step_s)
    k = np.flatnonzero((x[:-1] >= level) & (x[1:] < level))
    f = (x[k] - level) / (x[k] - x[k + 1])
    slope = v[k] + f * (v[k + 1] - v[k])
    keep = -slope > threshold
    return (k[keep] + f[keep]) * dt


# --------------------------------------------------------------------------- cycles and peaks
def cycle_peaks(linear, total=None) -> dict[str, np.ndarray]:
    """Hogging and sagging peaks of every wave cycle of a record, and of a second record over the same cycles.

    Parameters
    ----------
    linear : array_like, shape (n,)
        A zero-mean wave-frequency record, e.g. the linear vertical bending moment (hogging +).
    total : array_like, shape (n,), optional
        A second record on the same samples, e.g. the two-step (linear + whipping) moment.

    Returns
    -------
    dict of ndarray, one value per whole cycle
        ``start``, ``end``: sample indices of the cycle, [start, end) (end is the next cycle's
        start); ``linear_hog``, ``linear_hog_index``: maximum of ``linear`` over the cycle and its
        (first) sample index; ``linear_sag``, ``linear_sag_index``: its minimum; with ``total``,
        ``total_hog``, ``total_hog_index``, ``total_sag``, ``total_sag_index`` likewise over the
        same samples. Empty arrays if the record has fewer than two zero up-crossings.

    Notes
    -----
    A cycle runs from a zero up-crossing of ``linear`` (the first sample >= 0 after a sample
    < 0) to the next; the part before the first and after the last up-crossing is not a whole
    cycle and is left out. Each cycle holds one hogging crest and one sagging trough of the
    wave-frequency moment; the whipping factor of the cycle is total_hog / linear_hog (and
    total_sag / linear_sag), the reading of the two-step total on the wave cycle that carries it,
    as model tests and full-scale measurements of whipping are commonly read (e.g. Storhaug
    2007). For a narrow-band Gaussian record the cycle maxima are Rayleigh
    distributed with scale sqrt(m0) (:func:`rayleigh_exceedance`).

    References
    ----------
    .. [1] Storhaug, G., 2007. Experimental investigation of wave induced vibrations and their
       effect on the fatigue loading of ships. PhD thesis, NTNU, Trondheim.
    .. [2] Longuet-Higgins, M.S., 1952. On the statistical distribution of the heights of sea
       waves. J. Marine Research 11(3), 245-266.
    """
    x = np.asarray(linear, dtype=float)
    if x.ndim != 1:
        raise ValueError(f"linear: shape {x.shape}; expected one record (n,)")
    series = {"linear": x}
    if total is not None:
        y = np.asarray(total, dtype=float)
        if y.shape != x.shape:
            raise ValueError(f"total: shape {y.shape}; expected that of linear {x.shape}")
        series["total"] = y
    up = np.flatnonzero((x[:-1] < 0) & (x[1:] >= 0)) + 1
    out: dict[str, np.ndarray] = {}
    if up.size < 2:
        empty_i, empty_f = np.zeros(0, dtype=int), np.zeros(0)
        out.update(start=empty_i, end=empty_i.copy())
        for name in series:
            out.update({f"{name}_hog": empty_f, f"{name}_hog_index": empty_i.copy(),
                        f"{name}_sag": empty_f.copy(), f"{name}_sag_index": empty_i.copy()})
        return out
    start, end = up[:-1], up[1:]
    seg_id = np.repeat(np.arange(start.size), end - start)
    offsets = start - up[0]
    out.update(start=start, end=end)
    for name, rec in series.items():
        seg = rec[up[0]:up[-1]]
        for peak, reduce in (("hog", np.maximum), ("sag", np.minimum)):
            value = reduce.reduceat(seg, offsets)
            hit = np.flatnonzero(seg == value[seg_id])
            first = hit[np.unique(seg_id[hit], return_index=True)[1]]
            out[f"{name}_{peak}"] = value
            out[f"{name}_{peak}_index"] = first + up[0]
    return out


def rayleigh_exceedance(x, m0) -> np.ndarray:
    """Probability that a cycle maximum of a narrow-band Gaussian process exceeds x [-].

    exp(-x^2 / (2 m0)) for x >= 0, 1 below: the Rayleigh distribution of scale sqrt(m0)
    (Longuet-Higgins 1952).

    Parameters
    ----------
    x : array_like
        Peak values [unit].
    m0 : float
        Variance of the process [unit^2], > 0.
    """
    m0 = _positive("m0", m0)
    x = np.asarray(x, dtype=float)
    return np.where(x > 0, np.exp(-0.5 * np.maximum(x, 0.0) ** 2 / m0), 1.0)


def rayleigh_fit(peaks, m0):
    """Kolmogorov-Smirnov test of peaks against the Rayleigh distribution of scale sqrt(m0).

    Parameters
    ----------
    peaks : array_like, shape (n,)
        Cycle maxima (or minus the cycle minima) of a zero-mean record [unit].
    m0 : float
        Variance of the record's spectrum [unit^2], > 0: the scale comes from the spectrum, not
        from the peaks, so the test's p-value is the exact one of the one-sample KS test.

    Returns
    -------
    scipy.stats KstestResult
        ``statistic`` (the largest distance between the empirical and Rayleigh distribution
        functions) and ``pvalue``; a small p-value (say < 0.01) rejects the Rayleigh law.

    References
    ----------
    .. [1] Massey, F.J., 1951. The Kolmogorov-Smirnov test for goodness of fit. J. American
       Statistical Association 46(253), 68-78.
    """
    m0 = _positive("m0", m0)
    p = np.asarray(peaks, dtype=float)
    if p.ndim != 1 or p.size < 1:
        raise ValueError(f"peaks: shape {p.shape}; expected a non-empty 1-D array")
    return scipy.stats.kstest(p, "rayleigh", args=(0.0, np.sqrt(m0)))


def plotting_positions(values) -> tuple[np.ndarray, np.ndarray]:
    """Weibull plotting positions of a sample for an exceedance plot.

    Parameters
    ----------
    values : array_like, shape (n,)
        The sample, e.g. cycle maxima.

    Returns
    -------
    sorted : ndarray, shape (n,)
        The values in increasing order.
    exceedance : ndarray, shape (n,)
        Probability of exceedance of each, 1 - i / (n + 1) for the i-th smallest (i = 1 .. n):
        the Weibull positions: i / (n + 1) is the expected non-exceedance probability of the
        i-th smallest of n (Gumbel 1958).

    References
    ----------
    .. [1] Gumbel, E.J., 1958. Statistics of Extremes. Columbia University Press.
    """
    v = np.sort(np.asarray(values, dtype=float).ravel())
    n = v.size
    return v, 1.0 - np.arange(1, n + 1) / (n + 1.0)
