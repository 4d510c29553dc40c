"""Whipping: the transient response of the flexible hull girder to slam loads, by modal superposition.

The slam loads f(x, t) per unit length are projected onto the wet modes of the hull girder
(:mod:`twostep.beam`), the rigid heave and pitch modes included; each modal equation

.. math:: M_r \\ddot q_r + 2 \\zeta_r \\omega_r M_r \\dot q_r + \\omega_r^2 M_r q_r = Q_r(t),
          \\qquad Q_r(t) = \\int f(x, t)\\,\\phi_r(x)\\,dx

is integrated exactly for a load that is piecewise linear in time (first-order hold: the
state-transition matrix of each mode from the matrix exponential :func:`expm`, a few lines of
numpy that spare every job the import of scipy; ``scipy.signal.lsim`` does the same). The whipping shear force and
bending moment at a cut follow by force summation over the hull forward of the cut: slam load
minus the inertia of the wet mass, :math:`q(x,t) = f(x,t) - (m(x) + J m_\\infty(x))\\,\\ddot w(x,t)`
with :math:`\\ddot w = \\sum_r \\ddot q_r \\phi_r`. The rigid modes give the quasi-static
inertia relief of the slam force; the elastic modes the vibration.

In regular waves the slam loads repeat every encounter period. ``initial_state="periodic"``
(the default) solves for the periodic steady state of each elastic mode, the response a long
run settles to; ``"rest"`` starts every mode at rest at the first time sample, as a time-domain
simulation would.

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
    """Matrix exponential of a small square matrix by scaling and squaring of the [13/13] Pade approximant.

    Parameters
    ----------
    a : ndarray, shape (n, n)

    Returns
    -------
    ndarray, shape (n, n)
        exp(a), to about the round-off of its entries (the algorithm of ``scipy.linalg.expm``
        without its lower-order shortcuts; the whipping stage's matrices are 2x2 to 4x4).

    References
    ----------
    .. [1] Higham, N.J., 2005. The scaling and squaring method for the matrix exponential
       revisited. SIAM J. Matrix Anal. Appl. 26(4), 1179-1193.
    """
    a = np.asarray(a, float)
    norm = float(np.max(np.sum(np.abs(a), axis=0))) if a.size else 0.0
    s = max(0, int(np.ceil(np.log2(norm / _THETA13)))) if norm > _THETA13 else 0
    a = a / 2.0**s
    b = _PADE13
    eye = np.eye(a.shape[0])
    a2 = a @ a
    a4 = a2 @ a2
    a6 = a2 @ a4
    u = a @ (a6 @ (b[13] * a6 + b[11] * a4 + b[9] * a2) + b[7] * a6 + b[5] * a4 + b[3] * a2 + b[1] * eye)
    v = a6 @ (b[12] * a6 + b[10] * a4 + b[8] * a2) + b[6] * a6 + b[4] * a4 + b[2] * a2 + b[0] * eye
    r = np.linalg.solve(v - u, v + u)
    for _ in range(s):
        r = r @ r
    return r


def _state_space(omega_rad_s: float, zeta: float, mass_kg: float):
    a = np.array([[0.0, 1.0], [-(omega_rad_s**2), -2.0 * zeta * omega_rad_s]])
    b = np.array([0.0, 1.0 / mass_kg])
    return a, b


def first_order_hold(a: np.ndarray, b: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Exact discretisation of dy/dt = A y + b u for an input linear between samples.

    Returns ``phi, g0, g1`` with :math:`y_{k+1} = \\Phi y_k + g_0 u_k + g_1 u_{k+1}`, from one
    matrix exponential of the augmented system [A b 0; 0 0 1; 0 0 0] dt (the first-order hold
    of Franklin, Powell & Workman, Digital Control of Dynamic Systems, sec. 6.3).
    """
    n = a.shape[0]
    m = np.zeros((n + 2, n + 2))
    m[:n, :n] = a * dt
    m[:n, n] = b * dt
    m[n, n + 1] = 1.0
    e = expm(m)
    phi, gam1, gam2 = e[:n, :n], e[:n, n], e[:n, n + 1]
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
    n_modes = f.shape[1]
    w, z, m = (np.broadcast_to(np.asarray(v, float), (n_modes,)) for v in (omega_rad_s, zeta, mass_kg))
    dt = np.diff(t)
    if t.size > 2 and np.ptp(dt) > 1e-9 * dt.mean():
        raise ValueError("t_s: expected equally spaced times")
    y = np.zeros((t.size, n_modes, 2))
    if initial_state is not None:
        y[0] = np.asarray(initial_state, float).reshape(n_modes, 2)
    if t.size > 1:
        mats = [first_order_hold(*_state_space(w[r], z[r], m[r]), dt[0]) for r in range(n_modes)]
        phi = np.array([p for p, _, _ in mats])  # (n_modes, 2, 2)
        g0 = np.array([g for _, g, _ in mats])  # (n_modes, 2)
        g1 = np.array([g for _, _, g in mats])
        u = g0[None] * f[:-1, :, None] + g1[None] * f[1:, :, None]  # (nt - 1, n_modes, 2)
        y = linear_recursion(phi, u, y[0])
    q, qd = y[..., 0], y[..., 1]
    qdd = f / m - 2.0 * z * w * qd - w**2 * q
    return q, qd, qdd


def linear_recursion(phi: np.ndarray, u: np.ndarray, y0: np.ndarray, *, block: int = 32) -> np.ndarray:
    """States y_0 .. y_n of the recursions y_{k+1} = Phi y_k + u_k of uncoupled modes, by blocks.

    Parameters
    ----------
    phi : ndarray, shape (n_modes, 2, 2)
        Transition matrix of every mode over one step.
    u : ndarray, shape (n, n_modes, 2)
        Inputs of the steps.
    y0 : ndarray, shape (n_modes, 2)
        Initial states.
    block : int
        Steps per block.

    Returns
    -------
    ndarray, shape (n + 1, n_modes, 2)

    Notes
    -----
    Within a block that starts at step s, :math:`y_{s+m} = \\Phi^m y_s + \\sum_{j<m}
    \\Phi^{m-1-j} u_{s+j}`: the sums of every block at once are a product with the
    lower-triangular Toeplitz array of the powers :math:`\\Phi^0 .. \\Phi^{B-1}`, and only the
    block starts are carried one after the other. The result is the step-by-step recursion's to
    rounding (a Python loop over 10^4 steps would cost a whipping job more than all its
    arithmetic); the powers stay bounded because every mode is damped or rigid.
    """
    n, n_modes = u.shape[0], u.shape[1]
    b = max(1, min(int(block), n))
    n_blocks = -(-n // b)
    pad = np.zeros((n_blocks * b, n_modes, 2))
    pad[:n] = u
    powers = np.empty((b + 1, n_modes, 2, 2))
    powers[0] = np.eye(2)
    for m in range(b):
        powers[m + 1] = phi @ powers[m]
    # per mode, the (2b, 2b) matrix T[(m, i), (j, k)] = (Phi^(m - j))[i, k] for j <= m: the state at
    # step m + 1 of a block due to the input at step j
    lag = np.arange(b)[:, None] - np.arange(b)[None, :]
    toeplitz = np.where((lag >= 0)[:, :, None, None, None], powers[np.clip(lag, 0, b - 1)], 0.0)  # (m, j, r, i, k)
    toeplitz = toeplitz.transpose(2, 0, 3, 1, 4).reshape(n_modes, 2 * b, 2 * b)
    inputs = pad.reshape(n_blocks, b, n_modes, 2).transpose(2, 0, 1, 3).reshape(n_modes, n_blocks, 2 * b)
    forced = (inputs @ toeplitz.transpose(0, 2, 1)).reshape(n_modes, n_blocks, b, 2)
    starts = np.empty((n_blocks + 1, n_modes, 2))
    starts[0] = y0
    for k in range(n_blocks):
        starts[k + 1] = np.einsum("rab,rb->ra", powers[b], starts[k]) + forced[:, k, -1]
    free = np.einsum("mrab,nrb->rnma", powers[1:], starts[:-1])  # Phi^(m + 1) y_s
    y = np.empty((n + 1, n_modes, 2))
    y[0] = y0
    y[1:] = (free + forced).transpose(1, 2, 0, 3).reshape(n_blocks * b, n_modes, 2)[:n]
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
    n = int(np.floor((t_s[-1] - t_s[0]) / period_s + 1e-9))
    if n < 1:
        raise ValueError(f"the record ({t_s[-1] - t_s[0]:.3f} s) is shorter than one period ({period_s:.3f} s)")
    forces = np.asarray(forces_n, float).reshape(len(t_s), -1)
    q, qd, _ = modal_responses(t_s, forces, omega_rad_s=omega_rad_s, zeta=zeta, mass_kg=mass_kg)
    tn = t_s[0] + n * period_s
    out = np.zeros((forces.shape[1], 2))
    for r in range(forces.shape[1]):
        a, _ = _state_space(float(np.atleast_1d(omega_rad_s)[r]), float(np.atleast_1d(zeta)[r]), float(np.atleast_1d(mass_kg)[r]))
        yn = np.array([np.interp(tn, t_s, q[:, r]), np.interp(tn, t_s, qd[:, r])])
        out[r] = np.linalg.solve(np.eye(2) - expm(a * n * period_s), yn)
    return out


def periodic_initial_state(t_s, force_n, period_s, *, omega_rad_s, zeta, mass_kg) -> np.ndarray:
    """Initial state (2,) of one mode's periodic steady state, see :func:`periodic_initial_states`."""
    return periodic_initial_states(t_s, np.asarray(force_n)[:, None], period_s, omega_rad_s=[omega_rad_s], zeta=[zeta], mass_kg=[mass_kg])[0]


def interpolate_shapes(x_nodes_m: np.ndarray, deflection: np.ndarray, x_m: np.ndarray) -> np.ndarray:
    """Mode deflections (n_modes, n_nodes) at positions ``x_m`` by linear interpolation."""
    return np.array([np.interp(x_m, x_nodes_m, d) for d in np.atleast_2d(deflection)])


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
        Periodic steady state of the elastic modes (needs ``period_s``), or rest at ``t_s[0]``.
        Rigid modes always start at rest: only their accelerations enter the loads.
    period_s : float, optional
        Period of the load (the encounter period) [s].

    Returns
    -------
    dict
        ``q``, ``q_dot``, ``q_ddot`` (nt, n_modes); ``modal_force`` (nt, n_modes) [N];
        ``shear_n``, ``moment_nm`` (nt, n_cuts); ``acceleration`` (nt, nx) [m/s^2].
    """
    if initial_state not in ("periodic", "rest"):
        raise ValueError(f"initial_state = {initial_state!r}: expected 'periodic' or 'rest'")
    if initial_state == "periodic" and not period_s:
        raise ValueError("initial_state = 'periodic' needs the load period period_s")
    forces = modal_forces(load_n_m, shapes, width_m)
    y0 = np.zeros((shapes.shape[0], 2))
    elastic = np.flatnonzero(np.asarray(omega_rad_s) > 0)
    if initial_state == "periodic" and elastic.size:
        y0[elastic] = periodic_initial_states(t_s, forces[:, elastic], period_s, omega_rad_s=np.asarray(omega_rad_s)[elastic],
                                              zeta=np.asarray(zeta)[elastic], mass_kg=np.asarray(generalised_mass_kg)[elastic])
    q, qd, qdd = modal_responses(t_s, forces, omega_rad_s=omega_rad_s, zeta=zeta, mass_kg=generalised_mass_kg, initial_state=y0)
    accel = qdd @ shapes
    net = load_n_m - wet_mass_kg_m[None, :] * accel
    shear, moment = loads_at_cuts(x_m - width_m / 2, x_m + width_m / 2, net, x_cuts_m)
    return {"q": q, "q_dot": qd, "q_ddot": qdd, "modal_force": forces, "shear_n": shear, "moment_nm": moment, "acceleration": accel}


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
