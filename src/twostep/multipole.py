"""Heave added mass and damping of a conformally mapped section by the Ursell-Tasai multipole method.

What
    :func:`heave_coefficients` solves the two-dimensional heave radiation problem of a section,
    mapped by :mod:`twostep.mapping`, in deep water: added mass a33(omega), damping b33(omega)
    and the ratio of the radiated wave amplitude to the heave amplitude, vectorised over
    frequency. :func:`scaled_exp1_third_quadrant` is the exponential integral the wave source
    needs, faster on arrays than scipy's complex E1.

How
    Ursell (1949) for the circle, Tasai (1959) for mapped sections. The potential is a wave source
    at the origin plus symmetric multipoles which satisfy the free-surface condition
    K phi + dphi/dn = 0 (K = omega^2/g) exactly in the mapped plane; with zeta on and outside the
    unit circle and Z = M (zeta + sum a_{2n-1} zeta^-(2n-1)),

        w_m = zeta^-2m + i K M [zeta^-(2m-1)/(2m-1) - sum_n (2n-1)/(2m+2n-1) a_{2n-1} zeta^-(2m+2n-1)],
        w_c = pi e^{-iKZ},   w_s = e^{-iKZ} (i pi - E1(-iKZ))   (Re: potential, Im: stream function).

    With time factor e^{i omega t}, phi = Re{[phi_c + sum p_m phi_m - i (phi_s + sum q_m phi_m)]
    e^{i omega t}} (unit source strength). The body condition psi = -V X on the contour (V the
    heave velocity) is imposed in least squares at the collocation points: psi_c + sum p_m psi_m
    = C_c X, psi_s + sum q_m psi_m = C_s X, so V = -(C_c - i C_s). The pressure force
    F = -2 i omega rho int phi dX over the half contour (Gauss-Legendre in the mapping parameter,
    at the collocation points) gives

        a33 = Re(F/eta)/omega^2,  b33 = -Im(F/eta)/omega,  eta = V/(i omega),

    and the far field pi e^{KY - iKX} gives the amplitude ratio A = pi K / |C_c - i C_s|.
    The multipole expansion has no irregular frequencies (Ursell 1949: the expansion converges at
    every frequency); it satisfies the energy identity b33 = rho g^2 A^2 / omega^3 to the accuracy
    of the fit.

Coordinates: X horizontal (half-breadth), Y vertical, up, Y = 0 at the design waterline; the
fluid is Y < 0.

References
----------
.. [1] Ursell, F., 1949. On the heaving motion of a circular cylinder on the surface of a fluid.
   Q. J. Mech. Appl. Math. 2(2), 218-231. doi:10.1093/qjmam/2.2.218
.. [2] Tasai, F., 1959. On the damping force and added mass of ships heaving and pitching.
   Rep. Res. Inst. Appl. Mech. Kyushu Univ. 7(26), 131-152.
.. [3] Journee, J.M.J., 1992. Strip theory algorithms. Delft University of Technology, Ship
   Hydromechanics Laboratory, Report 912.
.. [4] Vugts, J.H., 1968. The hydrodynamic coefficients for swaying, heaving and rolling cylinders
   in a free surface. Int. Shipbuilding Progress 15(167), 251-276 (the test oracle).
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from twostep import GRAVITY_M_S2
from twostep.mapping import _basis, infinite_frequency_added_mass

#: Multipoles of the Ursell-Tasai expansion (besides the wave source) [-].
N_MULTIPOLES = 32
#: Collocation points of the body condition, also the Gauss-Legendre nodes of the pressure integral [-].
N_COLLOCATION = 48

# ================================================================================ special functions
_EULER_GAMMA = 0.5772156649015329


@lru_cache(maxsize=8)
def _gauss_legendre(n):
    return np.polynomial.legendre.leggauss(n)


def _e1_series(u, n_terms):
    """E1(u) = -gamma - ln u - sum_{n>=1} (-u)^n / (n n!), summed to n_terms terms."""
    total = np.zeros_like(u)
    term = np.ones_like(u)
    for n in range(1, n_terms + 1):
        term = term * (-u) / n
        total = total + term / n
    return -_EULER_GAMMA - np.log(u) - total


def _scaled_e1_fraction(u, n_iter=40):
    """e^u E1(u) = 1 / (u + 1 - 1/(u + 3 - 4/(u + 5 - ...))), evaluated from the tail."""
    f = u + (2 * n_iter + 1)
    for n in range(n_iter, 0, -1):
        f = u + (2 * n - 1) - n * n / f
    return 1.0 / f


def _scaled_e1_asymptotic(u, n_terms=40):
    """e^u E1(u) ~ sum_n (-1)^n n! / u^(n+1), for |u| >= 40 near the negative real axis.

    The exponentially small term i pi e^u of the lower side of the branch cut is below 1e-12
    relative there (|e^u| <= e^(-|u|/sqrt 2)) and is left out.
    """
    total = np.zeros_like(u)
    term = 1.0 / u
    for n in range(n_terms):
        total = total + term
        term = -term * (n + 1) / u
    return total


def scaled_exp1_third_quadrant(u):
    """e^u E1(u) for Re u <= 0, Im u <= 0 (principal branch of E1), vectorised.

    The power series where |u| < 5, or within 45 degrees of the negative real axis and
    |u| < 40 (there its terms do not cancel); the asymptotic series beyond 40 in that sector;
    the continued fraction (40 levels) elsewhere. Agrees with ``scipy.special.exp1`` to better
    than 1e-8 relative (checked in the tests) and is several times faster on arrays (scipy's
    complex E1 costs about 3 us a point); never overflows.
    """
    u = np.asarray(u, dtype=complex)
    out = np.empty_like(u)
    au = np.abs(u)
    sector = (u.real < 0) & (np.abs(u.imag) < -u.real)
    small = au < 5.0
    mid = sector & ~small & (au < 40.0)
    far = sector & (au >= 40.0)
    rest = ~(small | mid | far)
    if small.any():
        out[small] = np.exp(u[small]) * _e1_series(u[small], 34)
    if mid.any():
        um = u[mid]
        out[mid] = np.exp(um) * _e1_series(um, int(np.e * np.abs(um).max()) + 30)
    if far.any():
        out[far] = _scaled_e1_asymptotic(u[far])
    if rest.any():
        out[rest] = _scaled_e1_fraction(u[rest])
    return out


def _wave_source(zc, k):
    """Complex potentials of the Ursell wave source at the origin, for Re(Z) >= 0.

    Returns Wc = pi exp(-i K Z) and Ws = exp(-i K Z) (i pi - E1(-i K Z)), arrays of shape
    (nK, nZ); Re is the potential, Im the stream function (Ursell 1949's Phi_c, Phi_s with y
    downward). On the centreline below the body (Re Z = 0) E1 is taken on the lower side of its
    branch cut, the limit from Re Z > 0, which makes psi_s vanish there (the symmetric source is
    smooth across the centreline).
    """
    u = -1j * k[:, None] * zc[None, :]
    u = u.real + 1j * np.minimum(u.imag, -0.0)
    eu = np.exp(u)
    scaled = scaled_exp1_third_quadrant(u.ravel()).reshape(u.shape)
    return np.pi * eu, 1j * np.pi * eu - scaled



# ================================================================================ the multipole solution
def _multipoles(theta, m_s: float, a: np.ndarray, n_multipoles: int):
    """Multipoles on the unit circle at parameters theta, split into K-independent parts.

    Returns w0 (n_multipoles, n) and w1 (w_m = w0 + K w1) and the mapped points Z (n,) [m].
    """
    order_n = 2 * np.arange(1, a.size + 1) - 1  # 1, 3, 5, ...
    zeta = np.exp(1j * (theta - 0.5 * np.pi))
    mm = np.arange(1, n_multipoles + 1)[:, None]
    w0 = zeta[None, :] ** (-2 * mm)
    q = zeta[None, :] ** (-(2 * mm - 1)) / (2 * mm - 1)
    for n, an in zip(order_n, a):
        q = q - n / (2 * mm + n) * an * zeta[None, :] ** (-(2 * mm + n))
    w1 = 1j * m_s * q  # times K
    zc = m_s * (zeta + sum(an * zeta ** (-n) for n, an in zip(order_n, a)))
    return w0, w1, zc


def _body_condition(w0, w1, zc, wc, ws, k):
    """Multipole strengths p_m, q_m and the constants C_c, C_s of the body condition, per frequency.

    psi_c + sum p_m psi_m = C_c X and psi_s + sum q_m psi_m = C_s X in least squares at the
    points zc, by the normal equations with scaled columns (well conditioned: the multipoles are
    Fourier modes on the unit circle), batched over frequency. Returns p, q (nK, nM), C_c, C_s (nK,).
    """
    xc = zc.real
    psi_m = w0.imag[None, :, :] + k[:, None, None] * w1.imag[None, :, :]  # (nK, nM, nP)
    mat = np.concatenate([np.transpose(psi_m, (0, 2, 1)), -np.broadcast_to(xc, (k.size, xc.size))[:, :, None]], axis=2)
    rhs = -np.stack([wc.imag, ws.imag], axis=2)  # (nK, nP, 2)
    colscale = np.sqrt(np.sum(mat**2, axis=1, keepdims=True))
    colscale = np.where(colscale > 0, colscale, 1.0)
    ms = mat / colscale
    mt = np.transpose(ms, (0, 2, 1))
    sol = np.linalg.solve(mt @ ms, mt @ rhs) / np.transpose(colscale, (0, 2, 1))
    p, q = sol[:, :-1, 0], sol[:, :-1, 1]
    cc, cs = sol[:, -1, 0], sol[:, -1, 1]
    return p, q, cc, cs


def _pressure_integrals(theta, wq, m_s, a, w0, w1, wc, ws, k, p, q):
    """int phi_c dX and int phi_s dX over the half contour (Gauss-Legendre in theta, weights wq), per frequency."""
    _, _, dbx, _ = _basis(theta, a.size)
    dxdth = m_s * (np.concatenate([[1.0], a]) @ dbx)
    phi_m = w0.real[None, :, :] + k[:, None, None] * w1.real[None, :, :]  # (nK, nM, nQ)
    weight = wq * dxdth
    i_c = wc.real @ weight + np.einsum("km,kmq,q->k", p, phi_m, weight)
    i_s = ws.real @ weight + np.einsum("km,kmq,q->k", q, phi_m, weight)
    return i_c, i_s


def _radiation_coefficients(i_c, i_s, cc, cs, omega, k, m_s, a, rho_kg_m3):
    """a33, b33 and the amplitude ratio from the pressure integrals and the body-condition constants.

    Where the wave terms underflow, the infinite-frequency values (a33(inf), 0, 0).
    """
    denom = cc - 1j * cs
    ok = np.isfinite(denom) & (np.abs(denom) > 0) & np.isfinite(i_c) & np.isfinite(i_s)
    safe = np.where(ok, denom, 1.0)
    ratio = (i_c - 1j * i_s) / safe
    a33 = np.where(ok, -2.0 * rho_kg_m3 * ratio.real, infinite_frequency_added_mass(m_s, a, rho_kg_m3))
    b33 = np.where(ok, 2.0 * rho_kg_m3 * omega * ratio.imag, 0.0)
    amp = np.where(ok, np.pi * k / np.abs(safe), 0.0)
    return a33, b33, amp


def heave_coefficients(
    scale_m: float,
    coefficients,
    omega_rad_s,
    *,
    rho_kg_m3: float,
    g_m_s2: float = GRAVITY_M_S2,
    n_multipoles: int = N_MULTIPOLES,
    n_collocation: int = N_COLLOCATION,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Heave added mass, damping and radiated-wave amplitude ratio of a mapped section, deep water.

    Parameters
    ----------
    scale_m : float
        Scale factor M of the mapping [m].
    coefficients : array_like
        Mapping coefficients a1, a3, ... [-].
    omega_rad_s : array_like
        Frequencies, > 0 [rad/s].
    rho_kg_m3 : float
        Water density [kg/m^3].
    g_m_s2 : float
        Acceleration of gravity [m/s^2].
    n_multipoles : int
        Multipoles of the expansion besides the wave source [-].
    n_collocation : int
        Collocation points of the body condition, also the nodes of the pressure integral [-].

    Returns
    -------
    a33_kg_m : ndarray
        Added mass per unit length [kg/m].
    b33_kg_m_s : ndarray
        Damping per unit length [kg/(m s)].
    amplitude_ratio : ndarray
        Radiated wave amplitude over heave amplitude [-].

    Notes
    -----
    The Ursell-Tasai expansion of the module docstring: wave source plus ``n_multipoles``
    symmetric multipoles, the body condition in least squares at ``n_collocation``
    Gauss-Legendre nodes, then a33 = Re(F/eta)/omega^2, b33 = -Im(F/eta)/omega and
    A = pi K / |C_c - i C_s|. Where the wave terms underflow (K T of several hundred) the
    infinite-frequency values (a33(inf), 0, 0) are returned.

    Accuracy (tests/test_sections.py): the semicircle agrees with the analytic curves published
    by Vugts (1968) within 2 %; the energy identity holds to 1 % where b33/(rho A) sqrt(B/2g)
    > 0.01. The expansion converges algebraically in the number of multipoles at high K (the
    waterline corner), about 0.3 % in a33 at K B/2 = 50 with the default 32 multipoles.

    References
    ----------
    .. [1] Ursell, F., 1949. On the heaving motion of a circular cylinder on the surface of a
       fluid. Q. J. Mech. Appl. Math. 2(2), 218-231. doi:10.1093/qjmam/2.2.218
    .. [2] Tasai, F., 1959. On the damping force and added mass of ships heaving and pitching.
       Rep. Res. Inst. Appl. Mech. Kyushu Univ. 7(26), 131-152.
    """
    a = np.asarray(coefficients, dtype=float)
    omega = np.atleast_1d(np.asarray(omega_rad_s, dtype=float))
    if np.any(omega <= 0) or not np.all(np.isfinite(omega)):
        raise ValueError(f"omega_rad_s must be finite and > 0, got min {omega.min()!r}")
    k = omega**2 / g_m_s2
    m_s = float(scale_m)
    # the body condition is collocated at the Gauss-Legendre nodes of the pressure integral
    xg, wg = _gauss_legendre(n_collocation)
    th_c = 0.25 * np.pi * (xg + 1.0)
    wq = 0.25 * np.pi * wg
    w0, w1, zc = _multipoles(th_c, m_s, a, n_multipoles)
    wc, ws = _wave_source(zc, k)
    p, q, cc, cs = _body_condition(w0, w1, zc, wc, ws, k)
    i_c, i_s = _pressure_integrals(th_c, wq, m_s, a, w0, w1, wc, ws, k, p, q)
    return _radiation_coefficients(i_c, i_s, cc, cs, omega, k, m_s, a, rho_kg_m3)
