"""Conformal mapping of ship sections: contour clean-up, Lewis forms and the close-fit mapping.

What
    The part of a section contour below the waterline is mapped onto the exterior of the unit
    circle, Z = M (zeta + sum a_{2n-1} zeta^-(2n-1)), so that the radiation problem of the section
    can be solved by multipoles (:mod:`twostep.multipole`). :func:`map_section` is the entry point:
    it cleans the contour, cuts it at the waterline and returns a :class:`Mapping` whose breadth
    and draught are those of the section and whose area is within 1 % of it.

How
    :func:`lewis_mapping` is the two-term (Lewis) form from breadth, draught and area in closed
    form; :func:`close_fit_mapping` fits any number of odd terms in least squares to the offsets,
    with breadth, draught and (optionally) area imposed as constraints, alternating the linear
    fit with Newton steps of the contour parameters of the offset points. :func:`map_section`
    tries the close fit with fewer and fewer terms, then the Lewis form, and logs every fallback
    (never silently); a candidate must be univalent (:func:`is_univalent`).

Coordinates: X horizontal (half-breadth, X >= 0 on the half section), Y vertical, up, with Y = 0
at the waterline of the mapping; the fluid is Y < 0. The contours given to :func:`clean_contour`
and :func:`immersed_contour` are in the hull's coordinates (half-breadth, height above the baseline).

References
----------
.. [1] Lewis, F.M., 1929. The inertia of the water surrounding a vibrating ship. Trans. SNAME 37,
   1-20.
.. [2] Landweber, L., de Macagno, M.C., 1957. Added mass of two-dimensional forms oscillating in
   a free surface. J. Ship Research 1(3), 20-30.
.. [3] von Kerczek, C., Tuck, E.O., 1969. The representation of ship hulls by conformal mapping
   functions. J. Ship Research 13(4), 284-298.
.. [4] Journee, J.M.J., Massie, W.W., 2001. Offshore Hydromechanics. TU Delft.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np

log = logging.getLogger(__name__)

#: Relative area error above which a close-fit mapping is rejected [-].
AREA_TOLERANCE = 0.01


class SectionError(ValueError):
    """A section contour that cannot describe a ship section."""


# ================================================================================ geometry
def clean_contour(half_breadth_m, z_m) -> tuple[np.ndarray, np.ndarray]:
    """Drop repeated points of a contour and check that it starts on the centreline.

    Parameters
    ----------
    half_breadth_m : array_like
        Half-breadths from the keel up [m]; the first must be 0.
    z_m : array_like
        Heights of the points, non-decreasing [m].

    Returns
    -------
    y, z : ndarray
        The contour without consecutive duplicate points [m].
    """
    y = np.asarray(half_breadth_m, dtype=float)
    z = np.asarray(z_m, dtype=float)
    if y.shape != z.shape or y.ndim != 1 or y.size < 2:
        raise SectionError(f"a contour needs matching 1-D half-breadth and height arrays, got {y.shape}, {z.shape}")
    if not (np.all(np.isfinite(y)) and np.all(np.isfinite(z))):
        raise SectionError("contour points must be finite")
    if np.any(np.diff(z) < -1e-9):
        raise SectionError("contour heights must be non-decreasing from the keel up")
    if np.any(y < -1e-9):
        raise SectionError(f"half-breadths must be >= 0, got min {y.min()!r}")
    y = np.clip(y, 0.0, None)
    keep = np.ones(y.size, dtype=bool)
    keep[1:] = (np.abs(np.diff(y)) > 1e-9) | (np.abs(np.diff(z)) > 1e-9)
    y, z = y[keep], z[keep]
    if y[0] > 1e-6:
        raise SectionError(f"a contour must start on the centreline at the keel, half-breadth {y[0]!r}")
    y[0] = 0.0
    return y, z


def immersed_contour(y, z, level_m: float) -> tuple[np.ndarray, np.ndarray]:
    """The part of a contour at or below ``level_m``, closed by the point at that height.

    The contour is piecewise linear; heights are non-decreasing, so the cut is the first
    crossing. Returns half-breadths and heights [m] (empty arrays if the keel is above).
    """
    if level_m <= z[0]:
        return np.zeros(0), np.zeros(0)
    below = z < level_m
    k = int(np.argmin(below)) if not below.all() else z.size  # first point at/above level
    if k == z.size:  # the whole contour is below: close at the top point
        return y.copy(), z.copy()
    z0, z1, y0, y1 = z[k - 1], z[k], y[k - 1], y[k]
    t = 0.0 if z1 == z0 else (level_m - z0) / (z1 - z0)
    yl = y0 + t * (y1 - y0)
    return np.append(y[:k], yl), np.append(z[:k], level_m)


def half_area(y, z) -> float:
    """Area between a half contour (from the centreline keel to its top point) and the axis [m^2].

    Shoelace formula on the polygon keel -> contour -> (0, z_top) -> keel.
    """
    if y.size < 2:
        return 0.0
    xs = np.append(y, 0.0)
    ys = np.append(z, z[-1])
    return 0.5 * abs(float(np.sum(xs * np.roll(ys, -1) - np.roll(xs, -1) * ys)))


# ================================================================================ mapping
@dataclass(frozen=True)
class Mapping:
    """A conformal mapping of a section: Z = M (zeta + sum a_{2n-1} zeta^-(2n-1)).

    Attributes
    ----------
    scale_m : float
        Scale factor M [m].
    coefficients : ndarray
        a1, a3, a5, ... [-].
    kind : str
        ``close_fit``, ``lewis`` or ``lewis_clipped`` (area coefficient clipped into the
        Lewis limits).
    breadth_m, draught_m, area_m2 : float
        Of the section that was fitted [m], [m^2].
    """

    scale_m: float
    coefficients: np.ndarray
    kind: str
    breadth_m: float
    draught_m: float
    area_m2: float

    @property
    def n_terms(self) -> int:
        return int(self.coefficients.size)

    @property
    def mapped_area_m2(self) -> float:
        return mapped_area(self.scale_m, self.coefficients)

    @property
    def area_error(self) -> float:
        return self.mapped_area_m2 / self.area_m2 - 1.0 if self.area_m2 > 0 else 0.0


def _basis(theta, n_terms):
    """X and Y basis functions of the mapping: X = sum c_k BX_k, Y = sum c_k BY_k, c = M [1, a1, a3..]."""
    theta = np.asarray(theta, dtype=float)
    k = np.arange(n_terms + 1)
    order = np.where(k == 0, 1, 2 * k - 1)[:, None]
    sign = np.where(k == 0, 1.0, (-1.0) ** (k + 1))[:, None]
    bx = sign * np.sin(order * theta)
    by = np.where(k[:, None] == 0, -np.cos(theta), sign * np.cos(order * theta))
    dbx = sign * order * np.cos(order * theta)
    dby = np.where(k[:, None] == 0, np.sin(theta), -sign * order * np.sin(order * theta))
    return bx, by, dbx, dby


def mapping_xy(theta, scale_m: float, coefficients) -> tuple[np.ndarray, np.ndarray]:
    """Contour of a mapping at parameter theta (0 keel, pi/2 waterline): X, Y [m].

    Notes
    -----
    X = M [(1 + a1) sin t - a3 sin 3t + a5 sin 5t - ...],
    Y = -M [(1 - a1) cos t + a3 cos 3t - a5 cos 5t + ...]  (METHODS.md 1.2).
    """
    a = np.asarray(coefficients, dtype=float)
    c = scale_m * np.concatenate([[1.0], a])
    bx, by, _, _ = _basis(theta, a.size)
    return c @ bx, c @ by


def mapped_area(scale_m: float, coefficients) -> float:
    """Area of the mapped section below the waterline [m^2]: (pi/2) M^2 [1 - sum (2n-1) a_{2n-1}^2]."""
    a = np.asarray(coefficients, dtype=float)
    n = np.arange(1, a.size + 1)
    return 0.5 * np.pi * scale_m**2 * (1.0 - np.sum((2 * n - 1) * a**2))


def infinite_frequency_added_mass(scale_m: float, coefficients, rho_kg_m3: float) -> float:
    """Heave added mass of a mapped section at infinite frequency (phi = 0 on the free surface) [kg/m].

    Notes
    -----
    a33(inf) = (rho pi / 2) M^2 [(1 + a1)^2 + sum_{n>=2} (2n-1) a_{2n-1}^2]
    (Landweber & de Macagno 1957; METHODS.md 1.1).
    """
    a = np.asarray(coefficients, dtype=float)
    n = np.arange(1, a.size + 1)
    rest = np.sum(((2 * n - 1) * a**2)[1:])
    return 0.5 * rho_kg_m3 * np.pi * scale_m**2 * ((1.0 + a[0]) ** 2 + rest)


def is_univalent(scale_m: float, coefficients, *, n_check: int = 721) -> bool:
    """True if the mapping is one-to-one outside the unit circle and its contour stays in X >= 0, Y <= 0.

    The critical points (dZ/dzeta = 0) must lie inside the unit circle: the roots s = zeta^2 of
    s^N - a1 s^(N-1) - 3 a3 s^(N-2) - ... - (2N-1) a_{2N-1} must satisfy |s| <= 1. The contour
    must also not cross the centreline or rise above the waterline.
    """
    a = np.asarray(coefficients, dtype=float)
    if not np.all(np.isfinite(a)) or not np.isfinite(scale_m) or scale_m <= 0:
        return False
    n = np.arange(1, a.size + 1)
    poly = np.concatenate([[1.0], -(2 * n - 1) * a])
    if np.any(np.abs(np.roots(poly)) > 1.0 + 1e-9):
        return False
    th = np.linspace(0.0, 0.5 * np.pi, n_check)
    x, y = mapping_xy(th, scale_m, a)
    size = scale_m * (1 + np.sum(np.abs(a)))
    return bool(np.all(x[1:] >= -1e-6 * size) and np.all(y[:-1] <= 1e-6 * size))


def lewis_limits(h0: float) -> tuple[float, float]:
    """Range of area coefficients sigma = S/(B T) a Lewis form can take, for H0 = B/(2T) [-].

    Notes
    -----
    sigma_min = (3 pi/32)(2 - 1/H0) for H0 >= 1, (3 pi/32)(2 - H0) for H0 <= 1;
    sigma_max = (pi/32)(10 + H0 + 1/H0) (Journee & Massie 2001; METHODS.md 1.1).
    """
    smin = 3 * np.pi / 32 * (2 - 1 / h0) if h0 >= 1 else 3 * np.pi / 32 * (2 - h0)
    smax = np.pi / 32 * (10 + h0 + 1 / h0)
    return float(smin), float(smax)


def lewis_mapping(breadth_m: float, draught_m: float, area_m2: float) -> Mapping:
    """Lewis mapping (a1, a3) with the given breadth, draught and area.

    The area coefficient is clipped into the Lewis limits (inside by 0.1 %, and below 0.995
    at the top) when it lies outside; ``kind`` is then ``lewis_clipped``.

    Notes
    -----
    C1 = (3 + 4 sigma/pi) + (1 - 4 sigma/pi) ((H0 - 1)/(H0 + 1))^2,
    a3 = (-C1 + 3 + sqrt(9 - 2 C1)) / C1,  a1 = (1 + a3)(H0 - 1)/(H0 + 1),
    M = B / (2 (1 + a1 + a3))  (von Kerczek & Tuck 1969; METHODS.md 1.1).
    """
    h0 = 0.5 * breadth_m / draught_m
    sigma = area_m2 / (breadth_m * draught_m)
    smin, smax = lewis_limits(h0)
    lo = smin + 1e-3 * (smax - smin)
    hi = min(smax - 1e-3 * (smax - smin), 0.995)
    kind = "lewis"
    if not lo <= sigma <= hi:
        sigma = float(np.clip(sigma, lo, hi))
        kind = "lewis_clipped"
    r = (h0 - 1) / (h0 + 1)
    c1 = (3 + 4 * sigma / np.pi) + (1 - 4 * sigma / np.pi) * r**2
    a3 = (-c1 + 3 + np.sqrt(max(9 - 2 * c1, 0.0))) / c1
    a1 = (1 + a3) * r
    m = 0.5 * breadth_m / (1 + a1 + a3)
    return Mapping(float(m), np.array([a1, a3]), kind, breadth_m, draught_m, area_m2)


def _resample(y, z, n):
    """n points equally spaced in arc length along a polyline."""
    s = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(y), np.diff(z)))])
    t = np.linspace(0.0, s[-1], n)
    return np.interp(t, s, y), np.interp(t, s, z), t / s[-1]


def close_fit_mapping(
    y, z, waterline_z_m: float, n_terms: int, *, n_points: int = 40, n_iter: int = 24, exact_area: bool = True
) -> Mapping:
    """Least-squares close-fit mapping of a half contour below the waterline; breadth and draught exact.

    Parameters
    ----------
    y, z : ndarray
        The immersed half contour from the keel (y = 0) to the waterline point [m].
    waterline_z_m : float
        Height of the waterline [m] (the last point's height).
    n_terms : int
        Number of odd coefficients a1, a3, ... (2 gives a Lewis-like two-term fit).
    exact_area : bool
        Also impose the section area (from the second half of the iterations on).

    Notes
    -----
    Alternates (1) the linear least-squares problem for c = M [1, a1, a3, ...] at fixed
    parameters theta_i, with the equality constraints X(pi/2) = B/2, Y(0) = -T and, linearised
    about the previous iterate, (pi/2)(c0^2 - sum (2n-1) c_n^2) = S (Lagrange multipliers), and
    (2) one Newton step per point moving theta_i to the foot of the normal from the offset point
    to the mapped contour (METHODS.md 1.2; von Kerczek & Tuck 1969). The initial theta_i are
    proportional to the arc length; the end points keep theta = 0 and pi/2.
    """
    ys, zs, frac = _resample(y, z, n_points)
    px, py = ys, zs - waterline_z_m
    half_b, draught = float(px[-1]), float(-py[0])
    area = 2 * half_area(y, z)
    theta = 0.5 * np.pi * frac
    nc = n_terms + 1
    bx_w, _, _, _ = _basis(np.array([0.5 * np.pi]), n_terms)
    _, by_k, _, _ = _basis(np.array([0.0]), n_terms)
    order = np.concatenate([[-1.0], 2.0 * np.arange(1, n_terms + 1) - 1.0])  # area weights -(2n-1)
    b_vec = np.concatenate([px, py])
    c = None
    for it in range(n_iter):
        bx, by, dbx, dby = _basis(theta, n_terms)
        a_mat = np.hstack([bx, by]).T  # (2n, nc)
        rows = [bx_w[:, 0], by_k[:, 0]]
        vals = [half_b, -draught]
        if exact_area and c is not None and it >= n_iter // 2:
            grad = -np.pi * order * c  # d/dc of (pi/2) sum(-(2n-1) c_n^2)
            s_now = -0.5 * np.pi * np.sum(order * c**2)
            rows.append(grad)
            vals.append(area - s_now + grad @ c)
        cons = np.vstack(rows)
        ncon = cons.shape[0]
        kkt = np.zeros((nc + ncon, nc + ncon))
        kkt[:nc, :nc] = a_mat.T @ a_mat
        kkt[:nc, nc:] = cons.T
        kkt[nc:, :nc] = cons
        sol = np.linalg.solve(kkt, np.concatenate([a_mat.T @ b_vec, vals]))
        c = sol[:nc]
        # Newton step of theta_i towards the foot of the normal from the offset point
        x, yy = c @ bx, c @ by
        dx, dy = c @ dbx, c @ dby
        ddx, ddy = -(c * np.concatenate([[1.0], order[1:] ** 2])) @ bx, -(c * np.concatenate([[1.0], order[1:] ** 2])) @ by
        ex, ey = x - px, yy - py
        grad_t = ex * dx + ey * dy
        hess = dx**2 + dy**2 + ex * ddx + ey * ddy
        step = np.where(hess > 0, grad_t / np.where(hess > 0, hess, 1.0), 0.0)
        new = np.clip(theta - np.clip(step, -0.1, 0.1), 0.0, 0.5 * np.pi)
        new[0], new[-1] = 0.0, 0.5 * np.pi
        theta = np.maximum.accumulate(new)
    m = float(c[0])
    a = c[1:] / m if m > 0 else np.full(n_terms, np.nan)
    return Mapping(m, a, "close_fit", 2 * half_b, draught, area)


def map_section(half_breadth_m, z_m, waterline_z_m: float, *, n_terms: int = 4, name: str = "section") -> Mapping:
    """Conformal mapping of the part of a section below the waterline, with logged fallbacks.

    Parameters
    ----------
    half_breadth_m, z_m : array_like
        The section contour from the keel (half-breadth 0) up [m].
    waterline_z_m : float
        Height of the waterline above the baseline [m].
    n_terms : int
        Odd mapping coefficients of the close fit (``hydro.mapping_terms``; 2 is Lewis).
    name : str
        Names the section in the warnings (e.g. ``strip 39 (x = 172.79 m)``).

    Returns
    -------
    Mapping
        Reproduces the breadth and draught exactly; the area within 1 % unless a fallback
        was needed (then a warning names the section).

    Notes
    -----
    Tries the close fit with ``n_terms`` terms, then fewer terms down to 3, then the Lewis form
    (exact area when the area coefficient is within the Lewis limits). A fit is accepted when
    it is univalent (:func:`is_univalent`) and its area is within 1 %. If none is accepted, the
    univalent candidate with the smallest area error is used (a Lewis form with the area
    coefficient clipped into the Lewis limits is always univalent), with a warning.
    """
    y, z = clean_contour(half_breadth_m, z_m)
    yi, zi = immersed_contour(y, z, waterline_z_m)
    if yi.size < 2:
        raise SectionError(f"{name}: the keel is not below the waterline z = {waterline_z_m!r} m")
    breadth = 2 * yi[-1]
    draught = waterline_z_m - zi[0]
    area = 2 * half_area(yi, zi)
    reasons = []
    if breadth < 1e-3 * draught:
        log.warning(
            "%s: waterline breadth %.4g m is too small to map; a breadth of %.4g m (1e-3 of the draught) is used",
            name, breadth, 1e-3 * draught,
        )
        breadth = 1e-3 * draught
        area = max(area, 1e-6 * breadth * draught)
        yi = yi.copy()
        yi[-1] = 0.5 * breadth
    candidates = []
    for n in range(max(n_terms, 2), 2, -1):
        try:
            mp = close_fit_mapping(yi, zi, waterline_z_m, n)
        except (np.linalg.LinAlgError, ValueError) as err:  # pragma: no cover - defensive
            reasons.append(f"{n}-term fit failed ({err})")
            continue
        if not is_univalent(mp.scale_m, mp.coefficients):
            reasons.append(f"{n}-term fit not univalent")
            continue
        candidates.append(mp)
        if abs(mp.area_error) <= AREA_TOLERANCE:
            if reasons:
                log.warning("%s: %s; using the %d-term close fit", name, "; ".join(reasons), n)
            return mp
        reasons.append(f"{n}-term fit area error {100 * mp.area_error:+.1f} %")
    lew = lewis_mapping(breadth, draught, area)
    candidates.append(lew)
    if lew.kind == "lewis" and n_terms == 2:
        return lew
    if lew.kind == "lewis":
        log.warning("%s: %s; falling back to the Lewis form", name, "; ".join(reasons))
        return lew
    best = min(candidates, key=lambda mp: abs(mp.area_error))
    log.warning(
        "%s: %s; Lewis area coefficient %.3f outside the Lewis limits; using the %s mapping "
        "(%d terms) with area error %+.1f %%",
        name, "; ".join(reasons + ["no mapping reproduces the area"]), area / (breadth * draught),
        best.kind, best.n_terms, 100 * best.area_error,
    )
    return best
