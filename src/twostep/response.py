"""The linear response of one regular-wave case: complex amplitudes and their time histories.

Step 1 of the two-step method gives, for a regular wave of amplitude A and encounter frequency
omega_e, every response as a complex amplitude Q per unit wave amplitude (phase referred to the
wave crest at the AP). Its time history on the case's time axis is

.. math:: Q(t) = \\mathrm{Re}\\big[Q\\,A\\,e^{i(\\omega_e t + \\theta_0)}\\big]

with theta0 the phase origin that puts t = 0 where pitch crosses zero bow-up
(:func:`phase_origin`). The linear stage writes the amplitudes (``response.csv``) and the case's
scalars (``case.csv``); the slamming and superposition stages rebuild the histories they need
from them with :func:`harmonic_history`, the same arithmetic as the linear stage's, so that the
histories agree to the last bit.
"""

from __future__ import annotations

import numpy as np


def harmonic_history(amplitude, wave_amplitude_m: float, omega_e_rad_s: float, phase_origin_rad: float, t_s) -> np.ndarray:
    """Time histories Re[Q A exp(i(omega_e t + theta0))] of complex amplitudes Q.

    Parameters
    ----------
    amplitude : complex array_like, shape (...)
        Complex amplitudes per unit wave amplitude.
    wave_amplitude_m : float
        Wave amplitude A = H/2 [m].
    omega_e_rad_s : float
        Encounter frequency [rad/s].
    phase_origin_rad : float
        Phase origin theta0 [rad].
    t_s : array_like, shape (nt,)
        Times [s].

    Returns
    -------
    ndarray, shape (..., nt)
        The histories, in the unit of Q times metres of wave amplitude.
    """
    rot = np.exp(1j * (omega_e_rad_s * np.asarray(t_s, float) + phase_origin_rad))
    return np.real(np.asarray(amplitude)[..., None] * wave_amplitude_m * rot)


def time_axis(n_samples: int, time_step_s: float) -> np.ndarray:
    """The case's times k dt, k = 0 .. n_samples - 1 [s]."""
    return np.arange(int(n_samples)) * float(time_step_s)
