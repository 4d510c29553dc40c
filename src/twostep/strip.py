"""Linear strip theory for heave and pitch in regular head waves, with the sectional loads.

Step 1 of the two-step (IST2) method: the rigid-body heave and pitch of the ship advancing at
speed U in regular head waves, the relative motion of every section to the water, the vertical
accelerations and the wave-frequency vertical shear force and bending moment. Pure numpy: the
``transfer_functions`` stage (:mod:`twostep.stages.transfer_functions`) reads the tables, solves
and writes them; the response of one wave case is :mod:`twostep.response`.

Conventions (DESIGN.md)
-----------------------
x from the AP positive forward, z up; heave eta3 positive up, pitch eta5 positive bow-down;
the vertical displacement of the section at x is s = eta3 - (x - x_G) eta5; the incident wave is
zeta = A cos(omega_e t + k x); the relative motion r = s - zeta is positive when the hull rises
relative to the water. Complex amplitudes Q per unit wave amplitude mean Q(t) = Re[Q A e^{i omega_e t}]
(phase referred to the wave crest at the AP at t = 0). Bending moment hogging positive; shear force
= net upward external load on the part of the hull forward of the cut. SI units inside.

Two formulations of the sectional hydrodynamic force (per unit length, upward) are offered, both
with the sectional added mass m' = a33(omega_e) and damping N' = b33(omega_e):

``relative_motion`` (default; Gerritsma & Beukelman 1967, as IST2)::

    F' = -D/Dt[m' Dr*/Dt] - N' Dr*/Dt - rho g b r*,      D/Dt = d/dt - U d/dx

``stf`` (Salvesen, Tuck & Faltinsen 1970, Froude-Krylov plus diffraction)::

    F' = -D/Dt[(m' - i N'/omega_e) Dr*/Dt] - rho g b r*

with r* = s - zeta* and zeta* = e^{-k T*} zeta the wave at the equivalent depth T* = area/breadth
when ``smith_correction`` is on (zeta* = zeta otherwise). In ``stf`` the wave part of
-D/Dt[...] is the sectional diffraction force and rho g b zeta* the Froude-Krylov force.

Discretisation: one value per strip, uniform over the strip's width, and every integral is the
strip sum (value x width). The streamwise derivative d/dx of m' Dr/Dt is taken in conservative
form, as the difference of its values at the strip boundaries (linearly interpolated between
strip centres, zero at both ends: closed ends, no transom terms). The equations of motion are
the sums of the same distributed loads that give the sectional loads, so the shear force and
bending moment left over at the far (aft) end vanish to rounding error.

Notes
-----
Derivation checks (done for this module, and pinned by ``tests/test_strip.py``):

* Integrating the ``relative_motion`` force over a closed hull gives the coefficients of
  METHODS.md §2.3 exactly: A35 = A53 = -int x m', B35 = -int x N' + U int m',
  B53 = -int x N' - U int m', C35 = -rho g int x b + U int N',
  C55 = rho g int x^2 b - U int x N' - U^2 int m' (x from the CG).
* The ``stf`` force is the same with N' moved inside D/Dt. Integrated it gives the STF (1970) table
  of METHODS.md §2.2 without transom terms (A35/A53 = -int x a33 -/+ (U/omega_e^2) B33,
  A55 = int x^2 a33 + (U^2/omega_e^2) A33, B55 = int x^2 b33 + (U^2/omega_e^2) B33), and its
  wave part gives the diffraction force F3_D = int i omega_e (a33 - i b33/omega_e) i omega zeta* dx
  and F5_D = -int x(...) dx - (U/(i omega_e)) F3_D, i.e. STF's h3 with the wave's orbital velocity
  taken at the equivalent depth over the whole section (the 2-D potential itself is not
  available, only its integrals a33 and b33).
* Long waves: the ship follows the surface (r -> 0); short waves: the response vanishes.

The pitch restoring is the strip sum rho g int b x^2 dx (3 % above rho g V GM_L for the S175): the
rho g V (KB - KG) part comes from the tilt of weight and buoyancy, a longitudinal load that a
vertical sectional-load model does not carry; using the strip form keeps the loads in equilibrium.
The Smith option takes the equivalent depth as the mean draught T* = area/breadth.

References
----------
.. [1] Gerritsma, J., Beukelman, W., 1967. Analysis of the modified strip theory for the
   calculation of ship motions and wave bending moments. Int. Shipbuilding Progress 14(156).
.. [2] Salvesen, N., Tuck, E.O., Faltinsen, O., 1970. Ship motions and sea loads. Trans. SNAME 78.
.. [3] Journee, J.M.J., Massie, W.W., 2001. Offshore Hydromechanics. TU Delft, ch. 8.
.. [4] Ramos, J., Guedes Soares, C., 1998. Vibratory response of ship hulls to wave impact
   loads. Int. Shipbuilding Progress 45(441), 71-87.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping

import numpy as np

from twostep import GRAVITY_M_S2
from twostep import waves as _waves
from twostep.quantities import STATIONS
from twostep.strips import Strips

FORMULATIONS = ("relative_motion", "stf")

#: Units of the transfer functions (amplitude per unit wave amplitude).
UNITS = {
    "heave": "m/m",
    "pitch": "rad/m",
    "relative_motion": "m/m",
    "vertical_acceleration": "m/s^2/m",
    "shear_force": "N/m",
    "bending_moment": "N m/m",
}


# --------------------------------------------------------------------------- hull model
@dataclass(frozen=True)
class StripHull:
    """The strip model of the hull (:class:`twostep.strips.Strips`) with its mass and sectional coefficients.

    Attributes
    ----------
    strips : Strips
        The strips, aft to fore, contiguous; ``x_m``, ``x_aft_m``, ``x_fore_m``, ``width_m``,
        ``breadth_m`` and ``area_m2`` of the hull are theirs.
    mass_kg_m : ndarray
        Mass per unit length of every strip [kg/m].
    omega_rad_s : ndarray
        Frequency grid of the sectional coefficients, increasing [rad/s].
    a33_kg_m, b33_kg_m_s : ndarray
        Sectional heave added mass [kg/m] and damping [kg/(m s)], shape (n_omega, n_strip).
    length_m : float
        Length between perpendiculars [m].
    water_density_kg_m3 : float
        Water density [kg/m^3].
    """

    strips: Strips
    mass_kg_m: np.ndarray
    omega_rad_s: np.ndarray
    a33_kg_m: np.ndarray
    b33_kg_m_s: np.ndarray
    length_m: float
    water_density_kg_m3: float

    @property
    def x_m(self) -> np.ndarray:
        """Strip centres from the AP [m]."""
        return self.strips.x_m

    @property
    def x_aft_m(self) -> np.ndarray:
        """Aft strip boundaries [m]."""
        return self.strips.x_aft_m

    @property
    def x_fore_m(self) -> np.ndarray:
        """Forward strip boundaries [m]."""
        return self.strips.x_fore_m

    @property
    def width_m(self) -> np.ndarray:
        """Strip widths [m]."""
        return self.strips.width_m

    @property
    def breadth_m(self) -> np.ndarray:
        """Waterline breadth at the design draught [m]."""
        return self.strips.breadth_m

    @property
    def area_m2(self) -> np.ndarray:
        """Submerged section area [m^2]."""
        return self.strips.area_m2

    @property
    def mass_kg(self) -> float:
        """Total mass, strip sum [kg]."""
        return float(np.sum(self.mass_kg_m * self.width_m))

    @property
    def x_g_m(self) -> float:
        """Longitudinal centre of gravity from the AP, strip sum [m]."""
        return float(np.sum(self.mass_kg_m * self.x_m * self.width_m) / self.mass_kg)

    @property
    def pitch_gyradius_m(self) -> float:
        """Pitch radius of gyration about the CG, strip sum of m (x - x_G)^2 [m]."""
        xi = self.x_m - self.x_g_m
        return float(np.sqrt(np.sum(self.mass_kg_m * xi**2 * self.width_m) / self.mass_kg))

    @property
    def equivalent_depth_m(self) -> np.ndarray:
        """Equivalent depth of the wave pressure, the mean draught area/breadth [m] (0 if b = 0)."""
        b = self.breadth_m
        return np.where(b > 0, self.area_m2 / np.where(b > 0, b, 1.0), 0.0)


def _strip_positions(strips: Strips, table_strips, name: str) -> np.ndarray:
    """Position in ``strips`` of every row's strip number, -1 for a strip the hull does not have."""
    where = {int(s): i for i, s in enumerate(strips.strip)}
    try:
        ids = np.asarray(table_strips).astype(int)
    except (TypeError, ValueError):
        raise ValueError(f"{name}: the strip column holds non-integer values; expected strip numbers") from None
    return np.array([where.get(int(s), -1) for s in ids], dtype=int)


def _strip_mass(strips: Strips, mass: Mapping, length_m: float) -> np.ndarray:
    """Mass per unit length of every strip from the mass table (strip, x_m, mass_kg_m) [kg/m]."""
    j = _strip_positions(strips, mass["strip"], "mass")
    out = np.full(len(strips), np.nan)
    x = np.full(len(strips), np.nan)
    keep = j >= 0
    out[j[keep]] = np.asarray(mass["mass_kg_m"], float)[keep]
    x[j[keep]] = np.asarray(mass["x_m"], float)[keep]
    missing = np.isnan(out)
    if missing.any():
        raise ValueError(f"mass: no mass_kg_m for strip(s) {list(strips.strip[missing])}")
    if np.any(np.abs(x - strips.x_m) > 1e-6 * length_m):
        raise ValueError("mass: the strip positions x_m differ from those of the sections")
    return out


def _coefficient_grid(strips: Strips, coefficients: Mapping) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The long sectional-coefficient table as a frequency grid and (n_omega, n_strip) arrays."""
    om = np.asarray(coefficients["omega_rad_s"], float)
    j = _strip_positions(strips, coefficients["strip"], "sectional_coefficients")
    keep = j >= 0
    omega = np.unique(om[keep])
    i = np.searchsorted(omega, om[keep])[::-1]  # reversed: the first row of a duplicate wins
    a = np.full((omega.size, len(strips)), np.nan)
    b = np.full((omega.size, len(strips)), np.nan)
    a[i, j[keep][::-1]] = np.asarray(coefficients["a33_kg_m"], float)[keep][::-1]
    b[i, j[keep][::-1]] = np.asarray(coefficients["b33_kg_m_s"], float)[keep][::-1]
    if np.isnan(a).any() or np.isnan(b).any():
        raise ValueError(
            "sectional_coefficients: a33_kg_m or b33_kg_m_s missing for some strip and frequency; "
            f"expected every strip of the sections ({len(strips)}) at every frequency"
        )
    if omega.size < 2:
        raise ValueError(f"sectional_coefficients: {omega.size} frequency; expected at least 2")
    return omega, a, b


def strip_hull(
    strips: Strips,
    mass: Mapping,
    coefficients: Mapping,
    *,
    length_m: float,
    water_density_kg_m3: float,
) -> StripHull:
    """Assemble the strip model from the strips, the mass table and the sectional coefficients.

    Parameters
    ----------
    strips : Strips
        The strips of ``results/hull/sections.csv`` (:meth:`twostep.strips.Strips.from_columns`).
    mass : mapping of str to array
        The ``mass`` table: strip, x_m, mass_kg_m [kg/m].
    coefficients : mapping of str to array
        The ``sectional_coefficients`` table (long): strip, omega_rad_s [rad/s], a33_kg_m [kg/m],
        b33_kg_m_s [kg/(m s)].
    length_m : float
        Lpp [m].
    water_density_kg_m3 : float
        Water density [kg/m^3].

    Raises
    ------
    ValueError
        If the tables do not hold the same strips, a strip position differs, or a coefficient is
        missing for a strip and frequency.
    """
    omega, a, b = _coefficient_grid(strips, coefficients)
    return StripHull(
        strips=strips,
        mass_kg_m=_strip_mass(strips, mass, length_m),
        omega_rad_s=omega,
        a33_kg_m=a,
        b33_kg_m_s=b,
        length_m=float(length_m),
        water_density_kg_m3=float(water_density_kg_m3),
    )


def sectional_coefficients(hull: StripHull, omega_rad_s) -> tuple[np.ndarray, np.ndarray]:
    """Sectional added mass and damping at the given frequencies, by linear interpolation.

    Parameters
    ----------
    hull : StripHull
    omega_rad_s : array_like
        Frequencies, shape (n,) [rad/s]; each inside the coefficient grid.

    Returns
    -------
    a33 : ndarray
        Added mass per unit length, shape (n, n_strip) [kg/m].
    b33 : ndarray
        Damping per unit length, shape (n, n_strip) [kg/(m s)].

    Raises
    ------
    ValueError
        If a frequency lies outside the grid of the sectional coefficients.
    """
    w = np.atleast_1d(np.asarray(omega_rad_s, dtype=float))
    grid = hull.omega_rad_s
    lo, hi = grid[0], grid[-1]
    out = (w < lo * (1 - 1e-12)) | (w > hi * (1 + 1e-12))
    if np.any(out):
        raise ValueError(
            f"encounter frequency {w[out][0]:.6g} rad/s lies outside the frequency grid of the "
            f"sectional coefficients [{lo:.6g}, {hi:.6g}] rad/s; widen hydro.omega_min_rad_s / "
            "hydro.omega_max_rad_s"
        )
    w = np.clip(w, lo, hi)
    i = np.clip(np.searchsorted(grid, w) - 1, 0, grid.size - 2)
    t = ((w - grid[i]) / (grid[i + 1] - grid[i]))[:, None]
    a = (1 - t) * hull.a33_kg_m[i] + t * hull.a33_kg_m[i + 1]
    b = (1 - t) * hull.b33_kg_m_s[i] + t * hull.b33_kg_m_s[i + 1]
    return a, b


# --------------------------------------------------------------------------- solution
def _row(x_m) -> np.ndarray:
    """Positions as a (1, n_x) row [m]."""
    return np.atleast_1d(np.asarray(x_m, dtype=float))[None, :]


@dataclass(frozen=True)
class StripSolution:
    """Heave, pitch and distributed loads per unit wave amplitude over a set of wavelengths.

    Complex amplitudes per unit wave amplitude: Q(t) = Re[Q A exp(i omega_e t)], the incident wave
    being zeta = Re[A exp(i(omega_e t + k x))].

    Attributes
    ----------
    hull : StripHull
    wavelength_m, wave_number_rad_m, omega_rad_s, omega_e_rad_s : ndarray
        Wavelength [m], wave number [rad/m], wave frequency and encounter frequency [rad/s], (n,).
    speed_m_s, formulation, smith_correction : float, str, bool
        Forward speed [m/s] and the options of :func:`solve`.
    heave, pitch : ndarray
        Heave at the CG [m/m] and pitch, bow-down [rad/m], per unit wave amplitude, (n,) complex.
    load_per_length : ndarray
        Net vertical load on the hull per unit length (hydrodynamic, hydrostatic and wave forces
        minus the inertia of the mass), per unit wave amplitude, (n, n_strip) complex [N/m/m].
    impedance : ndarray
        K with K [eta3, eta5] = excitation: -omega_e^2 (M + A) + i omega_e B + C of the strip sums,
        rows heave force and pitch moment, (n, 2, 2) complex [N/m, N/rad; N m/m, N m/rad].
    excitation : ndarray
        Wave exciting heave force [N/m] and pitch moment (bow-down positive) [N m/m] on the
        restrained ship per unit wave amplitude, (n, 2) complex.
    """

    hull: StripHull
    wavelength_m: np.ndarray
    wave_number_rad_m: np.ndarray
    omega_rad_s: np.ndarray
    omega_e_rad_s: np.ndarray
    speed_m_s: float
    formulation: str
    smith_correction: bool
    heave: np.ndarray
    pitch: np.ndarray
    load_per_length: np.ndarray
    impedance: np.ndarray
    excitation: np.ndarray

    def displacement(self, x_m) -> np.ndarray:
        """Vertical displacement s = eta3 - (x - x_G) eta5 of the hull at x, (n, n_x) [m/m]."""
        xi = _row(x_m) - self.hull.x_g_m
        return self.heave[:, None] - xi * self.pitch[:, None]

    def wave(self, x_m) -> np.ndarray:
        """Incident-wave elevation exp(i k x) at x, (n, n_x) [m/m]."""
        return np.exp(1j * self.wave_number_rad_m[:, None] * _row(x_m))

    def relative_motion(self, x_m) -> np.ndarray:
        """Relative motion r = s - zeta at x, positive when the hull rises, (n, n_x) [m/m]."""
        return self.displacement(x_m) - self.wave(x_m)

    def relative_velocity(self, x_m) -> np.ndarray:
        """Substantial derivative Dr/Dt = dr/dt - U dr/dx at x, (n, n_x) [(m/s)/m].

        Dr/Dt = i omega_e s + U eta5 - i omega zeta (the wave seen by a water particle changes
        at the absolute frequency omega).
        """
        we = self.omega_e_rad_s[:, None]
        return (
            1j * we * self.displacement(x_m)
            + self.speed_m_s * self.pitch[:, None]
            - 1j * self.omega_rad_s[:, None] * self.wave(x_m)
        )

    def acceleration(self, x_m) -> np.ndarray:
        """Vertical acceleration of the hull at x, -omega_e^2 s, (n, n_x) [(m/s^2)/m]."""
        return -self.omega_e_rad_s[:, None] ** 2 * self.displacement(x_m)

    def sectional_loads(self, x_cut_m) -> tuple[np.ndarray, np.ndarray]:
        """Vertical shear force (n, n_cut) [N/m] and bending moment (n, n_cut) [N m/m] at the cuts.

        Per unit wave amplitude, complex; V = int_{x0}^{x_F} q dx and M = -int_{x0}^{x_F} (x - x0) q dx
        (hogging positive) over the strip loads q (:func:`loads_at_cuts`).
        """
        return sectional_loads(self.hull, self.load_per_length, x_cut_m)


def sectional_loads(hull: StripHull, load_per_length: np.ndarray, x_cut_m) -> tuple[np.ndarray, np.ndarray]:
    """Shear force and bending moment at the cuts from a load per unit length uniform per strip.

    See :func:`loads_at_cuts`; ``hull`` gives the strip boundaries.
    """
    return loads_at_cuts(hull.x_aft_m, hull.x_fore_m, load_per_length, x_cut_m)


def loads_at_cuts(x_aft_m, x_fore_m, load_per_length: np.ndarray, x_cut_m) -> tuple[np.ndarray, np.ndarray]:
    """Shear force and bending moment at cuts, by summation of a strip-wise uniform load forward of each cut.

    Parameters
    ----------
    x_aft_m, x_fore_m : array_like
        Strip boundaries [m], (n_strip,).
    load_per_length : ndarray
        Net upward load per unit length, (n, n_strip) [N/m] (complex amplitudes allowed).
    x_cut_m : array_like
        Cut positions from the AP [m], (n_cut,).

    Returns
    -------
    shear : ndarray
        V(x0) = int_{x0}^{x_F} q dx = dM/dx0, the net upward load on the hull forward of the
        cut, (n, n_cut) [N].
    moment : ndarray
        Hogging moment M(x0) = -int_{x0}^{x_F} (x - x0) q dx, (n, n_cut) [N m]: upward load
        forward of a cut bends the fore body up about it, deck in compression, sagging.

    Notes
    -----
    The part of a strip forward of the cut counts with its own length and centroid, so the
    sums are exact for a load uniform over each strip.
    """
    x0 = np.atleast_1d(np.asarray(x_cut_m, dtype=float))[:, None]
    a = np.asarray(x_aft_m, float)[None, :]
    b = np.asarray(x_fore_m, float)[None, :]
    fore = np.clip(b - x0, 0.0, None)
    start = np.clip(a - x0, 0.0, None)
    w_shear = fore - start  # length of the strip forward of the cut
    w_moment = -(fore**2 - start**2) / 2.0
    q = np.asarray(load_per_length)
    return q @ w_shear.T, q @ w_moment.T


def _boundary_divergence(hull: StripHull, flux: np.ndarray) -> np.ndarray:
    """d/dx of a strip quantity in conservative form: (f(x_fore) - f(x_aft)) / width.

    Boundary values are interpolated linearly between neighbouring strip centres; both end
    values are zero (closed ends, no transom).
    """
    x = hull.x_m
    xb = hull.x_fore_m[:-1]
    t = (xb - x[:-1]) / (x[1:] - x[:-1])
    inner = (1 - t) * flux[..., :-1] + t * flux[..., 1:]
    zero = np.zeros(flux.shape[:-1] + (1,), dtype=flux.dtype)
    fb = np.concatenate([zero, inner, zero], axis=-1)
    return (fb[..., 1:] - fb[..., :-1]) / hull.width_m


def unit_loads(
    hull: StripHull,
    wavelength_m,
    *,
    speed_m_s: float,
    formulation: str = "relative_motion",
    smith_correction: bool = False,
) -> dict[str, np.ndarray]:
    """Net load per unit length for unit heave, unit pitch and a unit-amplitude wave.

    Parameters
    ----------
    hull : StripHull
    wavelength_m : array_like
        Wavelengths, (n,) [m].
    speed_m_s : float
        Forward speed U [m/s].
    formulation : {"relative_motion", "stf"}
        Sectional-force formulation (module docstring).
    smith_correction : bool
        Wave at the equivalent depth area/breadth in the exciting terms.

    Returns
    -------
    dict
        ``heave``, ``pitch``, ``wave``: (n, n_strip) complex loads [N/m per m, per rad, per m of
        wave amplitude], each including the inertia -m s_tt of the hull's own mass; plus
        ``omega``, ``omega_e``, ``k`` (n,).

    Notes
    -----
    For each input the section moves by s and the wave at the equivalent depth is zeta*::

        r* = s - zeta*,   V = Dr*/Dt = i omega_e s + U eta5 - i omega zeta*
        F' = -i omega_e h V + U d(h V)/dx - d V - rho g b r*
        q  = F' + omega_e^2 m s

    with h = m', d = N' (``relative_motion``) or h = m' - i N'/omega_e, d = 0 (``stf``). Expanding
    with closed ends gives the coefficients of METHODS.md §2.3 (Gerritsma-Beukelman) and of STF
    (1970) without transom terms; the test suite checks both tables.
    """
    if formulation not in FORMULATIONS:
        raise ValueError(f"linear.formulation = {formulation!r}: expected one of {list(FORMULATIONS)}")
    lam = np.atleast_1d(np.asarray(wavelength_m, dtype=float))
    k = _waves.wave_number(lam)
    w0 = _waves.wave_frequency(lam)
    we = _waves.encounter_frequency(lam, speed_m_s)
    a33, b33 = sectional_coefficients(hull, we)
    U = float(speed_m_s)
    rho_g_b = hull.water_density_kg_m3 * GRAVITY_M_S2 * hull.breadth_m[None, :]
    xi = (hull.x_m - hull.x_g_m)[None, :]
    WE = we[:, None]
    if formulation == "relative_motion":
        h = a33.astype(complex)
        damping = b33
    else:
        h = a33 - 1j * b33 / WE
        damping = np.zeros_like(b33)
    if smith_correction:
        decay = np.exp(-k[:, None] * hull.equivalent_depth_m[None, :])
    else:
        decay = np.ones((lam.size, hull.x_m.size))
    zeta_star = decay * np.exp(1j * k[:, None] * hull.x_m[None, :])
    ones = np.ones_like(zeta_star)
    zeros = np.zeros_like(zeta_star)
    inputs = {
        # s, eta5 (for the U eta5 term of Ds/Dt), zeta*
        "heave": (ones, 0.0, zeros),
        "pitch": (-xi * ones, 1.0, zeros),
        "wave": (zeros, 0.0, zeta_star),
    }
    out = {}
    for name, (s, eta5, zs) in inputs.items():
        r = s - zs
        v = 1j * WE * s + U * eta5 - 1j * w0[:, None] * zs
        force = -1j * WE * h * v + U * _boundary_divergence(hull, h * v) - damping * v - rho_g_b * r
        out[name] = force + WE**2 * hull.mass_kg_m[None, :] * s
    out.update(omega=w0, omega_e=we, k=k)
    return out


def solve(
    hull: StripHull,
    wavelength_m,
    *,
    speed_m_s: float,
    formulation: str = "relative_motion",
    smith_correction: bool = False,
) -> StripSolution:
    """Heave, pitch and distributed loads of the ship in regular head waves.

    Parameters
    ----------
    hull : StripHull
        Strip model (:func:`strip_hull`).
    wavelength_m : array_like
        Wavelengths [m].
    speed_m_s : float
        Forward speed U [m/s], >= 0.
    formulation : {"relative_motion", "stf"}
        ``relative_motion``: Gerritsma-Beukelman sectional force on the relative motion (IST2);
        ``stf``: Salvesen-Tuck-Faltinsen with Froude-Krylov plus diffraction excitation.
    smith_correction : bool
        Reduce the wave in the exciting terms to its value at the equivalent depth area/breadth.

    Returns
    -------
    StripSolution

    Notes
    -----
    With q_k the loads of :func:`unit_loads`, the equations of motion are the strip sums

        sum_i q_i dx_i = 0,   sum_i -(x_i - x_G) q_i dx_i = 0

    (heave force; pitch moment bow-down positive), solved for (eta3, eta5) at every wavelength.

    References
    ----------
    .. [1] Gerritsma, J., Beukelman, W., 1967. Analysis of the modified strip theory for the
       calculation of ship motions and wave bending moments. Int. Shipbuilding Progress 14(156),
       319-337.
    .. [2] Salvesen, N., Tuck, E.O., Faltinsen, O., 1970. Ship motions and sea loads. Trans.
       SNAME 78, 250-287.
    .. [3] Journee, J.M.J., Massie, W.W., 2001. Offshore Hydromechanics. TU Delft, ch. 8.
    """
    if not np.isfinite(speed_m_s) or speed_m_s < 0:
        raise ValueError(f"speed_m_s = {speed_m_s!r}: expected a finite speed >= 0 [m/s]")
    lam = np.atleast_1d(np.asarray(wavelength_m, dtype=float))
    loads = unit_loads(hull, lam, speed_m_s=speed_m_s, formulation=formulation, smith_correction=smith_correction)
    dx = hull.width_m[None, :]
    lever = -(hull.x_m - hull.x_g_m)[None, :]

    def generalised(q):
        return np.stack([np.sum(q * dx, axis=1), np.sum(lever * q * dx, axis=1)], axis=-1)

    g = np.stack([generalised(loads["heave"]), generalised(loads["pitch"])], axis=-1)  # (n, 2eq, 2dof)
    excitation = generalised(loads["wave"])
    impedance = -g
    eta = np.linalg.solve(impedance, excitation[..., None])[..., 0]
    heave, pitch = eta[:, 0], eta[:, 1]
    q = heave[:, None] * loads["heave"] + pitch[:, None] * loads["pitch"] + loads["wave"]
    return StripSolution(
        hull=hull,
        wavelength_m=lam,
        wave_number_rad_m=loads["k"],
        omega_rad_s=loads["omega"],
        omega_e_rad_s=loads["omega_e"],
        speed_m_s=float(speed_m_s),
        formulation=formulation,
        smith_correction=bool(smith_correction),
        heave=heave,
        pitch=pitch,
        load_per_length=q,
        impedance=impedance,
        excitation=excitation,
    )


# --------------------------------------------------------------------------- outputs
def wavelength_grid(ratio_min: float, ratio_max: float, n_wavelengths: int, case_ratios=()) -> np.ndarray:
    """lambda/L of the transfer functions: the linear grid plus the case values exactly, sorted.

    Parameters
    ----------
    ratio_min, ratio_max : float
        First and last lambda/L of the uniform grid (``linear.wavelength_over_length_min/max``) [-].
    n_wavelengths : int
        Points of the uniform grid (``linear.n_wavelengths``).
    case_ratios : iterable of float
        lambda/L of the wave cases; a grid point within 1e-9 (relative) of one is replaced by it.

    Returns
    -------
    ndarray
        lambda/L, increasing [-].
    """
    lo = float(ratio_min)
    hi = float(ratio_max)
    n = int(n_wavelengths)
    if not (0 < lo < hi):
        raise ValueError(
            f"linear.wavelength_over_length_min = {lo!r}, _max = {hi!r}: expected 0 < min < max"
        )
    if n < 2:
        raise ValueError(f"linear.n_wavelengths = {n!r}: expected at least 2")
    grid = np.linspace(lo, hi, n)
    cases = np.array(sorted({float(c) for c in case_ratios}), dtype=float)
    keep = [g for g in grid if not np.any(np.abs(cases - g) <= 1e-9 * g)]
    return np.array(sorted(list(keep) + list(cases)))


def output_positions(hull: StripHull) -> dict[str, np.ndarray]:
    """Positions of the tabulated outputs [m]: relative motion, accelerations, cuts."""
    L = hull.length_m
    rel = np.unique(np.concatenate([[0.0, L], hull.x_m]))
    acc = np.array([0.0, 0.5 * L, L])
    bounds = hull.strips.edges_m
    stations = np.array([f * L for f in STATIONS.values()])
    cuts = np.concatenate([bounds, stations])
    cuts = np.unique(np.round(cuts, 9))
    return {"relative_motion": rel, "vertical_acceleration": acc, "cuts": cuts}


def closure_residuals(sol: StripSolution) -> dict[str, np.ndarray]:
    """Shear and moment left at the aft end, relative to their peaks along the hull, per wavelength."""
    pos = output_positions(sol.hull)
    shear, moment = sol.sectional_loads(pos["cuts"])
    aft = int(np.argmin(pos["cuts"]))
    return {
        "shear": np.abs(shear[:, aft]) / np.max(np.abs(shear), axis=1),
        "moment": np.abs(moment[:, aft]) / np.max(np.abs(moment), axis=1),
    }


def still_water_bending_moment(hull: StripHull, x_cut_m) -> np.ndarray:
    """Still-water hogging moment from weight and buoyancy at the design draught [N m].

    Not part of the wave-induced values (DESIGN.md); logged by the transfer-function stage.
    """
    q = GRAVITY_M_S2 * (hull.water_density_kg_m3 * hull.area_m2 - hull.mass_kg_m)
    return sectional_loads(hull, q[None, :], x_cut_m)[1][0]
