"""Sectional hydrodynamics: conformal mapping, Ursell-Tasai coefficients, impact added mass.

References used as oracles (each test names its own):

* Vugts, J.H., 1968. The hydrodynamic coefficients for swaying, heaving and rolling cylinders
  in a free surface. Int. Shipbuilding Progress 15(167), 251-276: the analytic (Ursell-Porter)
  curves of the heaving semicircle in its figures, as digitized by R. Castro in
  ``rodpcastro/rodpcastro.github.io``,
  ``content/posts/0011_bem_irregular_frequency/files/references/azz_analytical.csv`` and
  ``bzz_analytical.csv`` (x = omega sqrt(a/g), y = a33/(rho pi a^2/2) and
  b33/(rho pi a^2/2) sqrt(a/g)). No printed table of Ursell (1949), Porter (1960), Frank (1967)
  or Vugts (1968) was found in the sources at hand; the digitizing resolution is about 0.005 in
  the ordinate, so points with ordinates below 0.4 are not used at the 2 % tolerance.
* Korotkin, A.I., 2009. Added Masses of Ship Structures. Springer, section 5 (floating circular
  cylinder immersed to a depth H): lambda33 = rho R^2 [pi sin^2(alpha) (1 + 2k^2)/(6 k^2) - alpha
  + sin(2 alpha)/2], alpha half the immersed arc, k = 1 - alpha/pi.
* The exact added mass of the wedge from the Schwarz-Christoffel map of the rhombus (computed in
  the test, independently of the panel method).
* Identities: the energy identity b33 = rho g^2 A^2 / omega^3, the infinite-frequency limit of
  the mapping (METHODS.md 1.1), von Karman's flat-plate value rho pi c^2 / 2.
"""

from __future__ import annotations

import logging

import numpy as np
import pandas as pd
import pytest
from scipy.integrate import quad
from scipy.special import exp1

from twostep import GRAVITY_M_S2 as G
from twostep import hull, impact, io, mapping, multipole
from twostep.config import embedded_offsets
from twostep.offsets import read_offsets
from twostep.stages import Paths, run_stage

RHO = 1025.0


# ------------------------------------------------------------------------------ shapes
def semicircle(radius=1.0, top=None, n=200):
    """Circle contour from the keel (z = 0) up to ``top`` (default: the waterline z = radius)."""
    top = radius if top is None else top
    th = np.linspace(0.0, np.arccos(1.0 - top / radius), n)
    return radius * np.sin(th), radius * (1.0 - np.cos(th))


def lewis_contour(breadth, draught, sigma, n=200):
    mp = mapping.lewis_mapping(breadth, draught, sigma * breadth * draught)
    assert mp.kind == "lewis"
    th = np.linspace(0.0, 0.5 * np.pi, n)
    x, y = mapping.mapping_xy(th, mp.scale_m, mp.coefficients)
    return np.clip(x, 0, None), y + draught, mp


def rectangle(half_breadth, height, n_side=60, n_bottom=60):
    yb = np.linspace(0.0, half_breadth, n_bottom)
    zs = np.linspace(0.0, height, n_side)[1:]
    return np.concatenate([yb, np.full(zs.size, half_breadth)]), np.concatenate([np.zeros(n_bottom), zs])


def bilge_section(half_breadth, bilge_radius, height, n=80):
    """Flat bottom, circular bilge, vertical side."""
    flat = half_breadth - bilge_radius
    yb = np.linspace(0.0, flat, n)
    th = np.linspace(0.0, 0.5 * np.pi, n)[1:]
    ya = flat + bilge_radius * np.sin(th)
    za = bilge_radius * (1 - np.cos(th))
    zs = np.linspace(bilge_radius, height, n)[1:]
    return (
        np.concatenate([yb, ya, np.full(zs.size, half_breadth)]),
        np.concatenate([np.zeros(n), za, zs]),
    )


def s175_contours():
    """The S175 strips (40) with the hull stage's functions, independent of results/."""
    stations = read_offsets(embedded_offsets(), draught_m=9.5)
    strips, contours = hull.build_strips(stations, n_strips=40, draught_m=9.5, depth_m=15.4, breadth_m=25.4)
    return pd.DataFrame(hull.contour_table(strips, contours)), pd.DataFrame(hull.section_table(strips))


# ------------------------------------------------------------------------------ E1
def test_exp1_matches_scipy_in_the_third_quadrant():
    rng = np.random.default_rng(0)
    r = np.concatenate([rng.random(20000) * 300, np.linspace(1e-6, 300, 1000)])
    ang = np.concatenate([-0.5 * np.pi - rng.random(20000) * 0.5 * np.pi, np.full(1000, -np.pi + 1e-13)])
    u = r * np.exp(1j * ang)
    ref = np.exp(u) * exp1(u)
    got = multipole.scaled_exp1_third_quadrant(u)
    assert np.all(np.isfinite(got))
    assert np.max(np.abs(got / ref - 1)) < 1e-8


# ------------------------------------------------------------------------------ semicircle
VUGTS_A33 = [  # omega sqrt(a/g), a33/(rho pi a^2/2): Vugts 1968, digitized (see module docstring)
    (0.4134, 1.0788), (0.4719, 0.9367), (0.5239, 0.8398), (0.6440, 0.6912), (0.7705, 0.6137),
    (0.8872, 0.5943), (1.0103, 0.6072), (1.2047, 0.6589), (1.4055, 0.7235), (1.6129, 0.7752),
]
VUGTS_B33 = [  # omega sqrt(a/g), b33/(rho pi a^2/2) sqrt(a/g)
    (0.2272, 0.4528), (0.3254, 0.5461), (0.4079, 0.5976), (0.4619, 0.6139), (0.5128, 0.6173),
    (0.5669, 0.6143), (0.7071, 0.5699), (0.9081, 0.4520),
]


@pytest.mark.parametrize("radius", [1.0, 12.7])
def test_heaving_semicircle_against_ursell_as_published_by_vugts(radius):
    mp = mapping.map_section(*semicircle(radius), radius, n_terms=4)
    assert np.allclose(mp.coefficients, 0.0, atol=1e-3)
    area = 0.5 * np.pi * radius**2
    for table, which in ((VUGTS_A33, 0), (VUGTS_B33, 1)):
        w = np.array([t[0] for t in table])
        ref = np.array([t[1] for t in table])
        out = multipole.heave_coefficients(mp.scale_m, mp.coefficients, w * np.sqrt(G / radius), rho_kg_m3=RHO)
        val = out[0] / (RHO * area) if which == 0 else out[1] / (RHO * area) * np.sqrt(radius / G)
        assert np.max(np.abs(val / ref - 1)) < 0.02, (which, val / ref - 1)


def _sections_for_identities():
    shapes = [("semicircle", *semicircle(1.0), 1.0)]
    for bt, sig in [(1.0, 0.6), (1.0, 0.99), (2.0, 0.8), (4.0, 0.9), (2.5, 0.5)]:
        y, z, _ = lewis_contour(bt, 1.0, sig)
        shapes.append((f"Lewis B/T={bt} sigma={sig}", y, z, 1.0))
    con, _ = s175_contours()
    for strip in (2, 10, 20, 33, 39):
        c = con[con.strip == strip]
        shapes.append((f"S175 strip {strip}", c.half_breadth_m.to_numpy(), c.z_m.to_numpy(), 9.5))
    return shapes


def test_energy_identity_and_infinite_frequency_limit_for_every_section():
    """b33 = rho g^2 A^2/omega^3 (METHODS.md 1.3d), and a33 -> a33(inf) of the mapping (1.1).

    The multipole expansion converges algebraically at high frequency (the free-surface
    singularity at the waterline), so the identity is checked to 1 % where the damping is
    significant (b33' > 0.01) and to 1e-3 of the peak damping elsewhere.
    """
    for name, y, z, wl in _sections_for_identities():
        mp = mapping.map_section(y, z, wl, n_terms=4, name=name)
        half_b = 0.5 * mp.breadth_m
        omega = np.linspace(0.05, 5.0, 150) * np.sqrt(G / half_b)
        a33, b33, amp = multipole.heave_coefficients(mp.scale_m, mp.coefficients, omega, rho_kg_m3=RHO)
        energy = RHO * G**2 * amp**2 / omega**3
        scale = RHO * mp.area_m2 * np.sqrt(G / half_b)
        big = b33 / scale > 0.01
        assert big.sum() > 10 or name == "S175 strip 39", name  # the FP bulb: small damping
        assert np.all(np.abs(b33[big] / energy[big] - 1) < 0.01), name
        assert np.all(np.abs(b33 - energy) < 0.01 * b33.max()), name
        assert np.all(b33 > 0) and np.all(amp > 0), name
        a_inf = mapping.infinite_frequency_added_mass(mp.scale_m, mp.coefficients, RHO)
        hi = np.array([50.0, 200.0]) * np.sqrt(G / half_b)  # K B/2 = 50 and 200
        a_hi = multipole.heave_coefficients(mp.scale_m, mp.coefficients, hi, rho_kg_m3=RHO)[0]
        err = np.abs(a_hi / a_inf - 1)
        assert err[1] < 0.005 and err[1] < err[0], (name, err)


def test_infinite_frequency_added_mass_of_the_mapping_against_the_panel_method():
    """Two independent routes to a33(inf) of Lewis forms across B/T 1-4 and sigma 0.5-0.99.

    No published table of Lewis-form coefficients (Tasai, Grim, Journee) was found in the
    sources at hand; the analytic value of the mapping (Landweber & de Macagno 1957, METHODS.md
    1.1) is compared with the Rankine panel method of this module applied to the Lewis contour.
    """
    for bt in (1.0, 2.0, 3.0, 4.0):
        smin, smax = mapping.lewis_limits(bt / 2)
        for sig in (0.5, 0.6, 0.7, 0.8, 0.9, 0.99):
            if not smin + 0.02 < sig < min(smax, 0.995):
                continue
            y, z, mp = lewis_contour(bt, 1.0, sig, n=400)
            if np.any(np.diff(z) < 0):
                continue  # very full, wide Lewis forms have their lowest point off the centreline
            analytic = mapping.infinite_frequency_added_mass(mp.scale_m, mp.coefficients, RHO)
            _, m, _ = impact.impact_added_mass(y, z, draughts_m=[0.0, 0.5, 1.0], rho_kg_m3=RHO, n_panels=64)
            assert abs(m[-1] / analytic - 1) < 0.005, (bt, sig, m[-1] / analytic)
    # the value quoted in METHODS.md 1.1: B/T = 2, sigma = 0.6 -> a1 = 0, a3 = 0.1194, C = 0.8322
    mp = mapping.lewis_mapping(2.0, 1.0, 1.2)
    assert mp.coefficients == pytest.approx([0.0, 0.1194], abs=2e-4)
    c_inf = mapping.infinite_frequency_added_mass(mp.scale_m, mp.coefficients, 1.0) / (np.pi * 4 / 8)
    assert c_inf == pytest.approx(0.8322, abs=2e-4)


def test_rectangle_has_no_irregular_frequency():
    """B/T = 2: a source method has an irregular frequency at nu = (pi/B) coth(pi T/B); the
    multipole method must be smooth there (no spike in the second differences)."""
    b, t = 2.0, 1.0
    y, z = rectangle(b / 2, 1.5 * t)
    mp = mapping.map_section(y, z, t, n_terms=4, name="rectangle")
    assert mp.breadth_m == pytest.approx(b) and mp.draught_m == pytest.approx(t)
    assert abs(mp.area_error) < 0.01
    nu_irr = np.pi / b / np.tanh(np.pi * t / b)
    omega = np.sqrt(G * nu_irr * np.linspace(0.7, 1.3, 121))
    a33, b33, amp = multipole.heave_coefficients(mp.scale_m, mp.coefficients, omega, rho_kg_m3=RHO)
    for f in (a33, b33):
        d2 = np.abs(np.diff(f, 2))
        d1 = np.abs(np.diff(f))
        # smooth: second differences tiny against the values and against the first differences
        assert d2.max() < 1e-3 * np.abs(f).max()
        assert d2.max() < 0.1 * d1.max()
    assert np.all(np.abs(b33 / (RHO * G**2 * amp**2 / omega**3) - 1) < 0.01)


# ------------------------------------------------------------------------------ mapping
def test_mapping_of_s175_sections_is_exact_in_breadth_draught_and_area():
    con, sec = s175_contours()
    for row in sec.itertuples():
        c = con[con.strip == row.strip]
        mp = mapping.map_section(c.half_breadth_m, c.z_m, 9.5, n_terms=4, name=f"strip {row.strip}")
        assert mapping.is_univalent(mp.scale_m, mp.coefficients)
        th = np.array([0.0, 0.5 * np.pi])
        x, yv = mapping.mapping_xy(th, mp.scale_m, mp.coefficients)
        assert x[1] == pytest.approx(0.5 * row.breadth_m, rel=1e-9, abs=1e-9)
        assert -yv[0] == pytest.approx(row.draught_m, rel=1e-9)
        assert abs(mp.mapped_area_m2 / row.area_m2 - 1) < 0.01, row.strip


@pytest.mark.parametrize("n_terms", [2, 3, 4, 6])
def test_mapping_of_a_lewis_form_recovers_it(n_terms):
    y, z, mp0 = lewis_contour(2.0, 1.0, 0.8)
    mp = mapping.map_section(y, z, 1.0, n_terms=n_terms)
    th = np.linspace(0, 0.5 * np.pi, 50)
    x0, y0 = mapping.mapping_xy(th, mp0.scale_m, mp0.coefficients)
    x1, y1 = mapping.mapping_xy(th, mp.scale_m, mp.coefficients)
    assert np.max(np.hypot(x1 - x0, y1 - y0)) < 5e-3
    assert abs(mp.area_error) < 1e-3


def test_unmappable_section_falls_back_with_a_warning_naming_it(caplog):
    """A bulb below a waterline half-breadth of 0.1 m (the S175 FP strip type): the Lewis form
    (n_terms = 2) cannot reach its area coefficient; the mapping falls back, warns, stays finite."""
    z = np.array([0.0, 0.5, 2.0, 3.5, 5.0, 7.0, 9.0, 9.5, 12.0])
    y = np.array([0.0, 1.0, 1.34, 1.0, 0.5, 0.2, 0.1, 0.1, 1.0])
    with caplog.at_level(logging.WARNING, logger="twostep.mapping"):
        mp = mapping.map_section(y, z, 9.5, n_terms=2, name="strip 99 (x = 175.00 m)")
    assert any("strip 99" in r.getMessage() for r in caplog.records)
    assert mp.kind == "lewis_clipped"
    assert mp.breadth_m == pytest.approx(0.2) and mp.draught_m == pytest.approx(9.5)
    assert mapping.is_univalent(mp.scale_m, mp.coefficients)
    out = multipole.heave_coefficients(mp.scale_m, mp.coefficients, np.linspace(0.05, 4, 30), rho_kg_m3=RHO)
    assert all(np.all(np.isfinite(o)) for o in out)
    # the 4-term close fit of the same section is univalent and exact in area
    mp4 = mapping.map_section(y, z, 9.5, n_terms=4)
    assert abs(mp4.area_error) < 0.01


def test_bad_contour_is_an_error():
    with pytest.raises(mapping.SectionError, match="centreline"):
        mapping.map_section([0.5, 1.0], [0.0, 1.0], 0.5)
    with pytest.raises(mapping.SectionError, match="non-decreasing"):
        mapping.map_section([0.0, 1.0, 1.0], [0.0, 1.0, 0.5], 0.5)


# ------------------------------------------------------------------------------ impact added mass
def korotkin_circle(radius, depth):
    alpha = np.arccos(1.0 - depth / radius)
    k = 1.0 - alpha / np.pi
    return RHO * radius**2 * (np.pi * np.sin(alpha) ** 2 * (1 + 2 * k**2) / (6 * k**2) - alpha + 0.5 * np.sin(2 * alpha))


def test_circle_immersed_to_any_depth_against_korotkin():
    radius = 2.0
    y, z = semicircle(radius, top=2 * radius, n=600)
    d = np.array([0.01, 0.1, 0.5, 1.0, 2.0, 3.0, 3.8])
    _, m, _ = impact.impact_added_mass(y, z, draughts_m=d, rho_kg_m3=RHO)
    err = np.abs(m / korotkin_circle(radius, d) - 1)
    # the panel method loses accuracy for very thin immersed shapes (d/R = 0.005: 1.2 %)
    assert np.all(err[d / radius >= 0.05] < 0.005) and np.all(err < 0.015), err
    assert m[4] == pytest.approx(0.5 * RHO * np.pi * radius**2, rel=1e-4)  # half-immersed: exact


def wedge_exact(beta):
    """Added mass of a wedge of deadrise beta over rho c^2 (phi = 0 at the waterline), exact.

    Half the added mass of the rhombus (diagonals 2c, 2c tan beta) moving along its short
    diagonal. Schwarz-Christoffel: dZ/dzeta = C (1 - zeta^-2)^mu1 (1 + zeta^-2)^mu2, mu1 = 1 -
    2beta/pi, mu2 = 2beta/pi, so Z = C (zeta + c1/zeta + ...), c1 = mu1 - mu2; the vertex Z(1) = c
    fixes C, and Sedov's identity m = 2 pi rho C^2 (1 + c1) - rho S gives the added mass.
    """
    mu1, mu2 = 1 - 2 * beta / np.pi, 2 * beta / np.pi
    integral = quad(lambda t: (1 - t**-2) ** mu1 * (1 + t**-2) ** mu2 - 1, 1, np.inf, limit=200)[0]
    c_scale = 1.0 / (1.0 - integral)  # C for c = 1
    return 0.5 * (2 * np.pi * c_scale**2 * (1 + mu1 - mu2) - 2 * np.tan(beta))


@pytest.mark.parametrize("deadrise_deg", [5.0, 10.0, 20.0, 30.0, 45.0])
def test_wedge_entry_exact_value_von_karman_and_self_similarity(deadrise_deg):
    """m_inf(d) of a wedge: exact Schwarz-Christoffel value within 1 %; below von Karman's
    rho pi c^2/2 by the deadrise factor (1 at zero deadrise); m proportional to d^2."""
    beta = np.radians(deadrise_deg)
    zz = np.linspace(0.0, 4.0, 30)
    y = zz / np.tan(beta)
    d = np.linspace(0.0, 4.0, 41)
    breadth, m, dm = impact.impact_added_mass(y, zz, draughts_m=d, rho_kg_m3=RHO)
    c = d[1:] / np.tan(beta)
    assert breadth[1:] == pytest.approx(2 * c)
    ratio = m[1:] / (RHO * c**2)
    # 32 panels: 1.3 % at 5 degrees (a thin shape), 0.9 % at 10, below 0.3 % from 20 on
    assert np.allclose(ratio, wedge_exact(beta), rtol=0.015 if deadrise_deg < 10 else 0.01)
    assert np.allclose(ratio, ratio[0], rtol=1e-6)  # self-similar: m = const * d^2
    assert np.allclose(dm[1:], 2 * m[1:] / d[1:], rtol=1e-6)
    assert m[0] == 0.0 and dm[0] == pytest.approx(0.0, abs=1e-6 * dm.max())
    vk = wedge_exact(beta) / (0.5 * np.pi)
    assert vk < 1 and (deadrise_deg > 10 or vk > 0.93)  # approaches the flat plate as beta -> 0
    if deadrise_deg == 45.0:  # the square moving along its diagonal: 1.51 rho pi a^2 (a half-side)
        a_half = 1.0 / np.sqrt(2.0)
        assert 2 * ratio[0] / (np.pi * a_half**2) == pytest.approx(1.51, abs=0.01)


def test_flat_bottom_entry_tends_to_von_karman():
    """A flat-bottomed section (half-breadth 12.7 m, bilge radius 1.5 m): m_inf/(rho pi c^2/2) ->
    1 as d/c -> 0 (the flat plate), and it is above 1 and increasing with d/c (the finite
    thickness adds mass: the rectangle a/b = 10 has 1.14, DNV-RP-C205 table; Korotkin ch. 2)."""
    y, z = bilge_section(12.7, 1.5, 15.4)
    d = np.array([0.05, 0.1, 0.2, 0.5, 1.0, 2.0])
    breadth, m, _ = impact.impact_added_mass(y, z, draughts_m=d, rho_kg_m3=RHO)
    vk = m / (0.5 * RHO * np.pi * (0.5 * breadth) ** 2)
    assert abs(vk[0] - 1) < 0.02  # d/c = 0.004; the panel error there is about 1 %
    assert np.all(np.diff(vk[1:]) > 0) and np.all(vk > 0.99)
    # the half-immersed rectangle 2c x d, c/d = 10 (double body a/b = 10): 1.14 +- 0.02
    yr, zr = rectangle(10.0, 3.0)
    br, mr, _ = impact.impact_added_mass(yr, zr, draughts_m=[0.0, 1.0], rho_kg_m3=RHO)
    assert mr[1] / (0.5 * RHO * np.pi * 10.0**2) == pytest.approx(1.14, abs=0.02)


def test_impact_derivative_is_smooth_on_s175_bow_sections():
    """No spikes from the method: on the S175 bow strips the derivative changes between
    neighbouring immersions by no more than the geometry's own kinks allow (the second
    difference of m stays below 5 % of the largest |dm/dd| times the step)."""
    con, sec = s175_contours()
    for strip in (33, 35, 37, 39):
        c = con[con.strip == strip]
        y, z = c.half_breadth_m.to_numpy(), c.z_m.to_numpy()
        d = np.linspace(0.0, 15.4 - z.min(), 80)
        _, m, dm = impact.impact_added_mass(y, z, draughts_m=d, rho_kg_m3=RHO)
        assert np.all(np.isfinite(m)) and np.all(m[1:] > 0)
        jumps = np.abs(np.diff(dm[2:]))
        assert jumps.max() < 0.25 * np.abs(dm[2:]).max(), strip
        # refining the table does not change m: the method is continuous in d
        d2 = np.linspace(0.0, d[-1], 159)
        _, m2, _ = impact.impact_added_mass(y, z, draughts_m=d2, rho_kg_m3=RHO)
        assert np.allclose(m2[::2], m, rtol=1e-12)


# ------------------------------------------------------------------------------ the stage
def test_run_on_a_synthetic_hull(tmp_path):
    """Three strips: a semicircle, a box, and one whose keel is above the waterline."""
    draught, depth = 2.0, 4.0
    rows, secs = [], []
    shapes = {
        0: (np.array([0.0, 1.5, 2.0, 2.0]), np.array([3.0, 3.0, 3.5, 4.0])),  # emerged (keel 3 m)
        1: rectangle(3.0, depth, 20, 20),
        2: semicircle(2.0, top=depth, n=60),
    }
    shapes[2] = (np.append(shapes[2][0], 2.0), np.append(shapes[2][1], depth))
    for strip, (y, z) in shapes.items():
        x = 10.0 * strip
        rows.append(pd.DataFrame({"strip": strip, "x_m": x, "z_m": z, "half_breadth_m": y, "extended": 0}))
        yi, zi = mapping.immersed_contour(y, z, draught)
        secs.append({
            "strip": strip, "x_m": x, "x_aft_m": x - 5, "x_fore_m": x + 5, "keel_z_m": z.min(),
            "breadth_m": 2 * yi[-1] if yi.size else 0.0, "draught_m": max(draught - z.min(), 0.0),
            "area_m2": 2 * mapping.half_area(yi, zi), "deck_breadth_m": 2 * y[-1],
        })
    paths = Paths(tmp_path)
    io.write_table(pd.DataFrame(secs)[io.columns("sections")], paths.output("sections"), "sections")
    io.write_table(pd.concat(rows)[io.columns("contours")], paths.output("contours"), "contours")
    params = {
        "hydro": {"mapping_terms": 4, "omega_min_rad_s": 0.1, "omega_max_rad_s": 4.0, "n_omega": 100, "n_impact_draughts": 20},
        "ship": {"draught_m": draught, "depth_m": depth, "water_density_kg_m3": RHO},
    }
    run_stage("hydro", params, paths, {})
    coef = io.read_frame(paths.output("sectional_coefficients"), "sectional_coefficients")
    imp = io.read_frame(paths.output("impact_added_mass"), "impact_added_mass")
    assert list(coef.columns) == io.columns("sectional_coefficients")
    assert list(imp.columns) == io.columns("impact_added_mass")
    assert len(coef) == 3 * 100 and len(imp) == 3 * 20
    emerged = coef[coef.strip == 0]
    assert (emerged[["a33_kg_m", "b33_kg_m_s", "amplitude_ratio"]] == 0).all().all()
    assert (coef[coef.strip > 0].a33_kg_m > 0).all()
    first = imp.groupby("strip").head(1)
    assert (first.m_inf_kg_m == 0).all() and (first.draught_m == 0).all()
    # immersion measured from each strip's keel up to the deck
    assert imp.groupby("strip").draught_m.max().to_dict() == pytest.approx({0: 1.0, 1: 4.0, 2: 4.0})
    # the semicircle strip half immersed: rho pi R^2/2
    half = imp[(imp.strip == 2)]
    m_half = np.interp(2.0, half.draught_m, half.m_inf_kg_m)
    assert m_half == pytest.approx(0.5 * RHO * np.pi * 4.0, rel=0.01)
    # the figures of the hydro stage draw from these tables
    run_stage("plot_hydro", {"ship": {"length_m": 22.0, "water_density_kg_m3": RHO}}, paths, {})
    for fig in ("hydro_coefficients", "impact_added_mass"):
        assert (tmp_path / "results" / "figures" / f"{fig}.png").stat().st_size > 0
