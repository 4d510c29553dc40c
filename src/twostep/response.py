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

from dataclasses import dataclass
from typing import Mapping

import numpy as np

from twostep import waves as _waves
from twostep.quantities import ITEMS, STATIONS, VBM_STATIONS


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


def sample_count(omega_e_rad_s: float, n_periods: int, time_step_s: float) -> int:
    """Number of samples of a case's time axis: t = 0, dt, ... up to ``n_periods`` encounter periods.

    Parameters
    ----------
    omega_e_rad_s : float
        Encounter frequency [rad/s].
    n_periods : int
        Encounter periods covered (``linear.n_periods``), at least 1.
    time_step_s : float
        Time step (``linear.time_step_s``) [s], > 0.

    Returns
    -------
    int
        floor(n_periods T_e / dt) + 1, with T_e = 2 pi / omega_e (a last sample within 1e-9 dt of
        the end counts); :func:`time_axis` gives the times.
    """
    if time_step_s <= 0 or not np.isfinite(time_step_s):
        raise ValueError(f"linear.time_step_s = {time_step_s!r}: expected a value > 0 [s]")
    if n_periods < 1:
        raise ValueError(f"linear.n_periods = {n_periods!r}: expected at least 1")
    duration = n_periods * 2 * np.pi / omega_e_rad_s
    return int(np.floor(duration / time_step_s + 1e-9)) + 1


def phase_origin(pitch: complex) -> float:
    """Phase theta0 [rad] such that pitch(t) = Re[P e^{i(omega_e t + theta0)}] crosses zero bow-up at t = 0.

    Pitch is positive bow-down, so the bow-up crossing is pitch decreasing through zero:
    P e^{i theta0} = i |P|, i.e. pitch(t) = -|P| A sin(omega_e t).

    Parameters
    ----------
    pitch : complex
        Complex pitch amplitude per unit wave amplitude [rad/m].
    """
    return float(np.pi / 2 - np.angle(pitch))


# --------------------------------------------------------------------------- transfer functions
def _rows(tf: Mapping, ratio: float, quantity: str) -> np.ndarray:
    """Indices of the rows of ``quantity`` at lambda/L ``ratio`` (within 1e-9 relative), in table order."""
    mask = (np.abs(np.asarray(tf["wavelength_over_length"], float) - ratio) <= 1e-9 * ratio) & (
        np.asarray(tf["quantity"]) == quantity
    )
    return np.flatnonzero(mask)


def transfer_function(tf: Mapping, wavelength_over_length: float, quantity: str, x_m=None):
    """Complex amplitude per unit wave amplitude of a quantity, read from the transfer-function table.

    Parameters
    ----------
    tf : mapping of str to array
        The columns of the ``transfer_functions`` table (``io.read_table``).
    wavelength_over_length : float
        lambda/L [-]; must be one of the table's wavelengths (the case wavelengths are, exactly).
    quantity : str
        heave, pitch, relative_motion, vertical_acceleration, shear_force or bending_moment.
    x_m : array_like, optional
        Positions from the AP [m]. Tabulated positions are returned as written; others inside the
        tabulated range are interpolated linearly in x (real and imaginary parts). ``None`` returns
        the first (for heave and pitch the only) value.

    Returns
    -------
    complex or ndarray
        Q with Q(t) = Re[Q A e^{i omega_e t}], phase referred to the wave crest at the AP, in the
        unit of the table's unit column.

    Raises
    ------
    ValueError
        If the wavelength or quantity is not in the table, or a position lies outside its range.
    """
    ratio = float(wavelength_over_length)
    rows = _rows(tf, ratio, quantity)
    if rows.size == 0:
        raise ValueError(
            f"transfer functions: no {quantity!r} at wavelength_over_length {ratio!r}; the grid must "
            "include every case wavelength (rerun the transfer_functions rule)"
        )
    xs = np.asarray(tf["x_m"], float)[rows]
    order = np.argsort(xs, kind="stable")
    rows, xs = rows[order], xs[order]
    val = np.asarray(tf["amplitude"])[rows] * np.exp(1j * np.radians(np.asarray(tf["phase_deg"])[rows]))
    if x_m is None:
        return complex(val[0])
    x = np.atleast_1d(np.asarray(x_m, dtype=float))
    tol = 1e-6 * max(1.0, float(np.max(np.abs(xs))))
    bad = (x < xs[0] - tol) | (x > xs[-1] + tol)
    if np.any(bad):
        raise ValueError(
            f"transfer functions: {quantity!r} at x_m = {x[bad][0]!r} lies outside the tabulated range "
            f"[{xs[0]}, {xs[-1]}] m"
        )
    out = np.interp(x, xs, val.real) + 1j * np.interp(x, xs, val.imag)
    exact = np.abs(xs[None, :] - x[:, None]) <= tol
    hit = exact.any(axis=1)
    out[hit] = val[np.argmax(exact[hit], axis=1)]
    return out


def tabulated_positions(tf: Mapping, wavelength_over_length: float, quantity: str) -> np.ndarray:
    """Positions from the AP [m] at which ``quantity`` is tabulated at lambda/L, increasing."""
    rows = _rows(tf, float(wavelength_over_length), quantity)
    return np.sort(np.asarray(tf["x_m"], float)[rows], kind="stable")


# --------------------------------------------------------------------------- the case
@dataclass(frozen=True)
class CaseResponse:
    """Complex amplitudes per unit wave amplitude of one regular-wave case, from the transfer functions.

    Attributes
    ----------
    wavelength_m, height_m : float
        Wavelength and wave height H [m].
    wave_number_rad_m, omega_rad_s, omega_e_rad_s : float
        Wave number [rad/m], wave and encounter frequency [rad/s].
    speed_m_s, x_g_m, length_m : float
        Forward speed [m/s], centre of gravity from the AP [m], Lpp [m].
    heave, pitch : complex
        Heave at the CG [m/m] and pitch, bow-down [rad/m].
    vbm : dict
        Station name of :data:`twostep.quantities.STATIONS` -> bending moment, hogging + [N m/m].
    """

    wavelength_m: float
    height_m: float
    wave_number_rad_m: float
    omega_rad_s: float
    omega_e_rad_s: float
    speed_m_s: float
    x_g_m: float
    length_m: float
    heave: complex
    pitch: complex
    vbm: dict

    @property
    def wave_amplitude_m(self) -> float:
        """Wave amplitude A = H/2 [m]."""
        return self.height_m / 2.0

    def displacement(self, x):
        """Vertical displacement s = eta3 - (x - x_G) eta5 of the hull at x [m/m]."""
        return self.heave - (np.asarray(x, float) - self.x_g_m) * self.pitch

    def wave(self, x):
        """Incident-wave elevation exp(i k x) at x [m/m]."""
        return np.exp(1j * self.wave_number_rad_m * np.asarray(x, float))

    def relative_motion(self, x):
        """Relative motion r = s - zeta at x, positive when the hull rises [m/m]."""
        return self.displacement(x) - self.wave(x)

    def relative_velocity(self, x):
        """Dr/Dt = i omega_e s + U eta5 - i omega zeta at x (``StripSolution.relative_velocity``) [(m/s)/m]."""
        return (1j * self.omega_e_rad_s * self.displacement(x) + self.speed_m_s * self.pitch
                - 1j * self.omega_rad_s * self.wave(x))

    def acceleration(self, x):
        """Vertical acceleration -omega_e^2 s at x [(m/s^2)/m]."""
        return -self.omega_e_rad_s**2 * self.displacement(x)


def case_response(
    tf: Mapping, *, wavelength_over_length: float, height_m: float, length_m: float, speed_m_s: float
) -> CaseResponse:
    """Complex amplitudes of a wave case read from the transfer-function table.

    Parameters
    ----------
    tf : mapping of str to array
        The columns of the ``transfer_functions`` table.
    wavelength_over_length : float
        lambda/L of the case [-], one of the table's wavelengths.
    height_m : float
        Wave height H [m].
    length_m : float
        Lpp [m].
    speed_m_s : float
        Forward speed U [m/s]; the table's encounter frequency must be that of this speed.

    Raises
    ------
    ValueError
        If the wavelength is not in the table or the table was made for another speed.
    """
    L = float(length_m)
    ratio = float(wavelength_over_length)
    lam = ratio * L
    U = float(speed_m_s)
    heave_rows = _rows(tf, ratio, "heave")
    if heave_rows.size == 0:
        transfer_function(tf, ratio, "heave")
    we_table = float(np.asarray(tf["encounter_omega_rad_s"])[heave_rows[0]])
    we = float(_waves.encounter_frequency(lam, U))
    if abs(we_table - we) > 1e-6 * we:
        raise ValueError(
            f"transfer functions: encounter frequency {we_table} rad/s at lambda/L {ratio} differs from "
            f"{we} rad/s at the speed {U} m/s (speed.froude_number); rerun transfer_functions"
        )
    vbm = {name: complex(transfer_function(tf, ratio, "bending_moment", [f * L])[0]) for name, f in STATIONS.items()}
    return CaseResponse(
        wavelength_m=lam,
        height_m=float(height_m),
        wave_number_rad_m=float(_waves.wave_number(lam)),
        omega_rad_s=float(_waves.wave_frequency(lam)),
        omega_e_rad_s=we,
        speed_m_s=U,
        x_g_m=float(np.asarray(tf["x_m"])[heave_rows[0]]),
        length_m=L,
        heave=transfer_function(tf, ratio, "heave"),
        pitch=transfer_function(tf, ratio, "pitch"),
        vbm=vbm,
    )


def double_amplitudes(resp: CaseResponse) -> dict[str, float]:
    """The Table 3 items of the linear response as double amplitudes 2 A |Q|, in the units of ITEMS.

    Parameters
    ----------
    resp : CaseResponse

    Returns
    -------
    dict
        Item of :data:`twostep.quantities.ITEMS` (in its order) -> double amplitude: pitch [deg],
        relative motion at FP and AP [m], vertical acceleration at FP and AP [m/s^2], bending
        moment at SS7.5, SS5, SS2 [kN m].

    References
    ----------
    .. [1] Watanabe, I., Guedes Soares, C., 1999. Comparative study on the time-domain analysis of
       non-linear ship motions and loads. Marine Structures 12(3), 153-170, Table 3.
    """
    da = 2.0 * resp.wave_amplitude_m
    L = resp.length_m
    x_fp, x_ap = L, 0.0
    values = {
        "PITCH": np.degrees(da * abs(resp.pitch)),
        "RwFP": da * abs(resp.relative_motion(x_fp)),
        "RwAP": da * abs(resp.relative_motion(x_ap)),
        "VaFP": da * abs(resp.acceleration(x_fp)),
        "VaAP": da * abs(resp.acceleration(x_ap)),
    }
    for item, station in VBM_STATIONS.items():
        values[item] = da * abs(resp.vbm[station]) / 1e3
    return {item: float(values[item]) for item in ITEMS}
