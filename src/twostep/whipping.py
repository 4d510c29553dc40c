"""Whipping: the transient response of the flexible hull girder to slam loads, by modal superposition.

The slam loads f(x, t) per unit length are projected onto the wet modes of the hull girder
(:mod:`twostep.beam`), the rigid heave and pitch modes included; each modal equation

.. math:: M_r \\ddot q_r + 2 \\zeta_r \\omega_r M_r \\dot q_r + \\omega_r^2 M_r q_r = Q_r(t),
          \\qquad Q_r(t) = \\int f(x, t)\\,\\phi_r(x)\\,dx

is integrated exactly for a load that is piecewise linear in time (first-order hold: the
state-transition matrix of each mode from the matrix exponential :func:`expm`, a few lines of
numpy that spare every job the import of scipy; ``scipy.signal.lsim`` does the same). The
recursion over the samples runs by blocks of steps in numpy (:func:`linear_recursion`) on the
regular-wave records, and on long records (a sea state's 10^6 samples) as a recursive filter in C,
``scipy.signal.lfilter`` (:func:`modal_filters`, :func:`filtered_states`). The whipping shear force and
bending moment at a cut follow by force summation over the hull forward of the cut: slam load
minus the inertia of the wet mass, :math:`q(x,t) = f(x,t) - (m(x) + J m_\\infty(x))\\,\\ddot w(x,t)`
with :math:`\\ddot w = \\sum_r \\ddot q_r \\phi_r`. The rigid modes give the quasi-static
inertia relief of the slam force; the elastic modes the vibration.

In regular waves the slam loads repeat every encounter period. ``initial_state="periodic"``
(the default) solves for the periodic steady state of each elastic mode, the response a long
run settles to; ``"rest"`` starts every mode at rest at the first time sample, as a time-domain
simulation would (the first-slam reading of :mod:`twostep.superpose`).

The functions compose: :func:`modal_forces` (the slam load on every mode), :func:`modal_histories`
(the modal coordinates, periodic or from rest) and :func:`section_loads` (the force summation).
:func:`whipping_response` is the whipping stage's chain of the three; :func:`whipping_moments` the
same chain for a long record loaded at the forebody strips only, returning what the statistics of a
sea state need (the moments and shears at a few cuts, the accelerations at a few points) without the
(nt, n_strips) arrays; :func:`scaled_stiffness_moments`
is the same chain with the hull-girder stiffness times a factor, for the stiffness scan (every
wet frequency times the factor's square root, shapes and masses as they are).

References
----------
.. [1] Ramos, J., Guedes Soares, C., 1998. Vibratory response of ship hulls to wave impact
   loads. International Shipbuilding Progress 45(441), 71-87.
.. [2] Nigam, N.C., Jennings, P.C., 1969. Calculation of response spectra from strong-motion
   earthquake records. Bull. Seismological Society of America 59(2), 909-922 (exact
   integration of a linear oscillator under a piecewise-linear load).
.. [3] Bishop, R.E.D., Price, W.G., 1979. Hydroelasticity of Ships. Cambridge University Press.
"""

from __future__ import annotations

import logging
import math

import numpy as np

from twostep.strip import loads_at_cuts

log = logging.getLogger(__name__)


def damping_ratio(log_decrement: float) -> float:
    """Viscous damping ratio of a mode from its logarithmic decrement.

    Parameters
    ----------
    log_decrement : float
        Logarithmic decrement δ = ln(x_n / x_{n+1}) of the free decay [-].

    Returns
    -------
    float
        Damping ratio ζ [-].

    Notes
    -----
    For q̈ + 2ζωq̇ + ω²q = 0 the ratio of successive peaks is exp(2πζ/√(1 − ζ²)), so

    .. math:: \\zeta = \\frac{\\delta}{\\sqrt{4\\pi^2 + \\delta^2}}

    δ = 0.051 (the value of the 1999 study) gives ζ = 0.008117.
    """
    delta = float(log_decrement)
    if not np.isfinite(delta) or delta < 0.0:
        raise ValueError(f"'whipping.log_decrement' = {log_decrement!r}: expected a finite value >= 0")
    return delta / math.sqrt(4.0 * math.pi**2 + delta**2)


def modal_forces(load_n_m: np.ndarray, shapes: np.ndarray, width_m: np.ndarray) -> np.ndarray:
    """Generalised forces of a distributed load.

    Parameters
    ----------
    load_n_m : ndarray, shape (nt, nx)
        Load per unit length at the strip centres, upward positive [N/m].
    shapes : ndarray, shape (n_modes, nx)
        Mode deflections at the strip centres per unit modal coordinate [m/m].
    width_m : ndarray, shape (nx,)
        Strip widths [m].

    Returns
    -------
    ndarray, shape (nt, n_modes)
        :math:`Q_r(t) = \\sum_i f(x_i, t)\\,\\phi_r(x_i)\\,\\Delta x_i` [N].
    """
    return np.asarray(load_n_m) @ (np.asarray(shapes) * np.asarray(width_m)).T


#: Coefficients of the [13/13] Pade approximant of exp and its bound theta_13 (Higham 2005, table 2.3).
_PADE13 = (
    64764752532480000.0, 32382376266240000.0, 7771770303897600.0, 1187353796428800.0, 129060195264000.0,
    10559470521600.0, 670442572800.0, 33522128640.0, 1323241920.0, 40840800.0, 960960.0, 16380.0, 182.0, 1.0,
)
_THETA13 = 5.371920351148152


def expm(a: np.ndarray) -> np.ndarray:
    """Matrix exponential of small square matrices by scaling and squaring of the [13/13] Pade approximant.

    Parameters
    ----------
    a : ndarray, shape (n, n) or (k, n, n)
        One matrix or a stack of them.

    Returns
    -------
    ndarray, the shape of ``a``
        exp(a) of every matrix, to about the round-off of its entries (the algorithm of
        ``scipy.linalg.expm`` without its lower-order shortcuts; the whipping stage's matrices are
        2x2 to 4x4). Each matrix of a stack gets its own scaling.

    References
    ----------
    .. [1] Higham, N.J., 2005. The scaling and squaring method for the matrix exponential
       revisited. SIAM J. Matrix Anal. Appl. 26(4), 1179-1193.
    """
    a = np.asarray(a, float)
    if a.ndim == 2:
        return expm(a[None])[0]
    if a.shape[0] == 0:
        return a.copy()
    norm = np.max(np.sum(np.abs(a), axis=-2), axis=-1)  # 1-norm of every matrix
    with np.errstate(divide="ignore"):
        s = np.where(norm > _THETA13, np.ceil(np.log2(np.maximum(norm, _THETA13) / _THETA13)), 0.0).astype(int)
    a = a / (2.0**s)[:, None, None]
    b = _PADE13
    eye = np.eye(a.shape[-1])
    a2 = a @ a
    a4 = a2 @ a2
    a6 = a2 @ a4
    u = a @ (a6 @ (b[13] * a6 + b[11] * a4 + b[9] * a2) + b[7] * a6 + b[5] * a4 + b[3] * a2 + b[1] * eye)
    v = a6 @ (b[12] * a6 + b[10] * a4 + b[8] * a2) + b[6] * a6 + b[4] * a4 + b[2] * a2 + b[0] * eye
    r = np.linalg.solve(v - u, v + u)
    for i in range(int(s.max())):
        r = np.where((i < s)[:, None, None], r @ r, r)
    return r


def _state_space(omega_rad_s, zeta, mass_kg):
    """A and b of q'' + 2 zeta w q' + w^2 q = Q/M in state form, for one mode or a stack (arrays of modes)."""
    w, z, m = np.broadcast_arrays(*(np.asarray(v, float) for v in (omega_rad_s, zeta, mass_kg)))
    a = np.zeros(w.shape + (2, 2))
    a[..., 0, 1] = 1.0
    a[..., 1, 0] = -(w**2)
    a[..., 1, 1] = -2.0 * z * w
    b = np.zeros(w.shape + (2,))
    b[..., 1] = 1.0 / m
    return a, b


def first_order_hold(a: np.ndarray, b: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Exact discretisation of dy/dt = A y + b u for an input linear between samples.

    Returns ``phi, g0, g1`` with :math:`y_{k+1} = \\Phi y_k + g_0 u_k + g_1 u_{k+1}`, from one
    matrix exponential of the augmented system [A b 0; 0 0 1; 0 0 0] dt (the first-order hold
    of Franklin, Powell & Workman, Digital Control of Dynamic Systems, sec. 6.3). ``a`` (n, n)
    and ``b`` (n,) or stacks of them, (k, n, n) and (k, n).
    """
    a, b = np.asarray(a, float), np.asarray(b, float)
    n = a.shape[-1]
    m = np.zeros(a.shape[:-2] + (n + 2, n + 2))
    m[..., :n, :n] = a * dt
    m[..., :n, n] = b * dt
    m[..., n, n + 1] = 1.0
    e = expm(m)
    phi, gam1, gam2 = e[..., :n, :n], e[..., :n, n], e[..., :n, n + 1]
    return phi, gam1 - gam2, gam2


def modal_responses(
    t_s: np.ndarray,
    forces_n: np.ndarray,
    *,
    omega_rad_s: np.ndarray,
    zeta: np.ndarray,
    mass_kg: np.ndarray,
    initial_state: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Responses of uncoupled modes to generalised forces that are piecewise linear in time.

    Parameters
    ----------
    t_s : ndarray, shape (nt,)
        Equally spaced times [s].
    forces_n : ndarray, shape (nt, n_modes)
        Generalised forces at those times, linear in between [N].
    omega_rad_s, zeta, mass_kg : ndarray, shape (n_modes,)
        Natural frequencies (0 for a rigid mode) [rad/s], damping ratios [-] and generalised
        masses [kg].
    initial_state : ndarray, shape (n_modes, 2), optional
        Coordinate and velocity of every mode at ``t_s[0]``; at rest if omitted.

    Returns
    -------
    q, q_dot, q_ddot : ndarray, shape (nt, n_modes)
        Modal coordinates [m], velocities [m/s] and accelerations [m/s^2].

    Notes
    -----
    Each mode's state :math:`y = (q, \\dot q)` obeys :math:`\\dot y = A y + b Q` with
    :math:`A = [[0, 1], [-\\omega^2, -2\\zeta\\omega]]`, :math:`b = (0, 1/M)`. The transition
    over one step is exact for a force linear over the step (:func:`first_order_hold`), so the
    whole history is exact for a piecewise-linear force: the recursion of Nigam & Jennings
    (1969). The acceleration follows from the equation of motion.
    """
    t = np.asarray(t_s, float)
    f = np.asarray(forces_n, float).reshape(t.size, -1)
    w, z, m = (np.broadcast_to(np.asarray(v, float), (f.shape[1],)) for v in (omega_rad_s, zeta, mass_kg))
    y = _states(t, f, w, z, m, initial_state)
    q, qd = np.ascontiguousarray(y[..., 0].T), np.ascontiguousarray(y[..., 1].T)
    qdd = f / m - 2.0 * z * w * qd - w**2 * q
    return q, qd, qdd


def _discretised(t: np.ndarray, f: np.ndarray, w, z, m) -> tuple[np.ndarray, np.ndarray]:
    """Transition matrices (n_modes, 2, 2) over one step and step inputs (n_modes, nt - 1, 2) of the modes."""
    dt = np.diff(t)
    if t.size > 2 and np.ptp(dt) > 1e-9 * dt.mean():
        raise ValueError("t_s: expected equally spaced times")
    if t.size < 2:
        return np.broadcast_to(np.eye(2), (f.shape[1], 2, 2)).copy(), np.zeros((f.shape[1], 0, 2))
    phi, g0, g1 = first_order_hold(*_state_space(w, z, m), dt[0])  # (n_modes, 2, 2), (n_modes, 2), (n_modes, 2)
    ft = np.ascontiguousarray(f.T)
    u = np.empty((f.shape[1], t.size - 1, 2))
    for i in range(2):  # one state component at a time: long inner loops
        np.multiply(g0[:, i, None], ft[:, :-1], out=u[..., i])
        u[..., i] += g1[:, i, None] * ft[:, 1:]
    return phi, u


def _states(t: np.ndarray, f: np.ndarray, w, z, m, initial_state=None) -> np.ndarray:
    """States (n_modes, nt, 2) of :func:`modal_responses`."""
    y0 = np.zeros((f.shape[1], 2)) if initial_state is None else np.asarray(initial_state, float).reshape(f.shape[1], 2)
    return linear_recursion(*_discretised(t, f, w, z, m), y0)


def linear_recursion(phi: np.ndarray, u: np.ndarray, y0: np.ndarray, *, block: int = 16, rows=None) -> np.ndarray:
    """States y_0 .. y_n of the recursions y_{k+1} = Phi y_k + u_k of uncoupled modes, by blocks.

    Parameters
    ----------
    phi : ndarray, shape (n_modes, 2, 2)
        Transition matrix of every mode over one step.
    u : ndarray, shape (n_modes, n, 2)
        Inputs of the steps.
    y0 : ndarray, shape (n_modes, 2)
        Initial states.
    block : int
        Steps per block.
    rows : array_like of int, optional
        Increasing indices (0 .. n) of the states wanted; all if omitted.

    Returns
    -------
    ndarray, shape (n_modes, n + 1, 2), or (n_modes, len(rows), 2)

    Notes
    -----
    Within a block that starts at step s, :math:`y_{s+m} = \\Phi^m y_s + \\sum_{j<m}
    \\Phi^{m-1-j} u_{s+j}`: the sums of every block at once are a product with the
    lower-triangular Toeplitz array of the powers :math:`\\Phi^0 .. \\Phi^{B-1}`, and only the
    block starts are carried one after the other; the free parts :math:`\\Phi^m y_s` of every
    block are one more product. With ``rows``, the blocks before the last row wanted contribute
    only their end state (the last row of the Toeplitz product), and the whole product is taken
    for the blocks that hold a wanted row. The result is the step-by-step recursion's to rounding
    (a Python loop over 10^4 steps would cost a whipping job more than all its arithmetic); the
    powers stay bounded because every mode is damped or rigid. The arrays are mode-major, so that
    every product is a batched matrix product over contiguous memory (the stiffness scan
    integrates hundreds of modes at once).
    """
    n_modes, n = u.shape[0], u.shape[1]
    want = np.arange(n + 1) if rows is None else np.asarray(rows, int)
    if want.size and (want.min() < 0 or want.max() > n or np.any(np.diff(want) <= 0)):
        raise ValueError(f"rows: expected increasing indices from 0 to {n}")
    b = max(1, min(int(block), n))
    n_used = -(-int(want.max(initial=0)) // b) if n else 0  # blocks up to the one of the last row wanted
    pad = np.zeros((n_modes, n_used * b, 2))
    pad[:, : min(n, n_used * b)] = u[:, : n_used * b]
    blocks = pad.reshape(n_modes, n_used, 2 * b)
    powers = np.empty((b + 1, n_modes, 2, 2))
    powers[0] = np.eye(2)
    for m in range(b):
        powers[m + 1] = phi @ powers[m]
    # per mode, the (2b, 2b) matrix T[(m, i), (j, k)] = (Phi^(m - j))[i, k] for j <= m: the state at
    # step m + 1 of a block due to the input at step j
    lag = np.arange(b)[:, None] - np.arange(b)[None, :]
    toeplitz = np.where((lag >= 0)[:, :, None, None, None], powers[np.clip(lag, 0, b - 1)], 0.0)  # (m, j, r, i, k)
    toeplitz = toeplitz.transpose(2, 0, 3, 1, 4).reshape(n_modes, 2 * b, 2 * b)
    inner = np.unique((want[want > 0] - 1) // b)  # blocks that hold a wanted state
    forced = blocks[:, inner] @ toeplitz.transpose(0, 2, 1)  # (r, block, (m, i)) forced part
    if inner.size == n_used:
        last = forced[:, :, -2:]
    else:
        last = blocks @ toeplitz[:, -2:].transpose(0, 2, 1)  # end states of every block
    starts = np.empty((n_used + 1, n_modes, 2))
    starts[0] = y0
    for k in range(n_used):
        starts[k + 1] = np.einsum("rab,rb->ra", powers[b], starts[k]) + last[:, k]
    # free part Phi^(m + 1) y_s of the blocks: (r, block, 2) @ (r, 2, (m, i))
    forced += starts[inner].transpose(1, 0, 2) @ powers[1:].transpose(1, 0, 2, 3).reshape(n_modes, 2 * b, 2).transpose(0, 2, 1)
    y = np.empty((n_modes, want.size, 2))
    y[:, want == 0] = y0[:, None, :]
    pos = np.searchsorted(inner, (want[want > 0] - 1) // b)
    y[:, want > 0] = forced.reshape(n_modes, inner.size, b, 2)[:, pos, (want[want > 0] - 1) % b]
    return y


def modal_response(
    t_s: np.ndarray,
    force_n: np.ndarray,
    *,
    omega_rad_s: float,
    zeta: float,
    mass_kg: float,
    initial_state: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Response of one mode, see :func:`modal_responses`; returns q [m], q_dot [m/s], q_ddot [m/s^2]."""
    y0 = None if initial_state is None else np.asarray(initial_state, float)[None, :]
    q, qd, qdd = modal_responses(t_s, np.asarray(force_n, float)[:, None], omega_rad_s=[omega_rad_s], zeta=[zeta],
                                 mass_kg=[mass_kg], initial_state=y0)
    return q[:, 0], qd[:, 0], qdd[:, 0]


def periodic_initial_states(
    t_s: np.ndarray,
    forces_n: np.ndarray,
    period_s: float,
    *,
    omega_rad_s: np.ndarray,
    zeta: np.ndarray,
    mass_kg: np.ndarray,
) -> np.ndarray:
    """Initial states (n_modes, 2) of the periodic steady state of elastic modes under periodic forces.

    With :math:`y_0(t)` the response from rest and :math:`\\Phi(t) = e^{A t}`, the steady state
    is :math:`y(t) = y_0(t) + \\Phi(t) c` with :math:`c = (I - \\Phi(nT))^{-1} y_0(nT)`, n the
    number of whole periods ``period_s`` the record holds (:math:`y_0(nT)` interpolated
    linearly between samples). Needs damped modes or a non-resonant period.
    """
    t = np.asarray(t_s, float)
    forces = np.asarray(forces_n, float).reshape(t.size, -1)
    w, z, m = (np.broadcast_to(np.asarray(v, float), (forces.shape[1],)) for v in (omega_rad_s, zeta, mass_kg))
    return _periodic_constants(t, *_discretised(t, forces, w, z, m), period_s, w, z, m)


def _period_end(t_s, period_s) -> tuple[float, int, float]:
    """The end nT of the last whole period of the record [s], the sample k with t_k <= nT < t_k+1 and
    the fraction of the step at nT."""
    n = int(np.floor((t_s[-1] - t_s[0]) / period_s + 1e-9))
    if n < 1:
        raise ValueError(f"the record ({t_s[-1] - t_s[0]:.3f} s) is shorter than one period ({period_s:.3f} s)")
    tn = t_s[0] + n * period_s
    k = min(int(np.searchsorted(t_s, tn, side="right")) - 1, len(t_s) - 2)
    return n * period_s, k, (tn - t_s[k]) / (t_s[k + 1] - t_s[k])


def _periodic_solve(y, frac, duration_s, omega_rad_s, zeta, mass_kg) -> np.ndarray:
    """c = (I - Phi(nT))^-1 y_0(nT) from the states from rest ``y`` (n_modes, 2, 2) at the samples around nT."""
    yn = (1 - frac) * y[:, 0] + frac * y[:, 1]  # (n_modes, 2): y_0(nT) by linear interpolation between the samples
    a, _ = _state_space(omega_rad_s, zeta, mass_kg)
    return np.linalg.solve(np.eye(2) - expm(a.reshape(-1, 2, 2) * duration_s), yn[..., None])[..., 0]


def _periodic_constants(t_s, phi, u, period_s, omega_rad_s, zeta, mass_kg) -> np.ndarray:
    """c of :func:`periodic_initial_states` from the modes' step matrices ``phi`` and inputs ``u``."""
    duration, k, frac = _period_end(t_s, period_s)
    y = linear_recursion(phi, u, np.zeros((phi.shape[0], 2)), rows=[k, k + 1])
    return _periodic_solve(y, frac, duration, omega_rad_s, zeta, mass_kg)


#: Records of at least this many samples are integrated by ``scipy.signal.lfilter``
#: (:func:`filtered_states`), shorter ones by :func:`linear_recursion`: importing scipy.signal
#: costs a job 0.4 s beyond the scipy modules a sea-state job imports anyway (about 1 s cold),
#: and the filters save 1.4 us a sample of 7 modes (measured on 2e5 and 1.08e6 samples: 1.8 us by
#: blocks, 0.3 to 0.5 us filtered), so they pay from 3e5 to 7e5 samples; the regular-wave cases
#: (about 1e4 samples) keep the import-free recursion and their results to the bit, a 3-hour
#: record at 0.01 s (1.08e6) is filtered.
LFILTER_MIN_SAMPLES = 500_000

#: Integration methods of :func:`modal_histories`.
METHODS = ("auto", "blocks", "lfilter")


def modal_filters(omega_rad_s, zeta, mass_kg, dt: float):
    """The exact first-order-hold recursion of damped elastic modes as complex first-order filters.

    Parameters
    ----------
    omega_rad_s, zeta, mass_kg : ndarray, shape (n,)
        Natural frequencies (> 0) [rad/s], damping ratios (0 <= zeta < 1) [-] and generalised
        masses [kg] of the modes.
    dt : float
        Time step [s].

    Returns
    -------
    s : complex ndarray, shape (n,)
        Eigenvalue :math:`s = -\\zeta\\omega + i\\omega\\sqrt{1 - \\zeta^2}` of each mode [1/s].
    pole : complex ndarray, shape (n,)
        :math:`\\lambda = e^{s\\,dt}`.
    b : complex ndarray, shape (n, 2)
        :math:`(\\beta_1, \\beta_0)`: the filter ``lfilter(b, [1, -pole], f)`` of the generalised
        force samples gives :math:`z_k` with :math:`q = 2\\,\\mathrm{Re}\\,z`,
        :math:`\\dot q = 2\\,\\mathrm{Re}\\,(s z)` [m, m/s].
    left : complex ndarray, shape (n, 2)
        The row r with :math:`z = r \\cdot (q, \\dot q)`, for the initial state.

    Notes
    -----
    :func:`first_order_hold` gives :math:`y_{k+1} = \\Phi y_k + g_0 f_k + g_1 f_{k+1}` for
    :math:`y = (q, \\dot q)`. With :math:`e = (1, s)` the eigenvector of A for s and
    :math:`r = (\\bar s, -1)/(\\bar s - s)` its left eigenvector (:math:`r A = s r`,
    :math:`r \\cdot e = 1`, :math:`r \\cdot \\bar e = 0`), :math:`y = z e + \\bar z \\bar e` with
    :math:`z = r \\cdot y`, and since :math:`r \\Phi = \\lambda r`,

    .. math:: z_{k+1} = \\lambda z_k + \\beta_0 f_k + \\beta_1 f_{k+1}, \\qquad
              \\beta_0 = r \\cdot g_0, \\quad \\beta_1 = r \\cdot g_1,

    a first-order filter :math:`B(z)/A(z) = (\\beta_1 + \\beta_0 z^{-1})/(1 - \\lambda z^{-1})`.
    The same recursion is, per output, the real second-order filter of the two conjugate
    sections together (Cayley-Hamilton, :math:`\\Phi^2 - \\mathrm{tr}\\Phi\\,\\Phi + \\det\\Phi\\, I = 0`):

    .. math:: a = (1, -\\mathrm{tr}\\,\\Phi, \\det\\Phi), \\qquad
              b = (g_1,\\; \\Phi g_1 + g_0 + a_1 g_1,\\; \\Phi g_0 + a_1 g_0)

    (first components for q, second for :math:`\\dot q`); its direct form rounds with an error
    that grows as :math:`1/(\\omega\\,dt)^2` for the poles near z = 1 of a lightly damped mode
    sampled finely (measured against a long-double recursion over 2e5 steps of dt = 0.01 s at
    0.7 Hz: 1.3e-12 of the peak, 1.6e-13 for the first-order form, 7e-15 for
    :func:`linear_recursion`), hence the first-order sections.

    References
    ----------
    .. [1] Franklin, G.F., Powell, J.D., Workman, M.L., 1998. Digital Control of Dynamic Systems,
       3rd ed. Addison-Wesley, sec. 6.3 (first-order hold), ch. 4 (z-transform of a state recursion).
    """
    w, z, m = (np.atleast_1d(np.asarray(v, float)) for v in (omega_rad_s, zeta, mass_kg))
    if np.any(w <= 0) or np.any((z < 0) | (z >= 1)):
        raise ValueError(f"modal_filters: omega {w!r} rad/s, zeta {z!r}: expected omega > 0 and 0 <= zeta < 1 (damped elastic modes)")
    phi, g0, g1 = first_order_hold(*_state_space(w, z, m), dt)
    s = -z * w + 1j * w * np.sqrt(1.0 - z * z)
    left = np.stack([np.conj(s), -np.ones_like(s)], axis=-1) / (np.conj(s) - s)[:, None]
    b = np.stack([np.sum(left * g1, axis=-1), np.sum(left * g0, axis=-1)], axis=-1)
    return s, np.exp(s * dt), b, left


def filtered_states(t_s, forces_n, *, omega_rad_s, zeta, mass_kg, initial_state=None) -> tuple[np.ndarray, np.ndarray]:
    """Modal coordinates and velocities of :func:`modal_histories` by ``scipy.signal.lfilter``.

    Parameters
    ----------
    t_s : ndarray, shape (nt,)
        Equally spaced times [s].
    forces_n : ndarray, shape (nt, n_modes)
        Generalised forces, linear between samples [N].
    omega_rad_s, zeta, mass_kg : ndarray, shape (n_modes,)
        Natural frequencies (0 for a rigid mode) [rad/s], damping ratios (below 1) [-] and
        generalised masses [kg].
    initial_state : ndarray, shape (n_modes, 2), optional
        Coordinate and velocity at ``t_s[0]``; at rest if omitted.

    Returns
    -------
    q, q_dot : ndarray, shape (nt, n_modes)
        The states of the recursion :math:`y_{k+1} = \\Phi y_k + g_0 f_k + g_1 f_{k+1}`
        (:func:`first_order_hold`) [m, m/s]; views of mode-major arrays (n_modes, nt), as every
        mode's history is made in one piece (``forces_n`` is best given as such a view too).

    Notes
    -----
    Elastic modes: the first-order filters of :func:`modal_filters`, the initial condition of
    ``lfilter``'s transposed direct form set so that its first output is :math:`z_0`
    (``zi`` = :math:`z_0 - \\beta_1 f_0`). Rigid modes (omega = 0): the exact double integral of
    the piecewise-linear acceleration :math:`a = Q/M`,
    :math:`\\dot q_{k+1} = \\dot q_k + dt\\,(a_k + a_{k+1})/2`,
    :math:`q_{k+1} = q_k + dt\\,\\dot q_k + dt^2 (2 a_k + a_{k+1})/6` (a running sum: their
    coordinate drifts over a long record from rest, and only their acceleration :math:`Q/M`
    enters the loads).
    """
    from scipy.signal import lfilter  # only for long records: the import costs a job 0.4 to 1 s

    t = np.asarray(t_s, float)
    f = np.asarray(forces_n, float).reshape(t.size, -1)
    n_modes = f.shape[1]
    w, z, m = (np.broadcast_to(np.asarray(v, float), (n_modes,)) for v in (omega_rad_s, zeta, mass_kg))
    y0 = np.zeros((n_modes, 2)) if initial_state is None else np.asarray(initial_state, float).reshape(n_modes, 2)
    if t.size < 2:
        return np.tile(y0[:, 0], (t.size, 1)), np.tile(y0[:, 1], (t.size, 1))
    dt = _time_step(t)
    ft = f.T  # (n_modes, nt)
    q, qd = np.empty((n_modes, t.size)), np.empty((n_modes, t.size))
    elastic = np.flatnonzero(w > 0)
    for r in np.flatnonzero(w == 0):
        a = ft[r] / m[r]
        inc = a[:-1] + a[1:]
        inc *= 0.5 * dt
        qd[r, 0], q[r, 0] = y0[r, 1], y0[r, 0]
        np.cumsum(inc, out=qd[r, 1:])
        qd[r, 1:] += y0[r, 1]
        np.multiply(a[:-1], 2.0, out=inc)
        inc += a[1:]
        inc *= dt * dt / 6.0
        inc += dt * qd[r, :-1]
        np.cumsum(inc, out=q[r, 1:])
        q[r, 1:] += y0[r, 0]
    if elastic.size:
        s, pole, b, left = modal_filters(w[elastic], z[elastic], m[elastic], dt)
        z0 = np.sum(left * y0[elastic], axis=-1)
        for j, r in enumerate(elastic):
            fr = np.ascontiguousarray(ft[r])
            zz = lfilter(b[j], [1.0, -pole[j]], fr, zi=[z0[j] - b[j, 0] * fr[0]])[0]
            np.multiply(zz.real, 2.0, out=q[r])
            np.multiply(zz.real, 2.0 * s[j].real, out=qd[r])
            qd[r] -= (2.0 * s[j].imag) * zz.imag
    return q.T, qd.T


def periodic_initial_state(t_s, force_n, period_s, *, omega_rad_s, zeta, mass_kg) -> np.ndarray:
    """Initial state (2,) of one mode's periodic steady state, see :func:`periodic_initial_states`."""
    return periodic_initial_states(t_s, np.asarray(force_n)[:, None], period_s, omega_rad_s=[omega_rad_s], zeta=[zeta], mass_kg=[mass_kg])[0]


def interpolate_shapes(x_nodes_m: np.ndarray, deflection: np.ndarray, x_m: np.ndarray) -> np.ndarray:
    """Mode deflections (n_modes, n_nodes) at positions ``x_m`` by linear interpolation."""
    return np.array([np.interp(x_m, x_nodes_m, d) for d in np.atleast_2d(deflection)])


def _time_step(t: np.ndarray) -> float:
    """The step of an equally spaced time axis of at least two samples [s]."""
    dt = np.diff(t)
    if t.size > 2 and np.ptp(dt) > 1e-9 * dt.mean():
        raise ValueError("t_s: expected equally spaced times")
    return float(dt[0])


def _filtered_accelerations(t, forces, w, z, m, y0) -> np.ndarray:
    """The accelerations (nt, n_modes) of :func:`modal_histories` by the filters of :func:`filtered_states`,
    mode by mode, with the same arithmetic and no coordinate of a rigid mode (its acceleration is Q/M)."""
    from scipy.signal import lfilter

    if t.size < 2:
        return forces / m - w**2 * y0[:, 0] - 2.0 * z * w * y0[:, 1]
    dt = _time_step(t)
    ft = forces.T  # (n_modes, nt); rows contiguous when forces is a view of a mode-major array
    qdd = np.empty(ft.shape)
    elastic = np.flatnonzero(w > 0)
    for r in np.flatnonzero(w == 0):
        np.divide(ft[r], m[r], out=qdd[r])
    if elastic.size:
        s, pole, b, left = modal_filters(w[elastic], z[elastic], m[elastic], dt)
        z0 = np.sum(left * y0[elastic], axis=-1)
        for j, r in enumerate(elastic):
            fr = np.ascontiguousarray(ft[r])
            zz = lfilter(b[j], [1.0, -pole[j]], fr, zi=[z0[j] - b[j, 0] * fr[0]])[0]
            q = np.multiply(zz.real, 2.0)
            qd = np.multiply(zz.real, 2.0 * s[j].real)
            qd -= (2.0 * s[j].imag) * zz.imag
            np.divide(fr, m[r], out=qdd[r])
            qdd[r] -= 2.0 * z[r] * w[r] * qd
            qdd[r] -= w[r] ** 2 * q
    return qdd.T


def modal_histories(
    t_s: np.ndarray,
    forces_n: np.ndarray,
    *,
    omega_rad_s: np.ndarray,
    zeta: np.ndarray,
    mass_kg: np.ndarray,
    initial_state: str = "periodic",
    period_s: float | None = None,
    rows: np.ndarray | None = None,
    method: str = "auto",
    coordinates: bool = True,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Modal coordinates under generalised forces, from the periodic steady state or from rest.

    Parameters
    ----------
    t_s : ndarray, shape (nt,)
        Equally spaced times [s].
    forces_n : ndarray, shape (nt, n_modes)
        Generalised forces, linear between samples [N].
    omega_rad_s, zeta, mass_kg : ndarray, shape (n_modes,)
        Natural frequencies (0 for rigid modes) [rad/s], damping ratios [-] and generalised
        masses [kg]. The modes are uncoupled, so one call may hold several modal models (the
        stiffness scan stacks the modes of every stiffness factor).
    initial_state : {"periodic", "rest"}
        ``periodic``: every elastic mode in the periodic steady state of period ``period_s``
        (:func:`periodic_initial_states`); ``rest``: every mode at rest at ``t_s[0]``. Rigid modes
        always start at rest: only their accelerations enter the loads.
    period_s : float, optional
        Period of the forces (the encounter period) [s]; needed with ``periodic``.
    rows : ndarray of bool, shape (nt,), optional
        The samples to return (all if omitted): only the blocks of steps that hold them are
        integrated in full, the others give their end states (:func:`linear_recursion`).
    method : {"auto", "blocks", "lfilter"}
        The same exact recursion by blocks of steps in numpy (:func:`linear_recursion`) or as
        recursive filters (:func:`filtered_states`); ``auto`` filters records of
        :data:`LFILTER_MIN_SAMPLES` samples or more whose elastic modes are underdamped.
    coordinates : bool
        Return q and q_dot; with False only the accelerations are returned (q and q_dot are None)
        and, filtered, no coordinate of a rigid mode is computed.

    Returns
    -------
    q, q_dot, q_ddot : ndarray, shape (n_rows, n_modes)
        Coordinates [m], velocities [m/s] and accelerations [m/s^2] at ``rows``.

    Notes
    -----
    The periodic state is the response from the initial state c of
    :func:`periodic_initial_states` (found from the response from rest at the end of the last
    whole period of the record). The acceleration follows from the equation of motion; a rigid
    mode's is :math:`Q/M`, whatever its coordinate (which drifts over a long record from rest).
    """
    if initial_state not in ("periodic", "rest"):
        raise ValueError(f"initial_state = {initial_state!r}: expected 'periodic' or 'rest'")
    if initial_state == "periodic" and not period_s:
        raise ValueError("initial_state = 'periodic' needs the load period period_s")
    if method not in METHODS:
        raise ValueError(f"method = {method!r}: expected one of {list(METHODS)}")
    t = np.asarray(t_s, float)
    forces = np.asarray(forces_n, float).reshape(t.size, -1)
    n_modes = forces.shape[1]
    w, z, m = (np.broadcast_to(np.asarray(v, float), (n_modes,)) for v in (omega_rad_s, zeta, mass_kg))
    idx = np.arange(t.size) if rows is None else np.flatnonzero(np.asarray(rows, bool))
    if idx.size == 0:
        raise ValueError("rows: expected at least one sample")
    elastic = np.flatnonzero(w > 0)
    if method == "auto":
        method = "lfilter" if t.size >= LFILTER_MIN_SAMPLES and np.all(z[elastic] < 1) else "blocks"
    y0 = np.zeros((n_modes, 2))
    if method == "lfilter":
        kw = dict(omega_rad_s=w[elastic], zeta=z[elastic], mass_kg=m[elastic])
        if initial_state == "periodic" and elastic.size:
            duration, k, frac = _period_end(t, period_s)
            q0, qd0 = filtered_states(t[: k + 2], forces[: k + 2, elastic], **kw)
            y0[elastic] = _periodic_solve(np.stack([q0[k:].T, qd0[k:].T], axis=-1), frac, duration, **kw)
        if not coordinates:
            qdd = _filtered_accelerations(t, forces, w, z, m, y0)
            return None, None, (qdd if rows is None else qdd[idx])
        q, qd = filtered_states(t, forces, omega_rad_s=w, zeta=z, mass_kg=m, initial_state=y0)
        if rows is not None:
            q, qd = q[idx], qd[idx]
    else:
        phi, u = _discretised(t, forces, w, z, m)
        if initial_state == "periodic" and elastic.size:
            y0[elastic] = _periodic_constants(t, phi[elastic], u[elastic], period_s, w[elastic], z[elastic], m[elastic])
        y = linear_recursion(phi, u, y0, rows=idx)
        q, qd = y[..., 0].T, y[..., 1].T
    f = forces if rows is None else forces[idx]
    qdd = f / m - 2.0 * z * w * qd - w**2 * q
    rigid = np.flatnonzero(w == 0)
    qdd[:, rigid] = f[:, rigid] / m[rigid]  # the same values; no use of a rigid mode's coordinate
    return (q, qd, qdd) if coordinates else (None, None, qdd)


def section_loads(
    load_n_m: np.ndarray,
    q_ddot: np.ndarray,
    shapes: np.ndarray,
    *,
    x_m: np.ndarray,
    width_m: np.ndarray,
    wet_mass_kg_m: np.ndarray,
    x_cuts_m: np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """Whipping shear and moment at cuts by force summation: slam load minus the inertia of the wet mass.

    Parameters
    ----------
    load_n_m : ndarray, shape (nt, nx)
        Slam load per unit length at the strip centres, upward [N/m].
    q_ddot : ndarray, shape (nt, n_modes)
        Modal accelerations [m/s^2] of the modes whose inertia is summed.
    shapes : ndarray, shape (n_modes, nx)
        Their deflections at the strip centres per unit modal coordinate [-].
    x_m, width_m, wet_mass_kg_m : ndarray, shape (nx,)
        Strip centres [m], widths [m] and wet mass per unit length [kg/m].
    x_cuts_m : ndarray, shape (n_cut,)
        Cut positions [m].

    Returns
    -------
    shear_n, moment_nm : ndarray, shape (nt, n_cut)
        The net load :math:`q(x, t) = f(x, t) - m_{wet}(x) \\sum_r \\ddot q_r \\phi_r(x)` summed
        forward of every cut (:func:`twostep.strip.loads_at_cuts`) [N], [N m].

    Notes
    -----
    The sums are linear in the load, so they are taken of the slam load and of every mode's
    inertia load :math:`m_{wet} \\phi_r` separately, and the modes' combined with their
    accelerations: the same force summation at the cost of the cuts, not of the strips.
    """
    aft, fore = x_m - width_m / 2, x_m + width_m / 2
    shear_f, moment_f = loads_at_cuts(aft, fore, load_n_m, x_cuts_m)
    shear_r, moment_r = loads_at_cuts(aft, fore, np.asarray(shapes) * wet_mass_kg_m[None, :], x_cuts_m)  # (n_modes, n_cut)
    qdd = np.asarray(q_ddot)
    return shear_f - qdd @ shear_r, moment_f - qdd @ moment_r


def whipping_response(
    t_s: np.ndarray,
    load_n_m: np.ndarray,
    *,
    x_m: np.ndarray,
    width_m: np.ndarray,
    wet_mass_kg_m: np.ndarray,
    shapes: np.ndarray,
    omega_rad_s: np.ndarray,
    zeta: np.ndarray,
    generalised_mass_kg: np.ndarray,
    x_cuts_m: np.ndarray,
    initial_state: str = "periodic",
    period_s: float | None = None,
    inertia_modes: np.ndarray | None = None,
) -> dict[str, np.ndarray]:
    """Modal transient response to slam loads and the whipping shear and moment at cuts.

    Parameters
    ----------
    t_s : ndarray, shape (nt,)
        Equally spaced times [s].
    load_n_m : ndarray, shape (nt, nx)
        Slam load per unit length at the strip centres, upward [N/m].
    x_m, width_m : ndarray, shape (nx,)
        Strip centres and widths [m].
    wet_mass_kg_m : ndarray, shape (nx,)
        Structural mass plus the added mass of the wet modes per unit length [kg/m].
    shapes : ndarray, shape (n_modes, nx)
        Wet mode deflections at the strip centres per unit modal coordinate [-].
    omega_rad_s, zeta, generalised_mass_kg : ndarray, shape (n_modes,)
        Natural frequencies (0 for rigid modes) [rad/s], damping ratios [-] and generalised
        masses [kg] of the modes.
    x_cuts_m : ndarray
        Where to report shear and moment [m].
    initial_state : {"periodic", "rest"}
        Periodic steady state of the elastic modes (needs ``period_s``), or rest at ``t_s[0]``
        (:func:`modal_histories`).
    period_s : float, optional
        Period of the load (the encounter period) [s].
    inertia_modes : ndarray of bool, shape (n_modes,), optional
        The modes whose inertia enters the force summation (all if omitted): the whipping stage
        integrates the modes of its accelerations too, which may be more than the moment's.

    Returns
    -------
    dict
        ``q``, ``q_dot``, ``q_ddot`` (nt, n_modes); ``modal_force`` (nt, n_modes) [N];
        ``shear_n``, ``moment_nm`` (nt, n_cuts); ``acceleration`` (nt, nx) [m/s^2] of the
        ``inertia_modes``.
    """
    forces = modal_forces(load_n_m, shapes, width_m)
    q, qd, qdd = modal_histories(t_s, forces, omega_rad_s=omega_rad_s, zeta=zeta, mass_kg=generalised_mass_kg,
                                 initial_state=initial_state, period_s=period_s)
    keep = np.ones(len(shapes), bool) if inertia_modes is None else np.asarray(inertia_modes, bool)
    shear, moment = section_loads(load_n_m, qdd[:, keep], np.asarray(shapes)[keep], x_m=x_m, width_m=width_m,
                                  wet_mass_kg_m=wet_mass_kg_m, x_cuts_m=x_cuts_m)
    accel = qdd[:, keep] @ np.asarray(shapes)[keep]
    return {"q": q, "q_dot": qd, "q_ddot": qdd, "modal_force": forces, "shear_n": shear, "moment_nm": moment, "acceleration": accel}


def whipping_moments(
    t_s: np.ndarray,
    forebody_load_n_m: np.ndarray,
    forebody_strips: np.ndarray,
    *,
    x_m: np.ndarray,
    width_m: np.ndarray,
    wet_mass_kg_m: np.ndarray,
    shapes: np.ndarray,
    omega_rad_s: np.ndarray,
    zeta: np.ndarray,
    generalised_mass_kg: np.ndarray,
    x_cuts_m: np.ndarray,
    inertia_modes: np.ndarray | None = None,
    point_shapes: np.ndarray | None = None,
    acceleration_modes: np.ndarray | None = None,
    initial_state: str = "rest",
    period_s: float | None = None,
    method: str = "auto",
) -> dict[str, np.ndarray]:
    """Whipping moment and shear at a few cuts and accelerations at a few points under slam loads on
    the forebody strips: :func:`whipping_response` for a long record, without its (nt, n_strips) arrays.

    Parameters
    ----------
    t_s : ndarray, shape (nt,)
        Equally spaced times [s].
    forebody_load_n_m : ndarray, shape (n_fb, nt)
        Slam load per unit length on the loaded strips, upward [N/m]: the sum of the two forces
        of :func:`twostep.slamming.slam_strips`, in its layout. Every other strip carries none.
    forebody_strips : array_like of int, shape (n_fb,)
        Positions of the loaded strips in ``x_m`` (distinct).
    x_m, width_m, wet_mass_kg_m, shapes, omega_rad_s, zeta, generalised_mass_kg, x_cuts_m, inertia_modes
        As :func:`whipping_response`: every strip of the hull, every mode integrated, the cuts
        (a few) and the modes of the moment.
    point_shapes : ndarray, shape (n_modes, n_points), optional
        Deflections of the modes at points where the acceleration is wanted (the AP and the FP,
        say) [-].
    acceleration_modes : ndarray of bool, shape (n_modes,), optional
        The modes of those accelerations (all if omitted).
    initial_state : {"rest", "periodic"}
        From rest at ``t_s[0]`` (a realization of a sea state), or the periodic steady state of
        period ``period_s`` (:func:`modal_histories`).
    period_s : float, optional
        Period of the load [s], with ``periodic``.
    method : {"auto", "blocks", "lfilter"}
        The integration of :func:`modal_histories`.

    Returns
    -------
    dict
        ``q_ddot`` (nt, n_modes): modal accelerations [m/s^2] (a rigid mode's is Q/M; no
        coordinate of a rigid mode is used); ``modal_force`` (nt, n_modes) [N]; ``shear_n``,
        ``moment_nm`` (nt, n_cuts) [N, N m], hogging positive; with ``point_shapes``,
        ``acceleration_m_s2`` (nt, n_points) [m/s^2].

    Notes
    -----
    The arithmetic of :func:`whipping_response` (generalised forces, modal histories, force
    summation of :func:`section_loads`) with the sums over strips taken over the loaded strips
    only, where the others contribute exact zeros: the same results to rounding. Memory: the
    loads, and about four arrays of (nt, n_modes) and the outputs (0.3 GB for 10^6 samples of
    9 modes), against the (nt, n_strips) load and acceleration arrays of
    :func:`whipping_response` and its (n_modes, nt, 2) step inputs.
    """
    t = np.asarray(t_s, float)
    load = np.asarray(forebody_load_n_m, float)
    fb = np.asarray(forebody_strips)
    x, width, wet = (np.asarray(v, float) for v in (x_m, width_m, wet_mass_kg_m))
    phi = np.asarray(shapes, float)
    if fb.ndim != 1 or not np.issubdtype(fb.dtype, np.integer) or fb.size == 0:
        raise ValueError(f"forebody_strips: {forebody_strips!r}; expected a non-empty 1-D array of strip positions")
    if fb.min() < 0 or fb.max() >= x.size or np.unique(fb).size != fb.size:
        raise ValueError(f"forebody_strips: {fb.tolist()}; expected distinct positions from 0 to {x.size - 1} in x_m")
    if load.shape != (fb.size, t.size):
        raise ValueError(f"forebody_load_n_m: shape {load.shape}; expected (n_fb, nt) = ({fb.size}, {t.size})")
    if phi.ndim != 2 or phi.shape[1] != x.size:
        raise ValueError(f"shapes: shape {phi.shape}; expected (n_modes, {x.size}) at the strips x_m")
    n_modes = phi.shape[0]
    keep = np.ones(n_modes, bool) if inertia_modes is None else np.asarray(inertia_modes, bool)
    # every product with the long time axis last (short-by-long matrix products), returned as (nt, k) views
    forces = (phi[:, fb] * width[fb]) @ load  # (n_modes, nt): modal_forces over the loaded strips
    _, _, qdd = modal_histories(t, forces.T, omega_rad_s=omega_rad_s, zeta=zeta, mass_kg=generalised_mass_kg,
                                initial_state=initial_state, period_s=period_s, method=method, coordinates=False)
    qdd_t = np.ascontiguousarray(qdd.T)  # (n_modes, nt)
    aft, fore = x - width / 2, x + width / 2
    shear_w, moment_w = loads_at_cuts(aft[fb], fore[fb], np.eye(fb.size), x_cuts_m)  # (n_fb, n_cut): each strip's weight
    shear_r, moment_r = loads_at_cuts(aft, fore, phi[keep] * wet[None, :], x_cuts_m)  # (n_keep, n_cut)
    out = {"q_ddot": qdd_t.T, "modal_force": forces.T, "shear_n": (shear_w.T @ load - shear_r.T @ qdd_t[keep]).T,
           "moment_nm": (moment_w.T @ load - moment_r.T @ qdd_t[keep]).T}
    if point_shapes is not None:
        pts = np.asarray(point_shapes, float)
        if pts.ndim != 2 or pts.shape[0] != n_modes:
            raise ValueError(f"point_shapes: shape {pts.shape}; expected (n_modes, n_points) = ({n_modes}, n_points)")
        acc = np.ones(n_modes, bool) if acceleration_modes is None else np.asarray(acceleration_modes, bool)
        out["acceleration_m_s2"] = (pts[acc].T @ qdd_t[acc]).T
    return out


def scaled_stiffness_moments(
    t_s: np.ndarray,
    load_n_m: np.ndarray,
    factors: np.ndarray,
    *,
    x_m: np.ndarray,
    width_m: np.ndarray,
    wet_mass_kg_m: np.ndarray,
    shapes: np.ndarray,
    omega_rad_s: np.ndarray,
    zeta: np.ndarray,
    generalised_mass_kg: np.ndarray,
    x_cuts_m: np.ndarray,
    initial_state: str = "periodic",
    period_s: float | None = None,
    rows: np.ndarray | None = None,
    chunk: int = 16,
) -> np.ndarray:
    """Whipping moment at cuts with the hull-girder stiffness (EI and shear stiffness) times each factor.

    Parameters
    ----------
    t_s, load_n_m, x_m, width_m, wet_mass_kg_m, shapes, omega_rad_s, zeta, generalised_mass_kg, x_cuts_m, initial_state, period_s
        As :func:`whipping_response`, for the modes at the stiffness of the modes stage.
    factors : ndarray, shape (n_f,)
        Factors s > 0 on the bending and shear stiffness together [-].
    rows : ndarray of bool, shape (nt,), optional
        The samples wanted (all if omitted), see :func:`modal_histories`.
    chunk : int
        Factors integrated in one call of :func:`modal_histories` (memory: about
        ``chunk * n_modes * nt * 50`` bytes).

    Returns
    -------
    ndarray, shape (n_f, n_rows, n_cut)
        Whipping moment at ``rows`` [N m], hogging positive.

    Notes
    -----
    The wet modes solve :math:`K \\phi = \\omega^2 M \\phi` with K the bending and shear stiffness
    of the beam elements and M the structural, rotary and infinite-frequency added mass, none
    of which depends on the frequency or on K. Scaling K by s leaves every shape and generalised
    mass as they are and scales every :math:`\\omega_r` by :math:`\\sqrt s` exactly, the damping
    ratio from the log decrement stays: each factor's response is :func:`whipping_response` with
    :math:`\\sqrt s\\,\\omega_r`, the generalised forces the same. The modes of several factors are
    integrated in one call (they are uncoupled), the force summation once per factor.
    """
    s = np.asarray(factors, float)
    if s.ndim != 1 or s.size == 0 or not np.all(np.isfinite(s) & (s > 0)):
        raise ValueError(f"stiffness factors {factors!r}: expected finite values > 0")
    forces = modal_forces(load_n_m, shapes, width_m)
    w, z, m = (np.asarray(v, float) for v in (omega_rad_s, zeta, generalised_mass_kg))
    keep = np.ones(len(t_s), bool) if rows is None else np.asarray(rows, bool)
    load = np.asarray(load_n_m)[keep]
    # the rigid modes do not depend on the stiffness: integrated once; the elastic ones per factor
    rigid, elastic = np.flatnonzero(w == 0), np.flatnonzero(w > 0)
    qdd = np.empty((load.shape[0], w.size))
    if rigid.size:
        qdd[:, rigid] = modal_histories(t_s, forces[:, rigid], omega_rad_s=w[rigid], zeta=z[rigid], mass_kg=m[rigid],
                                        initial_state=initial_state, period_s=period_s, rows=keep)[2]
    out = np.empty((s.size, load.shape[0], np.atleast_1d(x_cuts_m).size))
    step = max(1, int(chunk))
    for k0 in range(0, s.size, step):
        part = s[k0 : k0 + step]
        _, _, qdd_el = modal_histories(t_s, np.tile(forces[:, elastic], part.size),
                                       omega_rad_s=np.outer(np.sqrt(part), w[elastic]).ravel(), zeta=np.tile(z[elastic], part.size),
                                       mass_kg=np.tile(m[elastic], part.size), initial_state=initial_state, period_s=period_s, rows=keep)
        for j in range(part.size):
            qdd[:, elastic] = qdd_el[:, j * elastic.size : (j + 1) * elastic.size]
            out[k0 + j] = section_loads(load, qdd, shapes, x_m=x_m, width_m=width_m, wet_mass_kg_m=wet_mass_kg_m,
                                        x_cuts_m=x_cuts_m)[1]
    return out


def strip_consistent_modes(shapes: np.ndarray, strip_mass_kg: np.ndarray, *, n_rigid: int) -> tuple[np.ndarray, np.ndarray]:
    """Mode shapes at the strip centres made orthogonal to the rigid modes in the strip quadrature.

    The finite-element modes are orthogonal under the element mass matrices; sampled at the
    strip centres, the elastic modes keep a small projection on the rigid modes under the strip
    sums, through which the force summation would leave a residual shear and moment at the
    ends. Removing that projection (Gram-Schmidt against the first ``n_rigid`` shapes, which
    are exact: uniform heave and linear pitch) makes the total force and moment of the slam
    load minus the inertia vanish at the ends to round-off, whatever the number of modes kept.

    Parameters
    ----------
    shapes : ndarray, shape (n_modes, nx)
        Deflections at the strip centres, rigid modes first [-]; points with zero mass (the AP
        and FP, say) are corrected with the same combination of rigid modes.
    strip_mass_kg : ndarray, shape (nx,)
        Wet mass of every strip (mass per unit length times width) [kg].
    n_rigid : int
        How many of the first shapes are rigid modes.

    Returns
    -------
    shapes : ndarray
        The corrected shapes.
    generalised_mass_kg : ndarray, shape (n_modes,)
        :math:`\\sum_i m_i \\phi_r(x_i)^2` of each corrected shape [kg].
    """
    out = np.array(shapes, float)
    for r in range(n_rigid, out.shape[0]):
        for k in range(n_rigid):
            out[r] -= (np.sum(strip_mass_kg * out[r] * out[k]) / np.sum(strip_mass_kg * out[k] ** 2)) * out[k]
    return out, np.sum(strip_mass_kg * out**2, axis=1)
