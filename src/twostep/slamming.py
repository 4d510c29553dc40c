"""Slam detection and impact loads from the relative motion of the bow sections.

The second step of the two-step method (IST2, Ramos & Guedes Soares 1998) starts here: the
linear relative motion of every forebody strip gives its immersion history; entry phases are
detected and turned into impact forces per unit length, bottom slamming and momentum
(bow-flare) slamming, which the whipping stage applies to the flexible hull girder.

Immersion history
-----------------
For every strip with ``x >= forebody_from_x_over_l * L`` the local draught (immersion of the
keel) and its rate are

.. math:: d(x, t) = T(x) - c_{sw}\\, r(x, t), \\qquad
          \\dot d(x, t) = -c_{sw}\\, \\frac{Dr}{Dt}(x, t)

with T(x) the strip's draught at rest (``sections.csv`` ``draught_m``), r the linear relative
motion (positive when the hull rises relative to the water), Dr/Dt its substantial derivative
(rebuilt from the complex amplitudes of ``response.csv`` by the stage; the rate at which the
water passing the 2-D section sees it move)
and :math:`c_{sw}` the dynamic swell-up factor (``swell_up_factor``; 1, the default, is
off). A section *enters* the water while :math:`\\dot d > 0`; the keel has *emerged* while
d < 0; the water is *above the deck* while d exceeds the deck immersion (the top of the
strip's impact added-mass table).

Forces (``slam_loads.csv``), upward on the hull, zero while the section leaves the water
-------------------------------------------------------------------------------------
One force law acts at each immersion, whatever the entry speed: the threshold of a slam decides
what is counted and reported as a slam, not which physics acts.

* **Bottom region**, :math:`0 < d < h_b`, :math:`h_b = ` ``bottom_height_over_draught``
  :math:`\\cdot T(x)`, while entering (:math:`\\dot d > 0`), column ``f_bottom_kn_m``; the force
  law is ``bottom_model``:

  - ``von_karman`` (default) and ``wagner``: the wedge force of :func:`wedge_impact_force`
    with the local deadrise of the section near the keel (:func:`local_deadrise`);
  - ``ochi_motter``: the pressure :math:`p = \\tfrac12\\rho k_0 \\dot d^2` of Ochi & Motter
    (1973) over the wetted breadth of the contour (:func:`pressure_impact_force`);
  - ``none``: the momentum force of the section's own added-mass table (below).

  Every force there is at most the wedge force at ``min_deadrise_deg`` (Wagner's for
  ``wagner``, von Kármán's for the others; :func:`deadrise_bound_force`): near a flat keel
  the 2-D added mass of the section rises to the flat-plate value of its whole bottom within
  centimetres, so
  :math:`\\partial m_\\infty/\\partial d` has no finite limit at d = 0, while air cushioning and
  the hull's elasticity limit real flat-bottom impacts (Faltinsen 1990, §9.2). Before this bound
  acted everywhere, an entry slower than the threshold took the momentum force of the flat-plate
  table and could load the hull more than a counted slam.
* **Above the bottom region**, :math:`h_b \\le d <` deck, while entering, column
  ``f_momentum_kn_m`` (if ``momentum_slamming``): the momentum (bow-flare) force
  :math:`f_m = (\\partial m_\\infty/\\partial d)\\,\\dot d^2` (:func:`momentum_impact_force`), with
  :math:`m_\\infty(x, d)` the infinite-frequency added mass of the section immersed to d
  (``impact_added_mass.csv``), its slope taken from the secants of the table's intervals (so
  that the force does not depend on the table's spacing). Above the deck
  :math:`m_\\infty` is held at its deck value, :math:`\\partial m_\\infty/\\partial d = 0`: linear
  relative motions in steep waves carry the bow water level above the deck, where the section
  (and the method) ends; green water is outside the method, and ``time_above_deck_s`` in the
  events file shows when it matters. A negative slope (tumblehome) gives no force.

Events (``slam_events.csv``), one per force pulse
-------------------------------------------------
* ``bottom``, a **bottom slam** (Ochi 1964): a bottom-region pulse that starts with the emerged
  keel re-entering (d crossing 0 upwards) at a rate above the threshold
  :math:`v^* = c_v \\sqrt{g L}`, :math:`c_v` = 0.093 by default (12 ft/s on the 520 ft Mariner,
  Froude-scaled; 3.85 m/s for the S175). The rate tested is the one Ochi measured: the
  relative velocity between the bow and the water surface at a fixed point of the ship,
  :math:`-c_{sw}\\,\\partial r/\\partial t` (``threshold_rate_m_s``); the forces use the rate at
  which the water passing the 2-D section sees it move, :math:`Dd/Dt = -c_{sw} Dr/Dt`, about
  10 % lower at the bow of the S175 at Fn 0.25.
* ``bottom_entry``: any other bottom-region pulse (a slower re-entry, or an entry that starts
  with the keel already wet); the same force law, not counted as a slam.
* ``momentum``: the pulses above the bottom region during one entry phase (a maximal interval
  with :math:`\\dot d > 0`).

Double counting with the linear step
------------------------------------
The relative-motion strip theory of step 1 contains the radiation force
:math:`-D/Dt[m'(x)\\, Dr/Dt]` with m' the added mass of the section at its still-water
draught. Written for the immersion d, the full momentum force of the section is

.. math:: \\frac{D}{Dt}\\Big[m_\\infty(x,d)\\,\\frac{Dd}{Dt}\\Big]
          = m_\\infty \\frac{D^2 d}{Dt^2}
          + \\frac{\\partial m_\\infty}{\\partial d}\\Big(\\frac{Dd}{Dt}\\Big)^2
          - U \\frac{\\partial m_\\infty}{\\partial x}\\frac{Dd}{Dt}.

The first and last terms, with m at the still waterline, are what step 1 already holds. The
slamming stage adds **only the impact term** :math:`(\\partial m_\\infty/\\partial d)\\dot d^2`,
during entry: it is quadratic in the relative velocity, so it has no counterpart in the
linear force at all (its linearisation about d = T vanishes), and it is the impulsive part that
excites whipping. The remaining non-linear corrections,
:math:`[m_\\infty(d) - m'(T)] D^2d/Dt^2` and the corresponding U-term, vary at the wave
frequency, are not impulsive, and are left out, as in the two-step methods (the rigid-body
motions of step 1 are not corrected for slamming either). The bottom models are likewise
written as impact terms only: the part :math:`m\\,\\dot V` of :math:`d(mV)/dt` is left out.

References
----------
.. [1] Ochi, M.K., 1964. Prediction of occurrence and severity of ship slamming at sea. Proc.
   5th Symposium on Naval Hydrodynamics, ONR, Bergen, 545-596.
.. [2] von Kármán, Th., 1929. The impact on seaplane floats during landing. NACA TN 321.
.. [3] Wagner, H., 1932. Über Stoß- und Gleitvorgänge an der Oberfläche von Flüssigkeiten.
   ZAMM 12(4), 193-215.
.. [4] Ochi, M.K., Motter, L.E., 1973. Prediction of slamming characteristics and hull responses
   for ship design. Trans. SNAME 81, 144-176.
.. [5] Ramos, J., Guedes Soares, C., 1998. Vibratory response of ship hulls to wave impact
   loads. International Shipbuilding Progress 45(441), 71-87.
.. [6] Faltinsen, O.M., 1990. Sea Loads on Ships and Offshore Structures. Cambridge University
   Press, ch. 9 (water entry of a wedge, von Kármán and Wagner).
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass
from functools import partial

import numpy as np

from twostep import GRAVITY_M_S2
from twostep.strips import Strips

log = logging.getLogger(__name__)

#: The selectable bottom-slamming models.
BOTTOM_MODELS = ("wagner", "von_karman", "ochi_motter", "none")

#: Factor C of the wedge force F = C rho d V^2 / tan^2(beta) for each wedge model [-]:
#: pi for von Kármán (1929), pi^3/4 for Wagner (1932).
WEDGE_FACTOR = {"von_karman": math.pi, "wagner": math.pi**3 / 4.0}

#: Sub-steps per time step of the relative motion on which the forces are evaluated and the
#: event impulses integrated (linear interpolation of d and its rate in between): it resolves
#: the start and the end of each pulse within a time step, so that the impulses converge.
SUBSTEPS = 10

#: Keys of the event records of :func:`strip_slamming` (forces in N, not kN).
EVENT_KEYS = (
    "strip", "x_m", "kind", "t_s", "t_start_s", "t_end_s", "entry_velocity_m_s", "threshold_rate_m_s",
    "peak_force_n_m", "impulse_n_s_m", "deadrise_deg", "time_above_deck_s", "complete",
)


class SlammingError(ValueError):
    """Input that the slamming stage cannot work with."""


# ------------------------------------------------------------------------------ impact forces
def threshold_velocity(length_m: float, coefficient: float = 0.093) -> float:
    """Ochi's threshold immersion rate for a bottom slam, :math:`c_v \\sqrt{g L}` [m/s].

    Parameters
    ----------
    length_m : float
        Length between perpendiculars L [m].
    coefficient : float
        :math:`c_v` [-]; 0.093 is Ochi's 12 ft/s for the 520 ft Mariner, Froude-scaled.

    References
    ----------
    .. [1] Ochi, M.K., 1964. Prediction of occurrence and severity of ship slamming at sea.
       5th ONR Symposium on Naval Hydrodynamics.
    """
    return coefficient * math.sqrt(GRAVITY_M_S2 * length_m)


def momentum_impact_force(dm_dd_kg_m2, immersion_rate_m_s):
    """Momentum-slamming force per unit length during water entry.

    Parameters
    ----------
    dm_dd_kg_m2 : array_like
        Rate of change of the infinite-frequency added mass with the immersion,
        :math:`\\partial m_\\infty/\\partial d` [kg/m^2]; negative values give no force.
    immersion_rate_m_s : array_like
        Rate of increase of the local draught :math:`\\dot d` [m/s]; no force while it is
        negative or zero (the section leaves the water).

    Returns
    -------
    ndarray
        Upward force on the hull [N/m], :math:`\\max(\\partial m_\\infty/\\partial d, 0)\\,
        \\dot d^2` for :math:`\\dot d > 0`, else 0.

    Notes
    -----
    The impact part of :math:`D/Dt(m_\\infty\\, Dd/Dt)`; see the module docstring for why only
    this part is added to the linear step.

    References
    ----------
    .. [1] Ramos, J., Guedes Soares, C., 1998. Vibratory response of ship hulls to wave impact
       loads. International Shipbuilding Progress 45(441), 71-87.
    """
    dm = np.maximum(np.asarray(dm_dd_kg_m2, float), 0.0)
    v = np.asarray(immersion_rate_m_s, float)
    return np.where(v > 0.0, dm * v * v, 0.0)


def wedge_impact_force(immersion_m, immersion_rate_m_s, deadrise_rad, *, model: str, water_density_kg_m3: float):
    """Bottom-slamming force per unit length of a wedge entering the water (impact part).

    Parameters
    ----------
    immersion_m : array_like
        Penetration of the keel below the undisturbed water surface h [m]; no force for h <= 0.
    immersion_rate_m_s : array_like
        Entry velocity V = dh/dt [m/s]; no force for V <= 0.
    deadrise_rad : float or array_like
        Deadrise angle beta of the wedge [rad], 0 < beta < pi/2.
    model : {"von_karman", "wagner"}
        Wetted half-width c: at the undisturbed surface, :math:`c = h/\\tan\\beta` (von
        Kármán 1929), or with Wagner's (1932) pile-up, :math:`c = (\\pi/2)\\,h/\\tan\\beta`.
    water_density_kg_m3 : float
        Water density rho [kg/m^3].

    Returns
    -------
    ndarray
        Upward force on the wedge [N/m].

    Notes
    -----
    Both models take the added mass of the flat plate of half-width c,
    :math:`m = \\rho \\pi c^2 / 2`; the impact force is the part
    :math:`(dm/dh)\\,V^2 = \\rho\\pi c\\,(dc/dh)\\,V^2` of :math:`d(mV)/dt`:

    .. math:: F = C\\,\\rho\\, h\\, V^2 / \\tan^2\\beta, \\qquad
              C_{vK} = \\pi, \\quad C_{W} = \\pi (\\pi/2)^2 = \\pi^3/4.

    At constant V (h = V t) these are the classical results
    :math:`F_{vK} = \\rho\\pi V^3 t/\\tan^2\\beta` and
    :math:`F_W = (\\pi^3/4)\\rho V^3 t/\\tan^2\\beta` (Faltinsen 1990, §9.2). Wagner's c
    follows from his condition :math:`\\int_0^{\\pi/2} f(c\\sin\\theta)\\,d\\theta = (\\pi/2) h`
    with the wedge's :math:`f(y) = y\\tan\\beta`. Wagner over-predicts for beta above about
    20-30 degrees; von Kármán is a lower bound.

    References
    ----------
    .. [1] von Kármán, Th., 1929. The impact on seaplane floats during landing. NACA TN 321.
    .. [2] Wagner, H., 1932. ZAMM 12(4), 193-215.
    .. [3] Faltinsen, O.M., 1990. Sea Loads on Ships and Offshore Structures. CUP, ch. 9.
    """
    if model not in WEDGE_FACTOR:
        raise SlammingError(f"wedge model {model!r}: expected one of {sorted(WEDGE_FACTOR)}")
    h = np.asarray(immersion_m, float)
    v = np.asarray(immersion_rate_m_s, float)
    cot = 1.0 / np.tan(np.asarray(deadrise_rad, float))
    f = WEDGE_FACTOR[model] * water_density_kg_m3 * h * v * v * cot * cot
    return np.where((h > 0.0) & (v > 0.0), f, 0.0)


def pressure_impact_force(breadth_m, immersion_rate_m_s, *, k0: float, water_density_kg_m3: float):
    """Bottom-slamming force per unit length from an empirical impact pressure (Ochi & Motter).

    Parameters
    ----------
    breadth_m : array_like
        Wetted breadth of the section at the instantaneous immersion [m].
    immersion_rate_m_s : array_like
        Entry velocity [m/s]; no force while it is <= 0.
    k0 : float
        Non-dimensional pressure coefficient :math:`k_0 = p/(\\tfrac12\\rho V^2)` of the
        section [-].
    water_density_kg_m3 : float
        Water density [kg/m^3].

    Returns
    -------
    ndarray
        Upward force [N/m], :math:`\\tfrac12\\rho k_0 V^2 b`.

    Notes
    -----
    Ochi & Motter (1973) write the slam pressure as :math:`p = k_1 \\dot r^2`, with
    :math:`k_1 = \\tfrac12 \\rho k_0` and :math:`k_0` a section-shape factor from 2-D drop
    tests and the section form near the keel; the force per unit length is the pressure over
    the wetted breadth. Stavovy & Chuang (1976) use the same form, :math:`p = \\tfrac12\\rho K
    V_n^2`, with K a function of the local deadrise. **Neither the Ochi-Motter correlation of
    k0 with the section shape nor the Stavovy-Chuang K(beta) could be verified** for this
    project (the papers were not at hand): k0 is therefore a user value
    (``slamming.ochi_motter_k0``) with no default. For a wedge with the breadth taken at the
    undisturbed surface, :math:`k_0 = \\pi/\\tan\\beta` reproduces von Kármán's force and
    :math:`k_0 = (\\pi^3/4)/\\tan\\beta` Wagner's.

    References
    ----------
    .. [1] Ochi, M.K., Motter, L.E., 1973. Prediction of slamming characteristics and hull
       responses for ship design. Trans. SNAME 81, 144-176.
    .. [2] Stavovy, A.B., Chuang, S.-L., 1976. Analytical determination of slamming pressures
       for high-speed vehicles in waves. J. Ship Research 20(4), 190-198.
    """
    b = np.asarray(breadth_m, float)
    v = np.asarray(immersion_rate_m_s, float)
    return np.where(v > 0.0, 0.5 * water_density_kg_m3 * k0 * v * v * b, 0.0)


def local_deadrise(z_m, half_breadth_m, *, keel_z_m: float, height_m: float, min_deadrise_deg: float) -> float:
    """Deadrise of the section near the keel: the chord from the keel to the contour at ``height_m``.

    Parameters
    ----------
    z_m, half_breadth_m : array_like
        The section contour from the keel up (heights ascending) [m].
    keel_z_m : float
        Height of the keel [m].
    height_m : float
        Height above the keel of the end of the chord, the bottom height h_b [m].
    min_deadrise_deg : float
        Lower bound of the result [deg]: the wedge force grows as 1/tan^2(beta) and has no
        meaning for a flat bottom, where air cushioning limits the load.

    Returns
    -------
    float
        :math:`\\beta = \\arctan(h_b / y(h_b))` [rad], at least ``min_deadrise_deg``.

    Notes
    -----
    With this chord the wedge has, at the end of the bottom phase (immersion h_b), the wetted
    half-breadth of the real section, :math:`y(h_b) = h_b/\\tan\\beta`, so the flat-plate added
    mass the bottom model builds up, :math:`\\rho\\pi y^2/2`, is that of the section; a flat keel
    strip is averaged into the chord.
    """
    y_b = float(np.interp(keel_z_m + height_m, np.asarray(z_m, float), np.asarray(half_breadth_m, float)))
    beta = math.atan2(height_m, y_b) if y_b > 0 else math.pi / 2
    return max(beta, math.radians(min_deadrise_deg))


# ------------------------------------------------------------------------------ one strip
@dataclass
class StripSection:
    """What the slamming stage needs of one strip: its draught, impact table and contour."""

    strip: int
    x_m: float
    draught_m: float  # still-water local draught T(x)
    deck_immersion_m: float  # immersion of the deck: the top of the impact table
    table_draught_m: np.ndarray  # immersions of the impact table, ascending
    table_m_inf_kg_m: np.ndarray  # infinite-frequency added mass at those immersions
    contour_z_m: np.ndarray  # heights above the keel
    contour_half_breadth_m: np.ndarray
    deadrise_rad: float  # local deadrise of the bottom models, at least the minimum
    bottom_height_m: float
    min_deadrise_rad: float  # the deadrise bound of every force in the bottom region

    @classmethod
    def from_strip(
        cls, strips: Strips, i: int, table_draught_m, table_m_inf_kg_m, contour_z_m, contour_half_breadth_m, *,
        bottom_height_over_draught: float, min_deadrise_deg: float,
    ) -> "StripSection":
        """The strip at position ``i`` of ``strips`` with its impact table and contour.

        ``table_draught_m`` (ascending) and ``table_m_inf_kg_m`` are the strip's rows of the
        impact added-mass table [m, kg/m], ``contour_z_m`` and ``contour_half_breadth_m`` its
        contour from the keel up, heights above the baseline [m]. The bottom height is
        ``bottom_height_over_draught`` times the local draught, the local deadrise
        (:func:`local_deadrise`) at least ``min_deadrise_deg`` [deg].
        """
        draught_m = strips.draught_m[i]
        z = np.asarray(contour_z_m) - strips.keel_z_m[i]
        y = np.asarray(contour_half_breadth_m)
        h_b = bottom_height_over_draught * draught_m
        beta = local_deadrise(z, y, keel_z_m=0.0, height_m=h_b, min_deadrise_deg=min_deadrise_deg) if h_b > 0 else math.pi / 2
        d_tab = np.asarray(table_draught_m, float)
        return cls(
            strip=int(strips.strip[i]), x_m=float(strips.x_m[i]), draught_m=float(draught_m),
            deck_immersion_m=float(d_tab.max()), table_draught_m=d_tab,
            table_m_inf_kg_m=np.asarray(table_m_inf_kg_m, float), contour_z_m=z, contour_half_breadth_m=y,
            deadrise_rad=beta, bottom_height_m=float(h_b), min_deadrise_rad=math.radians(min_deadrise_deg),
        )


def immersion_history(relative_motion_m, relative_velocity_m_s, draught_m, *, swell_up_factor: float = 1.0, out=None):
    """Local draught d = T - c r and its rate -c Dr/Dt [m, m/s] (into the two arrays ``out`` if given)."""
    r = np.asarray(relative_motion_m, float)
    v = np.asarray(relative_velocity_m_s, float)
    if out is None:
        return draught_m - swell_up_factor * r, -swell_up_factor * v
    d, dd = out
    np.multiply(r, swell_up_factor, out=d)
    np.subtract(draught_m, d, out=d)
    np.multiply(v, -swell_up_factor, out=dd)
    return d, dd


def _momentum_table(section: StripSection):
    """The slope of the strip's m_inf table as :func:`_momentum_force` interpolates it: the secants
    ``slope`` at the interval midpoints ``mid``, and the gradient ``grad`` of the interpolant on each
    of its len(mid) + 1 pieces (zero on the two held ends) [kg/m^2, m, kg/m^3]."""
    d_tab, m_tab = section.table_draught_m, section.table_m_inf_kg_m
    slope = np.diff(m_tab) / np.diff(d_tab)
    mid = 0.5 * (d_tab[1:] + d_tab[:-1])
    grad = np.zeros(mid.size + 1)
    grad[1:-1] = np.diff(slope) / np.diff(mid)
    return mid, slope, grad


def _momentum_force(section: StripSection, immersion_m, immersion_rate_m_s):
    """:func:`momentum_impact_force` with the slope of the strip's m_inf table [N/m].

    The slope of each interval of the table, the secant :math:`(m_{k+1} - m_k)/(d_{k+1} - d_k)`,
    is placed at the interval's midpoint and interpolated linearly between midpoints (held
    constant beyond the first and the last): second-order accurate in the spacing, exact for
    :math:`m \\propto d^2` (a wedge), and free of the overshoot of a derivative evaluated at the
    table points where m_inf rises steeply (at a flat keel).
    """
    d_tab, m_tab = section.table_draught_m, section.table_m_inf_kg_m
    slope = np.diff(m_tab) / np.diff(d_tab)
    return momentum_impact_force(np.interp(immersion_m, 0.5 * (d_tab[1:] + d_tab[:-1]), slope), immersion_rate_m_s)


def deadrise_bound_force(section: StripSection, immersion_m, immersion_rate_m_s, *, model: str, water_density_kg_m3: float):
    """The largest force per unit length allowed in the bottom region [N/m]: the wedge force at the
    minimum deadrise, :math:`C\\rho\\, d\\, \\dot d^2/\\tan^2\\beta_{min}`, with Wagner's C for
    ``model`` wagner and von Kármán's (no pile-up) for every other model."""
    return wedge_impact_force(immersion_m, immersion_rate_m_s, section.min_deadrise_rad,
                              model="wagner" if model == "wagner" else "von_karman", water_density_kg_m3=water_density_kg_m3)


def _bottom_force(section: StripSection, immersion_m, immersion_rate_m_s, *, model, water_density_kg_m3, ochi_motter_k0):
    """The force of ``model`` on the strip in its bottom region, d < h_b, at most the deadrise bound [N/m].

    The wedge models take the local deadrise, itself at least the minimum (so the bound holds by
    construction); ``ochi_motter`` and ``none`` (the momentum force of the section's m_inf table)
    are capped by :func:`deadrise_bound_force`.
    """
    if model in WEDGE_FACTOR:
        return wedge_impact_force(immersion_m, immersion_rate_m_s, section.deadrise_rad, model=model,
                                  water_density_kg_m3=water_density_kg_m3)
    if model == "ochi_motter":
        yb = np.interp(immersion_m, section.contour_z_m, section.contour_half_breadth_m)
        f = pressure_impact_force(2.0 * yb, immersion_rate_m_s, k0=ochi_motter_k0, water_density_kg_m3=water_density_kg_m3)
    else:
        f = _momentum_force(section, immersion_m, immersion_rate_m_s)
    return np.minimum(f, deadrise_bound_force(section, immersion_m, immersion_rate_m_s, model=model,
                                              water_density_kg_m3=water_density_kg_m3))


# ------------------------------------------------------------------------------ one strip
#: Relative margin on the bound of the force over a step in closed form (the largest value of its
#: cubic inside the step, or the largest slope times the largest rate squared across a midpoint of
#: the table: exact bounds of the fine samples' forces but for their rounding, 1e-16, which the
#: margin covers): a step whose bound, so raised, stays below a pulse's largest known force cannot
#: hold its peak and is not evaluated fine sample by fine sample.
_BOUND_MARGIN = 1e-9

#: A node within about this fraction of the scale of the values (1 m + the largest |d| and level,
#: or 1 m/s + the largest |rate|, over a block of samples) of a level counts as lying on it: the
#: fine samples of its steps are evaluated one by one, so that no rounding of the interpolation
#: (1e-16 of the scale) can put a fine sample across a level that its nodes do not cross.
_LEVEL_TOLERANCE = 1e-9


class _FineGrid:
    """The fine time grid of :func:`strip_slamming`, ``np.linspace(t[0], t[-1], (n - 1) substeps + 1)``,
    and the linear interpolation of the samples on it, evaluated at any fine indices J (the sample k
    is the fine index k substeps) to the bit of the whole grid's."""

    def __init__(self, t: np.ndarray, substeps: int):
        self.t, self.sub = t, int(substeps)
        self.n = (len(t) - 1) * self.sub + 1
        self.step = (t[-1] - t[0]) / (self.n - 1)  # as numpy's linspace: J * step + start, the last one stop
        # the fine samples at the nodes: the samples' times but where linspace rounds elsewhere
        tn = self.times(self.sub * np.arange(len(t)))
        self.off_nodes = np.flatnonzero(tn != t)
        self.h = np.diff(tn)  # the steps between the nodes' fine samples [s]

    def times(self, j) -> np.ndarray:
        j = np.asarray(j)
        x = j.astype(float) * self.step + self.t[0]
        return np.where(j == self.n - 1, self.t[-1], x)

    def values(self, j, y) -> np.ndarray:
        """``np.interp(times(j), t, y)``, its arithmetic on the step of each fine sample: the sample
        interval is known from J, where numpy's search for it costs a cache miss per level of
        bisection in a long record when the J are far apart."""
        t = self.t
        j = np.asarray(j)
        x = self.times(j)
        k = np.minimum(j // self.sub, t.size - 2)
        k -= x < t[k]  # a node's time rounded below its sample's: the step before (as numpy finds it)
        t0, y0 = t[k], y[k]
        out = (y[k + 1] - y0) / (t[k + 1] - t0) * (x - t0) + y0
        out = np.where(x == t0, y0, out)
        return np.where(x == t[-1], y[-1], out)


@dataclass
class _Runs:
    """Runs of a condition on the fine grid: first and last fine index of each (inclusive)."""

    p: np.ndarray
    q: np.ndarray


def _fine_runs(node: np.ndarray, rows: np.ndarray, fine: np.ndarray, sub: int, n_fine: int) -> _Runs:
    """The runs of a condition on the fine grid from its value at the nodes (n,) and at every fine
    sample (n_rows, sub + 1) of the steps ``rows``: it changes only within those steps."""
    ch = fine[:, 1:] != fine[:, :-1]
    r, j = np.nonzero(ch)  # in the order of the steps, then of their fine samples
    at = sub * rows[r] + j + 1
    rise = fine[r, j + 1]
    p, q = at[rise], at[~rise] - 1
    if node.size and node[0]:
        p = np.concatenate([[0], p])
    if node.size and node[-1]:
        q = np.concatenate([q, [n_fine - 1]])
    if p.size != q.size or np.any(q < p):
        raise AssertionError("slamming: inconsistent runs on the fine grid")  # cannot happen: the nodes are fine samples
    return _Runs(p.astype(np.int64), q.astype(np.int64))


def _cubic_sums(a0, a1, v0, dv, moments):
    """sum_j w_j (a0 + a1 u_j)(v0 + dv u_j)^2 with the weighted power sums ``moments`` (4, ...) of u_j."""
    return (a0 * v0 * v0 * moments[0] + (a1 * v0 * v0 + 2.0 * a0 * v0 * dv) * moments[1]
            + (2.0 * a1 * v0 * dv + a0 * dv * dv) * moments[2] + a1 * dv * dv * moments[3])


def _interior_peak(a0, a1, v0, v1):
    """The largest value of f(u) = a(u) v(u)^2, a and v linear from (a0, v0) at u = 0 to (a1, v1) at
    u = 1 (v > 0), inside 0 < u < 1, or -inf where f has no stationary point there (its largest
    is then at u = 0 or 1): f' = v (a' v + 2 a v') vanishes at u = -(a' v0 + 2 a0 v') / (3 a' v')."""
    da, dv = a1 - a0, v1 - v0
    with np.errstate(divide="ignore", invalid="ignore"):
        u = -(da * v0 + 2.0 * a0 * dv) / (3.0 * da * dv)
        inside = (u > 0.0) & (u < 1.0)
        vu = v0 + dv * u
        return np.where(inside, (a0 + da * u) * vu * vu, -np.inf)


def _end_value_sums(s0, s1, v0, v1, w1, w3):
    """sum_j w_j S(u_j) v(u_j)^2 for S and v linear from (s0, v0) at u = 0 to (s1, v1) at u = 1, in the
    basis (1 - u)^(3 - i) u^i with the sums ``w1`` = sum w (1 - u)^2 u and ``w3`` = sum w u^3 of
    weights symmetric in u and 1 - u (every term is >= 0 where S, v >= 0: no cancellation)."""
    a, b = v0 * v0, v1 * v1
    return w3 * (s0 * a + s1 * b) + w1 * (s0 * v1 * (2.0 * v0 + v1) + s1 * v0 * (v0 + 2.0 * v1))


class _StripModel:
    """The force laws of one strip on the fine grid of :func:`strip_slamming`.

    For the steps where the conditions of a regime hold at every fine sample, the trapezoidal
    sum of its force over the fine samples is a closed form: with u = j/substeps the position in
    the step, d and the rate are linear in u, so the wedge force :math:`K d \\dot d^2` and the
    momentum force :math:`S(d)\\,\\dot d^2` (S the interpolated slope of the m_inf table, linear
    in d between the table's midpoints) are cubics in u on at most two pieces, and
    :math:`\\sum_j w_j u_j^m` are constants. Every other step is evaluated fine sample by fine
    sample, as the definition reads.
    """

    def __init__(self, section: StripSection, *, bottom_model, momentum_slamming, water_density_kg_m3, ochi_motter_k0, sub):
        self.section = section
        self.h_b, self.deck = section.bottom_height_m, section.deck_immersion_m
        self.levels = (0.0, self.h_b, self.deck)
        self.no_bottom = bottom_model == "none" and not momentum_slamming
        self.momentum = bool(momentum_slamming)
        self.bottom_force = partial(_bottom_force, section, model=bottom_model, water_density_kg_m3=water_density_kg_m3,
                                    ochi_motter_k0=ochi_motter_k0)
        self.momentum_force = partial(_momentum_force, section)
        # the wedge force is K d rate^2 (wedge_impact_force); the other bottom laws have no closed form here
        self.wedge = None
        if bottom_model in WEDGE_FACTOR:
            cot = 1.0 / math.tan(section.deadrise_rad)
            self.wedge = WEDGE_FACTOR[bottom_model] * water_density_kg_m3 * cot * cot
        self.mid, self.slope, self.grad = _momentum_table(section)
        gaps = np.diff(self.mid)
        self.spacing = float(gaps.mean()) if gaps.size and np.ptp(gaps) <= 1e-9 * gaps.mean() else 0.0
        u = np.arange(sub + 1) / sub
        w = np.ones(sub + 1)
        w[0] = w[-1] = 0.5
        powers = w[None, :] * u[None, :] ** np.arange(4)[:, None]  # (4, sub + 1)
        self.partial_moments = np.concatenate([np.zeros((4, 1)), np.cumsum(powers, axis=1)], axis=1)  # sums over j < i
        self.w1, self.w3 = float(np.sum(w * (1 - u) ** 2 * u)), float(np.sum(w * u**3))
        self.u = u

    def pieces(self, d):
        """The piece of the slope interpolant holding each d: the number of midpoints <= d (as
        ``searchsorted(mid, d, "right")``; within rounding of a midpoint either piece gives the same
        slope), by division where the table's immersions are equally spaced."""
        mid = self.mid
        if self.spacing:
            g = np.floor((d - mid[0]) * (1.0 / self.spacing))
            np.clip(g + 1.0, 0.0, mid.size, out=g)
            return g.astype(np.int64)
        g = np.floor(np.interp(d, mid, np.arange(mid.size, dtype=float))).astype(np.int64) + 1
        g[d < mid[0]] = 0
        return g

    def conditions(self, d, v, *, above=True):
        """entering, bottom, momentum and (with ``above``) above-deck conditions (bool arrays of the shape of d)."""
        entering = v > 0.0
        wet = entering & (d > 0.0)
        bottom = np.zeros(d.shape, bool) if self.no_bottom else wet & (d < self.h_b)
        momentum = wet & (d >= self.h_b) & (d < self.deck) if self.momentum else np.zeros(d.shape, bool)
        return (entering, bottom, momentum, d > self.deck) if above else (entering, bottom, momentum)

    def forces(self, d, v, bottom, momentum):
        fb, fm = np.zeros(d.shape), np.zeros(d.shape)
        fb[bottom] = self.bottom_force(d[bottom], v[bottom])
        fm[momentum] = self.momentum_force(d[momentum], v[momentum])
        return fb, fm

    # closed forms over whole steps
    def wedge_steps(self, d0, d1, v0, v1):
        """Trapezoidal sums (without the step) and bounds of the wedge force over steps within the bottom regime."""
        k = self.wedge
        sums = k * _end_value_sums(d0, d1, v0, v1, self.w1, self.w3)
        return sums, k * np.maximum(d0, d1) * np.maximum(v0, v1) ** 2

    def peak_bound(self, kind, d0, d1, v0, v1):
        """The largest force inside steps with one piece of the force law (of the regime ``kind``, "b"
        or "m"), from their nodes' immersions and rates, or -inf where it is at a node."""
        if kind == "b":
            return self.wedge * _interior_peak(d0, d1, v0, v1)
        return _interior_peak(np.interp(d0, self.mid, self.slope), np.interp(d1, self.mid, self.slope), v0, v1)

    def momentum_steps(self, d0, d1, v0, v1, s0, s1, g0, g1):
        """Trapezoidal sums (without the step) and bounds of the momentum force over steps with the
        immersions d0, d1, rates v0, v1, table slopes s0, s1 and table pieces g0, g1 at their nodes
        (the largest slope times the largest rate squared), which of them have it in closed form (at
        most one midpoint of the table crossed and a slope >= 0 at the nodes and the midpoint, so
        that max(S, 0) = S throughout) and which cross a midpoint."""
        sub = self.u.size - 1
        cross = g0 != g1
        ok = (np.abs(g1 - g0) <= 1) & (s0 >= 0.0) & (s1 >= 0.0)
        full = self.partial_moments[:, -1][:, None]
        sums = _end_value_sums(s0, s1, v0, v1, self.w1, self.w3)
        c = np.flatnonzero(cross & ok)
        if c.size:
            dv, dd = v1[c] - v0[c], d1[c] - d0[c]
            gc0, gc1 = g0[c], g1[c]
            sb = self.slope[np.minimum(gc0, gc1)]  # the slope at the midpoint crossed
            u_star = (self.mid[np.minimum(gc0, gc1)] - d0[c]) / dd
            j_star = np.clip(np.ceil(u_star * sub), 0, sub + 1).astype(int)  # fine samples before the midpoint
            before = self.partial_moments[:, j_star]
            ga, gb = self.grad[gc0] * dd, self.grad[gc1] * dd
            sums[c] = (_cubic_sums(s0[c], ga, v0[c], dv, before)
                       + _cubic_sums(s1[c] - gb, gb, v0[c], dv, full - before))
            ok[c] &= sb >= 0.0
        top_s = np.maximum(s0, s1)
        if c.size:
            top_s[c] = np.maximum(top_s[c], sb)
        return ok, sums, top_s * np.maximum(v0, v1) ** 2, cross


def _exact_bound(grid: _FineGrid, model: _StripModel, kind: str, d_c, v_c, steps) -> np.ndarray:
    """:meth:`_StripModel.peak_bound` of the closed-form ``steps`` of a regime, from their nodes' fine samples."""
    j0, j1 = grid.sub * steps, grid.sub * (steps + 1)
    return model.peak_bound(kind, grid.values(j0, d_c), grid.values(j1, d_c), grid.values(j0, v_c), grid.values(j1, v_c))


def _boundaries(grid: _FineGrid, j_out, j_in, d_c, v_c, levels):
    """Where regimes start or end, for arrays of fine-sample pairs: whether a regime starts or ends
    between ``j_out`` (outside it) and ``j_in`` (inside) at a crossing of a level by d or of 0 by
    the rate, and the instant, immersion and rate there (the crossing nearest to ``j_in``),
    interpolated linearly between the two."""
    t_out, t_in = grid.times(j_out), grid.times(j_in)
    d_out, d_in = grid.values(j_out, d_c), grid.values(j_in, d_c)
    v_out, v_in = grid.values(j_out, v_c), grid.values(j_in, v_c)
    best = np.full(np.shape(t_out), -np.inf)
    with np.errstate(divide="ignore", invalid="ignore"):
        for y_out, y_in, lev in [(v_out, v_in, 0.0)] + [(d_out, d_in, lv) for lv in levels]:
            y0, y1 = y_out - lev, y_in - lev
            ok = (y0 != y1) & ~(y0 * y1 > 0)
            best = np.where(ok, np.maximum(best, y0 / (y0 - y1)), best)
    found = np.isfinite(best)
    w = np.where(found, best, 0.0)
    return found, t_out + w * (t_in - t_out), d_out + w * (d_in - d_out), v_out + w * (v_in - v_out)


def _reduce_runs(values: np.ndarray, lo: np.ndarray, hi: np.ndarray, ufunc) -> np.ndarray:
    """``ufunc.reduce(values[lo_i:hi_i])`` for the non-empty, increasing and disjoint ranges of steps
    of the runs; ``values`` holds one more element than there are steps (any value)."""
    if lo.size == 0:
        return np.zeros(0)
    idx = np.empty(2 * lo.size, np.int64)
    idx[0::2], idx[1::2] = lo, hi
    return ufunc.reduceat(values, idx)[0::2]


def _ranges(lo: np.ndarray, hi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The concatenation of arange(lo_i, hi_i) over i, and the i of each element."""
    n = np.maximum(hi - lo, 0)
    owner = np.repeat(np.arange(lo.size), n)
    if owner.size == 0:
        return np.zeros(0, np.int64), owner
    first = np.cumsum(n) - n
    return lo[owner] + (np.arange(owner.size) - first[owner]), owner


class _Regime:
    """One force regime (bottom or momentum) of a strip over the steps of the record: the force at the
    nodes; per step the trapezoidal sum of the force over its fine samples in the regime and the
    largest force known at them (exact for the steps evaluated sample by sample, with its fine
    sample, else the larger node value); the steps in closed form with a bound of their force."""

    def __init__(self, force, node_f: np.ndarray, work: dict | None = None):
        """``node_f`` (n,) is filled by blocks of steps; ``work`` holds arrays of earlier strips of the
        same record to reuse (a fresh 10^6-sample array costs its page faults)."""
        n = node_f.size
        self.force, self.node_f = force, node_f
        node_f.fill(0.0)
        work = {} if work is None else work
        if "sums" not in work or work["sums"].size != n:
            work.update(sums=np.empty(n), top=np.empty(n), top_at=np.empty(n - 1, np.int16))
        self.sums = work["sums"]  # one per step and a pad (for reduceat)
        self.sums.fill(0.0)
        self.top = work["top"]  # the larger node force of every step (set by blocks of steps), and a pad
        self.top[-1] = -np.inf
        self.top_at = work["top_at"]  # fine sample of the largest, where evaluated
        self.top_at.fill(-1)
        self.closed, self.bound, self.cross, self.exact = np.zeros(0, np.int64), np.zeros(0), np.zeros(0, bool), None
        self.fine_rows = np.zeros(0, np.int64)

    def set_closed(self, steps, bound, cross, exact):
        """The steps in closed form, a bound of their force (the largest factor times the largest rate
        squared), whether they cross a midpoint of the table, and ``exact(steps)``: the largest
        force inside those that do not (-inf where it is at a node)."""
        self.closed, self.bound, self.cross, self.exact = steps, bound * (1.0 + _BOUND_MARGIN), cross, exact

    def set_fine(self, steps, f, active, h):
        """The steps evaluated at every fine sample: forces ``f`` and regime ``active`` (n, substeps + 1),
        segment lengths ``h`` (n, substeps)."""
        self.fine_rows = steps
        both = active[:, 1:] & active[:, :-1]
        self.sums[steps] = np.sum(np.where(both, h * (f[:, 1:] + f[:, :-1]) / 2.0, 0.0), axis=1)
        self.set_top(steps, np.where(active, f, -np.inf))

    def set_top(self, steps, masked):
        self.top[steps] = masked.max(axis=1)
        self.top_at[steps] = masked.argmax(axis=1)


def _pulses(grid: _FineGrid, runs: _Runs, reg: _Regime, d_c, v_c, levels, refine, *, where_max: bool) -> dict:
    """Impulse, peak, start, end and start rate of every run of a regime (the pulses of
    :func:`strip_slamming`'s definition), the largest force at its fine samples and (``where_max``)
    the fine index of its first occurrence."""
    sub, p, q = grid.sub, runs.p, runs.q
    n_steps = grid.t.size - 1
    t_p, t_q = grid.times(p), grid.times(q)
    d_p, d_q = grid.values(p, d_c), grid.values(q, d_c)
    v_p, v_q = grid.values(p, v_c), grid.values(q, v_c)
    f_p, f_q = reg.force(d_p, v_p), reg.force(d_q, v_q)
    head, tb, db, vb = _boundaries(grid, np.maximum(p - 1, 0), p, d_c, v_c, levels)
    head &= p > 0
    f_head = np.where(head, reg.force(db, vb), 0.0)
    tail, te, de, ve = _boundaries(grid, np.minimum(q + 1, grid.n - 1), q, d_c, v_c, levels)
    tail &= q < grid.n - 1
    f_tail = np.where(tail, reg.force(de, ve), 0.0)
    # the steps holding the run's fine samples; no other run's samples are in them
    lo, hi = np.minimum(p // sub, n_steps - 1), np.minimum(q // sub, n_steps - 1) + 1
    impulse = (_reduce_runs(reg.sums, lo, hi, np.add) + np.where(head, 0.5 * (t_p - tb) * (f_head + f_p), 0.0)
               + np.where(tail, 0.5 * (te - t_q) * (f_q + f_tail), 0.0))
    # the largest force at the fine samples: refine the closed-form steps whose bound reaches the largest known
    known = _reduce_runs(reg.top, lo, hi, np.maximum)
    # every closed step lies in a run (its two nodes are in the regime): the runs of the closed steps
    run = np.repeat(np.arange(p.size), np.searchsorted(reg.closed, hi) - np.searchsorted(reg.closed, lo))
    doubt = np.flatnonzero(reg.bound >= known[run])
    one = np.flatnonzero(~reg.cross[doubt])  # the bound of a step on one piece of the law: the cubic's largest
    if one.size:
        keep = np.ones(doubt.size, bool)
        keep[one] = reg.exact(reg.closed[doubt[one]]) * (1.0 + _BOUND_MARGIN) >= known[run[doubt[one]]]
        doubt = doubt[keep]
    best = known.copy()
    if doubt.size:
        steps = reg.closed[doubt]
        reg.set_top(steps, refine(steps))
        np.maximum.at(best, run[doubt], reg.top[steps])
    out = dict(impulse=impulse, peak=np.maximum(best, np.maximum(f_head, f_tail)), fine_max=best,
               t0=np.where(head, tb, t_p), t1=np.where(tail, te, t_q), v0=np.where(head, vb, v_p))
    if where_max and p.size == 0:
        out["at_max"] = np.zeros(0, np.int64)
    elif where_max:
        # every step of a run is a closed one or one evaluated at every fine sample: the first of each
        # run holding its largest, among the closed steps and among the others
        rows = reg.fine_rows
        row_run = np.searchsorted(lo, rows, side="right") - 1
        inside = (row_run >= 0) & (rows < hi[np.maximum(row_run, 0)])
        rows, row_run = rows[inside], row_run[inside]
        hit_c, hit_r = reg.top[reg.closed] == best[run], reg.top[rows] == best[row_run]
        cand, cand_run = np.concatenate([reg.closed[hit_c], rows[hit_r]]), np.concatenate([run[hit_c], row_run[hit_r]])
        k = np.full(p.size, np.iinfo(np.int64).max)
        np.minimum.at(k, cand_run, cand)
        at = reg.top_at[k].astype(np.int64)
        node = at < 0  # a closed-form step: its largest known is a node's
        at[node] = np.where(reg.node_f[k[node]] >= reg.node_f[k[node] + 1], 0, sub)
        out["at_max"] = sub * k + at
    return out


#: Samples per block of the per-step arithmetic of :func:`strip_slamming`: blocks of a few 10^4
#: doubles stay in the processor's cache between the operations (measured 1.5 to 2 times faster
#: than whole 10^6-sample arrays), and the loop over blocks costs little.
_CHUNK = 1 << 15


def _chunk_steps(model: _StripModel, grid: _FineGrid, c0, c1, d_c, v_c, regimes, fine_steps, closed):
    """The steps c0 .. c1 - 1 of a strip from their nodes c0 .. c1: the forces at the nodes and the
    largest known force of every step (into the ``regimes``' ``node_f`` and ``top``), the steps in
    closed form (their sums into ``sums``, steps and bounds into ``closed``) and those to evaluate at
    every fine sample (``fine_steps``)."""
    sub = grid.sub
    dn, vn = d_c[c0 : c1 + 1], v_c[c0 : c1 + 1]
    o0, o1 = np.searchsorted(grid.off_nodes, [c0, c1 + 1])
    if o1 > o0:  # nodes whose fine sample's time linspace rounds away from the sample's
        off = grid.off_nodes[o0:o1]
        dn, vn = dn.copy(), vn.copy()
        dn[off - c0], vn[off - c0] = grid.values(sub * off, d_c), grid.values(sub * off, v_c)
    h = grid.h[c0:c1]
    bottom_reg, mom_reg = regimes
    fb_n, fm_n = bottom_reg.node_f[c0 : c1 + 1], mom_reg.node_f[c0 : c1 + 1]
    bottom_sums, mom_sums = bottom_reg.sums, mom_reg.sums
    entering, bottom, momentum = model.conditions(dn, vn, above=False)
    # steps whose fine samples may not all share the conditions of their nodes: a level crossed by d or
    # by the rate between the nodes, or touched at one (y0 y1 <= tau flags |y0| <= _LEVEL_TOLERANCE s
    # for |y1| <= s, s the scale of the values)
    scale_v = 1.0 + max(-vn.min(), vn.max())
    mixed = vn[:-1] * vn[1:] <= _LEVEL_TOLERANCE * scale_v * scale_v
    scale_d = 1.0 + max(-dn.min(), dn.max()) + max(abs(lv) for lv in model.levels)
    tau_d = _LEVEL_TOLERANCE * scale_d * scale_d
    for lv in model.levels:
        y = dn - lv
        mixed |= y[:-1] * y[1:] <= tau_d
    fine_steps.append(c0 + np.flatnonzero(mixed))
    # the bottom regime: its nodes, and its steps in closed form (wedge laws) or at every fine sample
    ib = np.flatnonzero(bottom)
    if ib.size:
        fb_n[ib] = model.bottom_force(dn[ib], vn[ib])
        in_b = ib[:-1][(ib[1:] == ib[:-1] + 1)]
        in_b = in_b[~mixed[in_b]]
        if in_b.size and model.wedge is not None:
            sums, bound = model.wedge_steps(dn[in_b], dn[in_b + 1], vn[in_b], vn[in_b + 1])
            bottom_sums[c0 + in_b] = h[in_b] / sub * sums
            closed["b"][0].append(c0 + in_b)
            closed["b"][1].append(bound)
            closed["b"][2].append(np.zeros(in_b.size, bool))
        elif in_b.size:
            fine_steps.append(c0 + in_b)
    # the momentum regime, the same (the slope of the table at its nodes once)
    im = np.flatnonzero(momentum)
    if im.size:
        dm, vm = dn[im], vn[im]
        sm = np.interp(dm, model.mid, model.slope)
        fm_n[im] = momentum_impact_force(sm, vm)  # _momentum_force, with the slope computed once
    if im.size > 1:
        pair = im[1:] == im[:-1] + 1  # the step from node im[i] has both nodes in the regime
        pair &= ~mixed[im[:-1]]
        gm = model.pieces(dm)
        ok, sums, bound, cross = model.momentum_steps(dm[:-1], dm[1:], vm[:-1], vm[1:], sm[:-1], sm[1:], gm[:-1], gm[1:])
        ok &= pair
        sel = im[:-1][ok]
        mom_sums[c0 + sel] = h[sel] / sub * sums[ok]
        closed["m"][0].append(c0 + sel)
        closed["m"][1].append(bound[ok])
        closed["m"][2].append(cross[ok])
        fine_steps.append(c0 + im[:-1][pair & ~ok])
    for reg, f in ((bottom_reg, fb_n), (mom_reg, fm_n)):
        np.maximum(f[:-1], f[1:], out=reg.top[c0:c1])


def _strip_records(t, d_c, v_c, s_c, section: StripSection, *, bottom_model, momentum_slamming, threshold_velocity_m_s,
                   water_density_kg_m3, ochi_motter_k0, substeps, out=None, grid: _FineGrid | None = None,
                   work: dict | None = None):
    """The forces at the samples (into ``out``, two arrays of len(t), if given) and the event columns of
    one strip (:func:`strip_slamming`); ``grid`` and ``work``: the fine grid of ``t`` and the arrays
    of an earlier strip, to reuse."""
    n, sub = t.size, int(substeps)
    grid = _FineGrid(t, sub) if grid is None else grid
    model = _StripModel(section, bottom_model=bottom_model, momentum_slamming=momentum_slamming,
                        water_density_kg_m3=water_density_kg_m3, ochi_motter_k0=ochi_motter_k0, sub=sub)
    fb_n, fm_n = (np.empty(n), np.empty(n)) if out is None else out
    work = {"b": {}, "m": {}} if work is None else work
    bottom, mom = _Regime(model.bottom_force, fb_n, work["b"]), _Regime(model.momentum_force, fm_n, work["m"])
    fine_steps, closed = [], {"b": ([], [], []), "m": ([], [], [])}
    for c0 in range(0, max(n - 1, 1), _CHUNK):  # the steps c0 .. c1 - 1, nodes c0 .. c1: in cache
        _chunk_steps(model, grid, c0, min(c0 + _CHUNK, n - 1), d_c, v_c, (bottom, mom), fine_steps, closed)
    for reg, key in ((bottom, "b"), (mom, "m")):
        steps, bound, cross = closed[key]
        if steps:
            reg.set_closed(np.concatenate(steps), np.concatenate(bound), np.concatenate(cross),
                           partial(_exact_bound, grid, model, key, d_c, v_c))
    cond = model.conditions(d_c[[0, -1]], v_c[[0, -1]])  # at the first and last node (fine samples 0 and the last)
    rows = np.unique(np.concatenate(fine_steps)) if fine_steps else np.zeros(0, np.int64)

    def evaluate(steps):
        j = sub * steps[:, None] + np.arange(sub + 1)[None, :]
        tf = grid.times(j)
        d, v = grid.values(j, d_c), grid.values(j, v_c)
        c = model.conditions(d, v)
        return tf, d, v, c, model.forces(d, v, c[1], c[2])

    tf, d, v, c, (fb, fm) = evaluate(rows)
    hf = np.diff(tf, axis=1)
    bottom.set_fine(rows, fb, c[1], hf)
    mom.set_fine(rows, fm, c[2], hf)
    runs = [_fine_runs(cond[i], rows, c[i], sub, grid.n) for i in range(4)]  # entering (the phases), bottom, momentum, above

    def refiner(k):
        def refine(steps):
            _, _, _, cc, ff = evaluate(steps)
            return np.where(cc[k], ff[k - 1], -np.inf)
        return refine

    pb = _pulses(grid, runs[1], bottom, d_c, v_c, model.levels, refiner(1), where_max=False)
    pm = _pulses(grid, runs[2], mom, d_c, v_c, model.levels, refiner(2), where_max=True)
    events = _event_columns(grid, section, runs, pb, pm, d_c, s_c, threshold_velocity_m_s=threshold_velocity_m_s)
    return fb_n, fm_n, events


def _time_above(grid: _FineGrid, phases: _Runs, above: _Runs, d_c, deck) -> np.ndarray:
    """Time with d above the deck within each phase's cycle, from its start to the next phase's: the runs of
    fine samples above it, each closed at the interpolated crossings of the deck before its first
    sample and after its last (extrapolated where a run is cut by a cycle's bounds)."""
    out = np.zeros(phases.p.size)
    if above.p.size == 0 or phases.p.size == 0:
        return out
    starts = phases.p
    k0 = np.searchsorted(starts, above.p, side="right") - 1
    k1 = np.searchsorted(starts, above.q, side="right") - 1
    k0 = np.maximum(k0, 0)
    keep = k1 >= 0
    lo, hi = k0[keep], k1[keep] + 1
    win, owner = _ranges(lo, hi)
    p = np.maximum(above.p[keep][owner], starts[win])
    ends = np.append(starts[1:], grid.n)  # exclusive ends of the cycles
    q = np.minimum(above.q[keep][owner], ends[win] - 1)

    def cross(i):  # the crossing of the deck between fine samples i - 1 and i (extrapolated as the definition does)
        ta, tb_ = grid.times(i - 1), grid.times(i)
        ya, yb = grid.values(i - 1, d_c), grid.values(i, d_c)
        with np.errstate(divide="ignore", invalid="ignore"):
            w = np.where(yb != ya, (deck - ya) / (yb - ya), 1.0)
        return ta + w * (tb_ - ta)

    t0 = np.where(p > 0, cross(np.maximum(p, 1)), grid.times(p))
    t1 = np.where(q + 1 < grid.n, cross(np.minimum(q + 1, grid.n - 1)), grid.times(q))
    return np.bincount(win, weights=t1 - t0, minlength=phases.p.size)


def _event_columns(grid: _FineGrid, section: StripSection, runs, pb: dict, pm: dict, d_c, s_c, *, threshold_velocity_m_s):
    """The event columns (keys :data:`EVENT_KEYS`) of a strip, in the order of the definition: phase by
    phase, its bottom pulses, then its momentum event."""
    phases, bruns, mruns, above = runs
    ph_b = np.searchsorted(phases.p, bruns.p, side="right") - 1
    ph_m = np.searchsorted(phases.p, mruns.p, side="right") - 1
    # re-entry of the emerged keel at the start of a bottom pulse, and the threshold rate there
    p = bruns.p
    pa = np.maximum(p - 1, 0)
    da, db = grid.values(pa, d_c), grid.values(p, d_c)
    sa, sb = grid.values(pa, s_c), grid.values(p, s_c)
    reentry = (p > 0) & (da <= 0.0) & (0.0 < db)
    with np.errstate(divide="ignore", invalid="ignore"):
        w = np.where(db != da, (0.0 - da) / (db - da), 1.0)
    rate = np.where(reentry, sa + w * (sb - sa), np.nan)
    slam = reentry & (rate > threshold_velocity_m_s)
    # one momentum event per phase with momentum pulses
    mph, first = np.unique(ph_m, return_index=True)
    last = np.append(first[1:], ph_m.size)[: first.size] - 1
    m_imp = np.bincount(ph_m, weights=pm["impulse"], minlength=phases.p.size)[mph]
    m_peak = np.maximum.reduceat(pm["peak"], first) if mph.size else np.zeros(0)
    m_fine = np.maximum.reduceat(pm["fine_max"], first) if mph.size else np.zeros(0)
    # the first fine sample of the phase with its largest force
    hit = np.flatnonzero(pm["fine_max"] == np.repeat(m_fine, np.diff(np.append(first, ph_m.size))))
    _, first_hit = np.unique(ph_m[hit], return_index=True)
    at = pm["at_max"][hit[first_hit]] if mph.size else np.zeros(0, np.int64)
    m_t = np.where(m_fine > 0, grid.times(at), pm["t0"][first])
    # common columns by phase
    phase_of = np.concatenate([ph_b, mph])
    deck_time = _time_above(grid, phases, above, d_c, section.deck_immersion_m)
    complete = ((phases.p > 0) & (phases.q < grid.n - 1)).astype(int)
    nb = ph_b.size
    order = np.lexsort((np.concatenate([np.arange(nb), np.full(mph.size, nb)]), phase_of))
    cols = {
        "kind": np.concatenate([np.where(slam, "bottom", "bottom_entry").astype(object), np.full(mph.size, "momentum", object)]),
        "t_s": np.concatenate([pb["t0"], m_t]),
        "t_start_s": np.concatenate([pb["t0"], pm["t0"][first]]),
        "t_end_s": np.concatenate([pb["t1"], pm["t1"][last]]),
        "entry_velocity_m_s": np.concatenate([pb["v0"], pm["v0"][first]]),
        "threshold_rate_m_s": np.concatenate([rate, np.full(mph.size, np.nan)]),
        "peak_force_n_m": np.concatenate([pb["peak"], m_peak]),
        "impulse_n_s_m": np.concatenate([pb["impulse"], m_imp]),
        "time_above_deck_s": deck_time[phase_of],
        "complete": complete[phase_of],
    }
    size = order.size
    out = {
        "strip": np.full(size, section.strip, np.int64), "x_m": np.full(size, section.x_m),
        "deadrise_deg": np.full(size, math.degrees(section.deadrise_rad)),
        **{k: v[order] for k, v in cols.items()},
    }
    return {k: out[k] for k in EVENT_KEYS}


def strip_slamming(
    t_s,
    immersion_m,
    immersion_rate_m_s,
    section: StripSection,
    *,
    bottom_model: str,
    momentum_slamming: bool,
    threshold_velocity_m_s: float,
    water_density_kg_m3: float,
    ochi_motter_k0: float | None = None,
    threshold_rate_m_s=None,
    substeps: int = SUBSTEPS,
    as_columns: bool = False,
):
    """Impact forces and slam events of one strip.

    Parameters
    ----------
    t_s : ndarray
        Uniform time axis [s].
    immersion_m, immersion_rate_m_s : ndarray
        Local draught d and its rate of increase Dd/Dt (:func:`immersion_history`) [m, m/s]: the
        rate of the force laws.
    section : StripSection
        The strip's geometry and impact table.
    bottom_model : {"wagner", "von_karman", "ochi_motter", "none"}
        The force law of the bottom region, see the module docstring.
    momentum_slamming : bool
        Whether the momentum force acts above the bottom region.
    threshold_velocity_m_s : float
        Re-entry rate above which a re-entry of the emerged keel is counted as a bottom slam [m/s].
    water_density_kg_m3 : float
        Water density [kg/m^3].
    ochi_motter_k0 : float, optional
        Pressure coefficient of the ``ochi_motter`` model [-].
    threshold_rate_m_s : ndarray, optional
        The rate tested against the threshold: the immersion rate in the ship's frame,
        :math:`-c_{sw}\\,\\partial r/\\partial t`, as Ochi measured it [m/s]; by default
        ``immersion_rate_m_s``.
    substeps : int
        Sub-steps per time step for the force evaluation and the impulses.
    as_columns : bool
        Return the events as columns (dict of arrays) instead of records.

    Returns
    -------
    f_bottom, f_momentum : ndarray
        Forces per unit length at the samples of ``t_s`` [N/m], upward: in the bottom region
        (0 < d < h_b) and above it (h_b <= d < deck).
    events : list of dict, or dict of ndarray
        One per pulse, keys :data:`EVENT_KEYS` (forces in N, not kN).

    Notes
    -----
    The definition: d and the rates are interpolated linearly on a fine grid of ``substeps``
    sub-steps per step (``np.linspace(t[0], t[-1], (nt - 1) substeps + 1)``); the regimes are
    runs of fine samples; a pulse is a run closed at both ends at the interpolated crossing of
    the level (or of a zero rate) that starts or ends it, with the force of the regime there;
    its impulse is the trapezoidal rule over the fine samples and the two ends, its peak the
    largest of them; the events are counted phase by phase (a phase: a run of entering
    samples, its cycle up to the next phase for the time above the deck).

    The computation gives that definition without a loop over samples or pulses and without
    the fine grid of the whole record (10^7 samples a strip for a 3-hour record at 0.01 s): a
    step whose two nodes lie on the same side of every level (0, h_b, the deck, and 0 for the
    rate), not within a tolerance of one, has every fine sample in the regime of its nodes,
    and there the trapezoidal sum of the wedge force :math:`K d\\,\\dot d^2` or of the momentum
    force :math:`S(d)\\,\\dot d^2` (S linear in d between the midpoints of the m_inf table, at
    most one midpoint crossed, S >= 0) over the fine samples is a cubic's sum in closed form;
    the fine samples of every other step (the ends of the regimes, and the steps whose bound of
    the force reaches a pulse's largest known force, for its peak) are evaluated one by one,
    with the very times and interpolation of the fine grid. The forces at the samples are the
    fine grid's to the bit, the events the same, their times and peaks to the bit or nearly and
    their impulses to the rounding of the sums (measured against the definition computed sample
    by sample: 6e-16 relative on the regular-wave cases, 4e-14 on a 1-hour record, whose fine
    sample times carry a rounding of 1e-12 s that the closed forms do not see; the tests hold
    them to 1e-12).
    """
    t = np.asarray(t_s, float)
    d = np.asarray(immersion_m, float)
    v = np.asarray(immersion_rate_m_s, float)
    s = v if threshold_rate_m_s is None else np.asarray(threshold_rate_m_s, float)
    f_bot, f_mom, cols = _strip_records(t, d, v, s, section, bottom_model=bottom_model, momentum_slamming=momentum_slamming,
                                        threshold_velocity_m_s=threshold_velocity_m_s, water_density_kg_m3=water_density_kg_m3,
                                        ochi_motter_k0=ochi_motter_k0, substeps=substeps)
    return f_bot, f_mom, cols if as_columns else _records(cols)


def _records(cols: dict) -> list[dict]:
    """Event columns as one dict per event (Python scalars)."""
    lists = {k: np.asarray(v).tolist() for k, v in cols.items()}
    return [dict(zip(lists, row)) for row in zip(*lists.values())]


# ------------------------------------------------------------------------------ one wave case
def check_options(bottom_model: str, ochi_motter_k0: float | None) -> None:
    """Raise :class:`SlammingError` for an unknown bottom model or a missing Ochi-Motter k0."""
    if bottom_model not in BOTTOM_MODELS:
        raise SlammingError(f"'slamming.bottom_model' = {bottom_model!r}: expected one of {list(BOTTOM_MODELS)}")
    if bottom_model == "ochi_motter" and (ochi_motter_k0 is None or not ochi_motter_k0 > 0):
        raise SlammingError(
            f"'slamming.ochi_motter_k0' = {ochi_motter_k0!r}: the ochi_motter bottom model needs a pressure "
            "coefficient k0 > 0 (no published default could be verified; see twostep.slamming.pressure_impact_force)"
        )


def check_time_axis(t_s) -> np.ndarray:
    """``t_s`` as a float array; :class:`SlammingError` unless it is a uniform axis of at least 3 samples [s]."""
    t = np.asarray(t_s, float)
    if len(t) < 3:
        raise SlammingError(f"relative motion: {len(t)} time samples; expected a time history")
    dt = np.diff(t)
    if np.ptp(dt) > 1e-6 * dt.mean() + 1e-12 or dt.min() <= 0:
        raise SlammingError(f"relative motion: time steps from {dt.min()!r} to {dt.max()!r} s; expected a uniform time axis")
    return t


def slam_strips(
    t_s, relative_motion_m, relative_velocity_m_s, sections: list[StripSection], *,
    relative_rate_m_s=None, length_m: float, water_density_kg_m3: float, threshold_velocity_coefficient: float, bottom_model: str,
    ochi_motter_k0: float | None, momentum_slamming: bool, swell_up_factor: float, as_columns: bool = False,
):
    """Impact forces and slam events of the strips ``sections`` in one wave case or one record of a sea state.

    Parameters
    ----------
    t_s : ndarray, shape (nt,)
        Uniform time axis [s].
    relative_motion_m, relative_velocity_m_s : ndarray, shape (n, nt)
        Relative motion r (hull up relative to the water) [m] and its substantial derivative
        Dr/Dt [m/s] of each of the n strips: the rate of the force laws.
    relative_rate_m_s : ndarray, shape (n, nt), optional
        The rate of the relative motion in the ship's frame, :math:`\\partial r/\\partial t`
        [m/s], on which Ochi's threshold is tested; by default ``relative_velocity_m_s``.
    sections : list of StripSection
        The n strips.
    length_m, water_density_kg_m3 : float
        Lpp (for Ochi's threshold, :func:`threshold_velocity`) [m] and water density [kg/m^3].
    threshold_velocity_coefficient, bottom_model, ochi_motter_k0, momentum_slamming, swell_up_factor
        The keys of the ``slamming`` config section (see the schema).
    as_columns : bool
        Return the events as columns (dict of arrays, keys :data:`EVENT_KEYS`) instead of records:
        a long record holds 10^4 events and more.

    Returns
    -------
    f_bottom, f_momentum : ndarray, shape (n, nt)
        Forces per unit length [N/m], upward.
    events : list of dict, or dict of ndarray
        The events of every strip, strip after strip, keys :data:`EVENT_KEYS` (:func:`strip_slamming`).
    """
    check_options(bottom_model, ochi_motter_k0)
    t = check_time_axis(t_s)
    r, v = np.asarray(relative_motion_m, float), np.asarray(relative_velocity_m_s, float)
    w = v if relative_rate_m_s is None else np.asarray(relative_rate_m_s, float)
    if r.shape != (len(sections), len(t)) or v.shape != r.shape or w.shape != r.shape:
        raise SlammingError(f"relative motion: histories of shape {r.shape} and {v.shape}; expected ({len(sections)}, {len(t)})")
    v_star = threshold_velocity(length_m, threshold_velocity_coefficient)
    log.info(
        "%d strips from x = %.2f m; threshold %.3f m/s; bottom model %s; momentum %s; swell-up %.3f",
        len(sections), sections[0].x_m if sections else float("nan"), v_star, bottom_model, momentum_slamming, swell_up_factor,
    )
    f_bottom, f_momentum, cols = np.empty(r.shape), np.empty(r.shape), []
    grid, work = _FineGrid(t, SUBSTEPS), {"b": {}, "m": {}}
    d, dd, rate = np.empty(t.size), np.empty(t.size), np.empty(t.size)  # reused strip after strip
    for i, sec in enumerate(sections):
        immersion_history(r[i], v[i], sec.draught_m, swell_up_factor=swell_up_factor, out=(d, dd))
        np.multiply(w[i], -swell_up_factor, out=rate)
        _, _, ev = _strip_records(
            t, d, dd, rate, sec, bottom_model=bottom_model, momentum_slamming=momentum_slamming,
            threshold_velocity_m_s=v_star, water_density_kg_m3=water_density_kg_m3, ochi_motter_k0=ochi_motter_k0,
            substeps=SUBSTEPS, out=(f_bottom[i], f_momentum[i]), grid=grid, work=work,
        )
        cols.append(ev)
        log.info(
            "strip %d x = %.2f m: T %.3f m, deck immersion %.3f m, deadrise %.1f deg; min d %.3f m, max d %.3f m; "
            "%d bottom slams, %d bottom entries below the threshold, %d momentum events",
            sec.strip, sec.x_m, sec.draught_m, sec.deck_immersion_m, math.degrees(sec.deadrise_rad), d.min(), d.max(),
            *(int(np.count_nonzero(ev["kind"] == k)) for k in ("bottom", "bottom_entry", "momentum")),
        )
    events = {k: np.concatenate([c[k] for c in cols]) if cols else np.zeros(0) for k in EVENT_KEYS}
    return f_bottom, f_momentum, events if as_columns else _records(events)
