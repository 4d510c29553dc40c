"""Tests of the hull-girder modal model (twostep.beam).

References used as oracles:
* uniform free-free Euler-Bernoulli beam: cos(bL) cosh(bL) = 1, bL = 4.730041, 7.853205,
  10.995608; nodes of the 2-node mode at 0.2242 L and 0.7758 L (e.g. Thomson, Theory of
  Vibration with Applications, App. D, Table D.2 (free-free = clamped-clamped roots);
  METHODS.md section 5.2);
* uniform free-free Timoshenko beam: the exact solution of the Timoshenko equations (the
  solution form and free-end conditions of Han, Benaroya & Wei 1999, JSV 225(5) 935-988,
  section 5, "Timoshenko beam": psi' = 0 and w' - psi = 0 at both ends), whose
  characteristic determinant is solved numerically here with scipy;
* identities: exact strip integration of mass and moments, mass orthogonality, rigid modes,
  damping ratio from the log decrement (twostep.whipping.damping_ratio, used with these modes).

The stage tests run twostep.stages.modes through twostep.stages.run_stage on synthetic tables.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import trapezoid
from scipy.optimize import brentq

from twostep import beam, io, timoshenko
from twostep.config import schema_defaults
from twostep.stages import Paths, run_stage
from twostep.whipping import damping_ratio

BL = np.array([4.730041, 7.853205, 10.995608])


# ----------------------------------------------------------------------------- helpers
def exact_timoshenko_free_free(length, ei, kga, m, j, n_roots=3):
    """Natural circular frequencies of a uniform free-free Timoshenko beam, exactly.

    Trial functions e^{sx} in m w_tt - kGA(w'' - psi') = 0 and
    J psi_tt - EI psi'' - kGA(w' - psi) = 0 give
    kGA EI s^4 + w^2 (m EI + kGA J) s^2 + w^4 m J - w^2 m kGA = 0, one root s^2 > 0 and one
    s^2 = -k^2 < 0 below the cut-off w^2 = kGA/J. Basis cosh, sinh (s), cos, sin (k), with
    psi from psi' = w'' + w^2 m w / kGA; free ends psi' = 0, w' - psi = 0 at x = 0 and L
    (Han, Benaroya & Wei 1999, section 5).
    """

    def det(w):
        a, b = kga * ei, w**2 * (m * ei + kga * j)
        c = w**4 * m * j - w**2 * m * kga
        disc = math.sqrt(b * b - 4 * a * c)
        s = math.sqrt((-b + disc) / (2 * a))
        k = math.sqrt((b + disc) / (2 * a))
        c1 = s * s + w**2 * m / kga
        c2 = -k * k + w**2 * m / kga
        rows = []
        for x in (0.0, length):
            ch, sh, co, si = math.cosh(s * x), math.sinh(s * x), math.cos(k * x), math.sin(k * x)
            rows.append([c1 * ch, c1 * sh, c2 * co, c2 * si])  # psi'
            rows.append([(s - c1 / s) * sh, (s - c1 / s) * ch, -(k + c2 / k) * si, (k + c2 / k) * co])  # w' - psi
        mat = np.array(rows)
        mat /= np.abs(mat).max(axis=0, keepdims=True)
        return np.linalg.det(mat)

    w_ref = math.sqrt(ei / (m * length**4))
    grid = np.linspace(2.0, 14.0, 2400) ** 2 * w_ref
    if j > 0:
        grid = grid[grid**2 < 0.999 * kga / j]
    vals = np.array([det(w) for w in grid])
    roots = []
    for i in np.nonzero(np.sign(vals[1:]) != np.sign(vals[:-1]))[0]:
        roots.append(brentq(det, grid[i], grid[i + 1], xtol=1e-14 * grid[i + 1]))
        if len(roots) == n_roots:
            break
    return np.array(roots)


def s175_like(n_strips=40, aft=-1.66, fp=175.0):
    """An S175-like girder: trapezoidal mass, tapered EI and shear area, Lewis-like m_inf."""
    edges = np.linspace(aft, fp, n_strips + 1)
    xc = 0.5 * (edges[1:] + edges[:-1])
    xi = xc / 175.0
    shape = np.interp(xi, [0.0, 0.25, 0.75, 1.0], [0.45, 1.0, 1.0, 0.35])
    mass = 24.6e6 / trapezoid(shape, xc) * shape
    taper = np.interp(xi, [0.0, 0.3, 0.7, 1.0], [0.2, 1.0, 1.0, 0.2])
    ei = 2.06e11 * 60.0 * taper
    kga = 7.9e10 * 1.0 * taper
    breadth = 25.4 * np.clip(1.0 - np.abs(2 * xi - 1.0) ** 3, 0.1, 1.0)
    m_inf = 1025.0 * math.pi * breadth**2 / 8.0 * 0.9
    return edges, mass, ei, kga, m_inf


def frequencies(md):
    return md.omega_rad_s / (2 * math.pi)


def modes_section(**overrides):
    """The ``modes`` config section: the schema's defaults with ``overrides``."""
    return {**schema_defaults("modes"), **overrides}


# ----------------------------------------------------------------------------- element
@pytest.mark.parametrize("phi", [0.0, 0.05, 0.7, 3.0])
def test_element_stiffness_is_strain_energy_of_shape_functions(phi):
    """Przemieniecki's K equals the integral of EI psi'^2 + kGA (w' - psi)^2 of the interpolation,
    and the interpolation satisfies the static Timoshenko equations (constant shear strain,
    EI psi'' + kGA (w' - psi) = 0)."""
    l, ei = 3.0, 2.0e9
    kga = 12.0 * ei / (phi * l**2) if phi > 0 else np.inf
    t, wg = np.polynomial.legendre.leggauss(6)
    xi = 0.5 * (t + 1.0)
    _, dnw, npsi, dnpsi = timoshenko.shape_functions(xi, l, phi)
    k_int = 0.5 * l * np.einsum("q,qa,qb->ab", wg, dnpsi, dnpsi) * ei
    if phi > 0:
        gam = dnw - npsi
        k_int += 0.5 * l * np.einsum("q,qa,qb->ab", wg, gam, gam) * kga
        assert np.allclose(gam, gam[0], rtol=1e-12, atol=1e-14)
        d2psi = np.gradient(dnpsi, xi * l, axis=0)
        assert np.allclose(ei * d2psi + kga * gam, 0.0, atol=1e-9 * ei / l**2)
    k_closed = timoshenko.element_stiffness([l], [ei], [kga])[0]
    assert np.allclose(k_int, k_closed, rtol=1e-12, atol=1e-12 * np.abs(k_closed).max())


@pytest.mark.parametrize("phi", [0.0, 0.3, 2.0])
def test_integrated_mass_equals_friedman_kosmatka_closed_form(phi):
    """Strip-wise integration of the consistent mass of a uniform element reproduces the closed
    form of Friedman & Kosmatka (1993), whose phi = 0 limit is the classical m l/420 matrix."""
    l = 2.0
    got = timoshenko.element_mass(np.array([0.0, l]), [phi], np.array([0.0, 0.7, l]), [3.0, 3.0], [0.7, 0.7])[0]
    want = timoshenko.uniform_element_mass(l, phi, 3.0, 0.7)
    assert np.allclose(got, want, rtol=1e-13, atol=1e-13 * np.abs(want).max())
    if phi == 0.0:
        classical = 3.0 * l / 420 * np.array(
            [[156, 22 * l, 54, -13 * l], [22 * l, 4 * l**2, 13 * l, -3 * l**2],
             [54, 13 * l, 156, -22 * l], [-13 * l, -3 * l**2, -22 * l, 4 * l**2]]
        )
        rayleigh = 0.7 / (30 * l) * np.array(
            [[36, 3 * l, -36, 3 * l], [3 * l, 4 * l**2, -3 * l, -(l**2)],
             [-36, -3 * l, 36, -3 * l], [3 * l, -(l**2), -3 * l, 4 * l**2]]
        )
        assert np.allclose(want, classical + rayleigh, rtol=1e-13)


def test_mass_and_its_moments_are_preserved_exactly():
    """Piecewise-constant strips not aligned with the elements: total mass, first and second
    moments and total rotary inertia of the assembled M equal the strip integrals."""
    rng = np.random.default_rng(3)
    edges = np.concatenate([[-1.66], np.sort(rng.uniform(-1.66, 175.0, 36)), [175.0]])
    m = rng.uniform(2e4, 3e5, len(edges) - 1)
    j = rng.uniform(0.0, 5e6, len(edges) - 1)
    x = np.linspace(edges[0], edges[-1], 61)
    phi = rng.uniform(0.0, 0.5, 60)
    mm = timoshenko.assemble(timoshenko.element_mass(x, phi, edges, m, j))
    one = np.zeros(122)
    one[0::2] = 1.0
    lin = np.zeros(122)
    lin[0::2] = x
    lin[1::2] = 1.0
    a, b = edges[:-1], edges[1:]
    assert one @ mm @ one == pytest.approx(np.sum(m * (b - a)), rel=1e-13)
    assert one @ mm @ lin == pytest.approx(np.sum(m * (b**2 - a**2) / 2), rel=1e-13)
    assert lin @ mm @ lin == pytest.approx(np.sum(m * (b**3 - a**3) / 3 + j * (b - a)), rel=1e-13)


def test_stiffness_average_is_compliance_weighted():
    """An element half over EI1 and half over EI2 gets the harmonic mean 2/(1/EI1 + 1/EI2)."""
    ei_e, kga_e = timoshenko.element_stiffness_properties(
        np.array([0.0, 2.0]), np.array([0.0, 1.0, 2.0]), np.array([1.0, 3.0]), np.array([np.inf, np.inf])
    )
    assert ei_e[0] == pytest.approx(1.5)
    assert np.isinf(kga_e[0])


# ----------------------------------------------------------------------------- uniform beams
def test_uniform_euler_bernoulli_free_free():
    """bL within 0.1 % on the default 60 elements; 2-node nodes at 0.2242 L and 0.7758 L; the
    bending moment against -EI phi'' of the exact mode; generalised mass m L / 4 (exact mode
    scaled to 1 at the end: int phi^2 = L |phi(L)|^2 / 4)."""
    L, ei, m = 120.0, 3.0e12, 8.0e4
    edges = np.linspace(0.0, L, 23)  # strips not aligned with the 60 elements
    md = beam.free_free_modes(edges, m, ei, theory="euler_bernoulli", n_elastic_modes=3)
    bl = (md.omega_rad_s[2:] ** 2 * m * L**4 / ei) ** 0.25
    assert np.all(np.abs(bl / BL - 1.0) < 1e-3)
    x, w = md.node_x_m, md.deflection_m[2]
    i = np.nonzero(np.sign(w[1:]) != np.sign(w[:-1]))[0]
    nodes = x[i] - w[i] * (x[i + 1] - x[i]) / (w[i + 1] - w[i])
    assert nodes / L == pytest.approx([0.2242, 0.7758], abs=5e-4)
    assert list(md.node_counts[2:]) == [2, 3, 4]
    assert md.generalised_mass_kg[2:] == pytest.approx(m * L / 4, rel=1e-4)
    # exact mode and moment
    b = BL[0]
    s = (math.cosh(b) - math.cos(b)) / (math.sinh(b) - math.sin(b))
    xi = x / L
    phi = np.cosh(b * xi) + np.cos(b * xi) - s * (np.sinh(b * xi) + np.sin(b * xi))
    d2 = (b / L) ** 2 * (np.cosh(b * xi) - np.cos(b * xi) - s * (np.sinh(b * xi) - np.sin(b * xi)))
    assert w == pytest.approx(phi / phi[-1], abs=1e-4)
    m_exact = -ei * d2 / phi[-1]
    assert np.max(np.abs(md.bending_moment_nm[2] - m_exact)) < 2e-3 * np.max(np.abs(m_exact))
    # sign: the 2-node mode with the bow up sags amidships (hogging positive)
    assert md.bending_moment_nm[2][30] < 0.0
    # shear force V = dM/dx
    dm = np.gradient(md.bending_moment_nm[2], x)
    assert np.max(np.abs(md.shear_force_n[2][5:-5] - dm[5:-5])) < 1e-2 * np.max(np.abs(md.shear_force_n[2]))


def test_timoshenko_with_stiff_shear_and_no_rotary_inertia_is_euler_bernoulli():
    L, ei, m = 100.0, 1e10, 1e4
    md = beam.free_free_modes([0.0, L], m, ei, 1e9 * ei, rotary_kg_m=0.0, n_elastic_modes=3)
    bl = (md.omega_rad_s[2:] ** 2 * m * L**4 / ei) ** 0.25
    assert np.all(np.abs(bl / BL - 1.0) < 1e-3)


def test_reference_solver_reduces_to_euler_bernoulli():
    """The exact Timoshenko solver of this file gives the Euler-Bernoulli roots in the limit."""
    L, ei, m = 1.0, 1.0, 1.0
    w = exact_timoshenko_free_free(L, ei, 1e8, m, 0.0)
    assert np.sqrt(w) == pytest.approx(BL, rel=1e-6)


@pytest.mark.parametrize(
    "g, j",
    [(0.005, 0.0), (0.002, 0.0), (0.005, 0.002), (0.002, 0.001)],
    ids=["shear_0.005", "shear_0.002", "shear_rotary_0.005_0.002", "shear_rotary_0.002_0.001"],
)
def test_uniform_timoshenko_against_exact_solution(g, j):
    """g = EI/(kGA L^2), j = r^2/L^2 (rotary inertia J = m r^2). The S175 default has
    g = 0.005 and j = 6.5e-4 amidships. FE (60 elements) within 0.1 % of the exact solution,
    and clearly below Euler-Bernoulli (shear and rotary inertia lower the frequencies)."""
    L, ei, m = 175.0, 1.2e13, 1.5e5
    kga = ei / (g * L**2)
    rot = m * j * L**2
    exact = exact_timoshenko_free_free(L, ei, kga, m, rot)
    md = beam.free_free_modes([0.0, L], m, ei, kga, rotary_kg_m=rot, n_elastic_modes=3)
    assert md.omega_rad_s[2:] == pytest.approx(exact, rel=1e-3)
    eb = BL**2 * math.sqrt(ei / (m * L**4))
    assert np.all(exact / eb < 1.0 - 5 * g)  # a real shear effect, not a rounding
    if j == 0.0:
        # shear-only ratios to Euler-Bernoulli, METHODS.md section 5.2 table (an independent
        # re-computation [V]): 0.971 0.901 0.818 (g = 0.005), 0.988 0.957 0.914 (g = 0.002)
        table = {0.005: [0.971, 0.901, 0.818], 0.002: [0.988, 0.957, 0.914]}[g]
        assert exact / eb == pytest.approx(table, abs=6e-4)


def test_rotary_inertia_lowers_frequencies():
    L, ei, m = 175.0, 1.2e13, 1.5e5
    kga = ei / (0.005 * L**2)
    a = beam.free_free_modes([0.0, L], m, ei, kga, rotary_kg_m=0.0)
    b = beam.free_free_modes([0.0, L], m, ei, kga, rotary_kg_m=m * 0.002 * L**2)
    assert np.all(b.omega_rad_s[2:] < a.omega_rad_s[2:])


# ----------------------------------------------------------------------------- S175-like
def test_s175_like_mesh_convergence_orthogonality_rigid_modes_and_wet_below_dry():
    edges, mass, ei, kga, m_inf = s175_like()
    girder = {"edges_m": edges, "mass_kg_m": mass, "ei_nm2": ei, "kga_n": kga}
    dry60, wet60 = beam.hull_modes(girder, m_inf, modes=modes_section(n_elements=60, n_elastic_modes=5), depth_m=15.4)
    dry120, wet120 = beam.hull_modes(girder, m_inf, modes=modes_section(n_elements=120, n_elastic_modes=5), depth_m=15.4)
    f60, f120 = frequencies(wet60), frequencies(wet120)
    assert abs(f60[2] / f120[2] - 1.0) < 5e-3
    assert abs(f60[3] / f120[3] - 1.0) < 5e-3
    assert abs(frequencies(dry60)[2] / frequencies(dry120)[2] - 1.0) < 5e-3
    for md in (dry60, wet60):
        assert list(md.node_counts) == [0, 1, 2, 3, 4, 5, 6]
        # rigid modes: zero frequency and zero internal forces, pitch about the centre of mass
        assert np.all(md.omega_rad_s[:2] == 0.0)
        assert np.all(md.bending_moment_nm[:2] == 0.0) and np.all(md.shear_force_n[:2] == 0.0)
        assert np.all(md.deflection_m[0] == 1.0)
        x_g = np.interp(0.0, md.deflection_m[1], md.node_x_m)
        assert x_g == pytest.approx(md.centre_of_mass_m, abs=1e-9)
        # free ends: no moment, no shear
        for r in range(2, 7):
            scale_m = np.max(np.abs(md.bending_moment_nm[r]))
            scale_v = np.max(np.abs(md.shear_force_n[r]))
            assert abs(md.bending_moment_nm[r][0]) < 1e-6 * scale_m
            assert abs(md.bending_moment_nm[r][-1]) < 1e-6 * scale_m
            assert abs(md.shear_force_n[r][-1]) < 1e-6 * scale_v
    # centre of the wet mass: m_s and m_inf weighted
    xc = 0.5 * (edges[1:] + edges[:-1])
    dx = np.diff(edges)
    assert wet60.centre_of_mass_m == pytest.approx(np.sum((mass + m_inf) * xc * dx) / np.sum((mass + m_inf) * dx))
    assert dry60.centre_of_mass_m == pytest.approx(np.sum(mass * xc * dx) / np.sum(mass * dx))
    # wet below dry, mode by mode
    assert np.all(wet60.omega_rad_s[2:] < dry60.omega_rad_s[2:])
    # generalised stiffness = omega^2 generalised mass
    assert wet60.generalised_stiffness_n_m[2:] == pytest.approx(
        wet60.omega_rad_s[2:] ** 2 * wet60.generalised_mass_kg[2:], rel=1e-8
    )


def test_modes_are_mass_orthogonal():
    edges, mass, ei, kga, m_inf = s175_like()
    x = np.linspace(edges[0], edges[-1], 61)
    md = beam.free_free_modes(edges, mass + m_inf, ei, kga, rotary_kg_m=mass * 4.45**2, n_elastic_modes=5)
    ei_e, kga_e = timoshenko.element_stiffness_properties(x, edges, ei, kga)
    phi = timoshenko.shear_parameter(np.diff(x), ei_e, kga_e)
    mm = timoshenko.assemble(timoshenko.element_mass(x, phi, edges, mass + m_inf, mass * 4.45**2))
    u = np.zeros((122, 7))
    u[0::2] = md.deflection_m.T
    u[1::2] = md.rotation_rad.T
    g = u.T @ mm @ u
    d = np.sqrt(np.diag(g))
    off = g / np.outer(d, d) - np.eye(7)
    assert np.max(np.abs(off)) < 1e-9
    assert np.diag(g) == pytest.approx(md.generalised_mass_kg, rel=1e-12)


def test_damping_ratio_from_log_decrement():
    assert damping_ratio(0.051) == pytest.approx(0.008117, abs=5e-7)
    z = damping_ratio(0.3)
    # successive peaks of the damped free decay: ratio exp(2 pi z / sqrt(1 - z^2)) = exp(delta)
    assert 2 * math.pi * z / math.sqrt(1 - z * z) == pytest.approx(0.3, rel=1e-12)


# ----------------------------------------------------------------------------- stage
def _write_uniform_hull(root, *, n=30, L=150.0, m=1.2e5, ei=8e12, area=1e6, g=8e10, draught=8.0, b=20.0):
    """Synthetic hull tables below ``root``: uniform mass and stiffness; added mass m_inf(d) = c d per strip."""
    paths = Paths(root)
    edges = np.linspace(-2.0, L - 2.0, n + 1)
    xc = 0.5 * (edges[1:] + edges[:-1])
    strips = np.arange(n)
    full = np.full(n, 1.0)
    d = np.linspace(0.5, 15.0, 30)
    io.write_tables({
        "sections": (
            {"strip": strips, "x_m": xc, "x_aft_m": edges[:-1], "x_fore_m": edges[1:], "keel_z_m": 0.0 * full,
             "breadth_m": b * full, "draught_m": draught * full, "area_m2": b * draught * full, "deck_breadth_m": b * full},
            paths.output("sections"),
        ),
        "mass": ({"strip": strips, "x_m": xc, "mass_kg_m": m * full}, paths.output("mass")),
        "stiffness": (
            {"strip": strips, "x_m": xc, "ei_nm2": ei * full, "shear_area_m2": area * full, "shear_modulus_pa": g * full},
            paths.output("stiffness"),
        ),
        "impact_added_mass": (
            {"strip": np.repeat(strips, d.size), "x_m": np.repeat(xc, d.size), "draught_m": np.tile(d, n),
             "breadth_m": np.full(n * d.size, b), "m_inf_kg_m": 1.0e4 * np.tile(d, n), "dm_inf_dd_kg_m2": np.full(n * d.size, 1.0e4)},
            paths.output("impact_added_mass"),
        ),
    })
    return paths


def _run_modes(paths, **modes):
    run_stage("modes", {"modes": modes_section(**modes), "ship": {"depth_m": 15.4}}, paths, {})


def test_run_writes_documented_tables_in_hz_newton_metres(tmp_path):
    L, m, ei, draught = 150.0, 1.2e5, 8e12, 8.0
    paths = _write_uniform_hull(tmp_path, L=L, m=m, ei=ei, draught=draught)
    factor = 0.8
    _run_modes(paths, beam="euler_bernoulli", n_elements=60, n_elastic_modes=4, added_mass_factor=factor)
    freq = io.read_frame(paths.output("mode_frequencies"), "mode_frequencies")
    shapes = io.read_frame(paths.output("mode_shapes"), "mode_shapes")
    wet = io.read_frame(paths.output("wet_mass"), "wet_mass")
    assert list(freq["mode"]) == [0, 1, 2, 3, 4, 5]
    assert list(freq["name"]) == ["heave", "pitch", "2-node", "3-node", "4-node", "5-node"]
    m_wet = m + factor * 1.0e4 * draught
    bl = np.array([4.730041, 7.853205, 10.995608, 14.137165])
    assert freq["dry_hz"].to_numpy()[2:] == pytest.approx(bl**2 * np.sqrt(ei / (m * L**4)) / (2 * np.pi), rel=1e-3)
    assert freq["wet_hz"].to_numpy()[2:] == pytest.approx(bl**2 * np.sqrt(ei / (m_wet * L**4)) / (2 * np.pi), rel=1e-3)
    assert np.all(freq[["dry_hz", "wet_hz"]].to_numpy()[:2] == 0.0)
    assert freq["generalised_mass_kg"][0] == pytest.approx(m_wet * L, rel=1e-12)
    assert freq["generalised_mass_kg"].to_numpy()[2:] == pytest.approx(m_wet * L / 4, rel=1e-3)
    om = 2 * np.pi * freq["wet_hz"].to_numpy()
    assert freq["generalised_stiffness_n_m"].to_numpy() == pytest.approx(om**2 * freq["generalised_mass_kg"], rel=1e-8)
    assert "damping_ratio" not in freq.columns  # the damping belongs to the whipping stage
    # the wet mass: the structural mass plus factor x m_inf at the still-water draught, every strip
    assert list(wet.columns) == io.columns("wet_mass") and list(wet["strip"]) == list(range(30))
    assert wet["mass_kg_m"].to_numpy() == pytest.approx(m, rel=1e-15)
    assert wet["added_mass_kg_m"].to_numpy() == pytest.approx(factor * 1.0e4 * draught, rel=1e-12)
    assert np.array_equal(wet["wet_mass_kg_m"], wet["mass_kg_m"] + wet["added_mass_kg_m"])
    # shapes: nodes over the hull extent, unit bow deflection, moment in N m
    s2 = shapes[shapes["mode"] == 2]
    assert len(shapes) == 6 * 61
    assert s2["x_m"].iloc[0] == pytest.approx(-2.0) and s2["x_m"].iloc[-1] == pytest.approx(L - 2.0)
    assert shapes.groupby("mode")["deflection_m"].last().to_numpy() == pytest.approx(1.0)
    b = bl[0]
    s = (math.cosh(b) - math.cos(b)) / (math.sinh(b) - math.sin(b))
    phi_end = math.cosh(b) + math.cos(b) - s * (math.sinh(b) + math.sin(b))
    m_mid = -ei * (b / L) ** 2 * (math.cosh(b / 2) - math.cos(b / 2) - s * (math.sinh(b / 2) - math.sin(b / 2))) / phi_end
    assert s2["bending_moment_nm"].iloc[30] == pytest.approx(m_mid, rel=2e-3)
    assert np.all(shapes.loc[shapes["mode"] < 2, ["bending_moment_nm", "shear_force_n"]].to_numpy() == 0.0)


def test_wet_modes_are_computed_with_the_written_wet_mass(tmp_path):
    """The wet frequencies of the stage are those of free_free_modes on wet_mass.csv, bit for bit."""
    paths = _write_uniform_hull(tmp_path, area=1.0)
    _run_modes(paths, added_mass_factor=0.9, n_elastic_modes=3)
    wet = io.read_table(paths.output("wet_mass"), "wet_mass")
    freq = io.read_table(paths.output("mode_frequencies"), "mode_frequencies")
    p = modes_section()
    edges = np.linspace(-2.0, 148.0, 31)
    md = beam.free_free_modes(
        edges, wet["wet_mass_kg_m"], 8e12, 8e10, rotary_kg_m=wet["mass_kg_m"] * (p["section_gyradius_over_depth"] * 15.4) ** 2,
        n_elements=p["n_elements"], n_elastic_modes=3,
    )
    assert np.array_equal(md.frequency_hz, freq["wet_hz"])


def test_run_default_timoshenko_and_plot(tmp_path):
    paths = _write_uniform_hull(tmp_path, area=1.0)
    _run_modes(paths)
    freq = io.read_frame(paths.output("mode_frequencies"), "mode_frequencies")
    assert len(freq) == 2 + schema_defaults("modes")["n_elastic_modes"]
    assert np.all(freq["wet_hz"][2:] < freq["dry_hz"][2:])
    run_stage("plot_modes", {}, paths, {})
    png = tmp_path / "results" / "figures" / "mode_shapes.png"
    assert png.stat().st_size > 10_000


# ----------------------------------------------------------------------------- bad input
def test_bad_input_names_the_field():
    with pytest.raises(ValueError, match="theory = 'rayleigh'"):
        beam.free_free_modes([0, 1], 1.0, 1.0, theory="rayleigh")
    with pytest.raises(ValueError, match=r"mass_kg_m\[1\] = -1.0"):
        beam.free_free_modes([0, 1, 2], [1.0, -1.0], 1.0)
    with pytest.raises(ValueError, match=r"ei_nm2\[0\] = 0.0"):
        beam.free_free_modes([0, 1], 1.0, 0.0)
    with pytest.raises(ValueError, match="modes.beam = 'x'"):
        beam.hull_modes({}, [], modes=modes_section(beam="x"), depth_m=1.0)
    with pytest.raises(ValueError, match="unknown key"):
        beam.hull_modes({}, [], modes=modes_section(n_element=3), depth_m=1.0)
    with pytest.raises(ValueError, match=r"missing key\(s\) modes.n_elements"):
        beam.hull_modes({}, [], modes={k: v for k, v in modes_section().items() if k != "n_elements"}, depth_m=1.0)
    with pytest.raises(ValueError, match="modes.added_mass_factor = -1"):
        beam.hull_modes({}, [], modes=modes_section(added_mass_factor=-1), depth_m=1.0)
    with pytest.raises(ValueError, match="log_decrement"):
        damping_ratio(-0.1)


def test_non_contiguous_strips_and_short_added_mass_table_are_refused(tmp_path):
    paths = _write_uniform_hull(tmp_path)
    sec = io.read_table(paths.output("sections"), "sections")
    sec["x_aft_m"] = sec["x_aft_m"].astype(float)  # integral values read back as integers
    sec["x_aft_m"][5] += 0.5
    io.write_table(sec, paths.output("sections"), "sections")
    with pytest.raises(ValueError, match="contiguous"):
        _run_modes(paths)
    paths = _write_uniform_hull(tmp_path, draught=16.0)
    with pytest.raises(ValueError, match="design local draught"):
        _run_modes(paths)


def test_mismatched_mass_table_and_missing_added_mass_are_refused(tmp_path):
    paths = _write_uniform_hull(tmp_path, n=10)
    mass = io.read_table(paths.output("mass"), "mass")
    io.write_table(mass.where(mass["strip"] != 3), paths.output("mass"), "mass")
    with pytest.raises(ValueError, match="mass table: strips"):
        _run_modes(paths)
    paths = _write_uniform_hull(tmp_path, n=10)
    imp = io.read_table(paths.output("impact_added_mass"), "impact_added_mass")
    io.write_table(imp.where(imp["strip"] != 4), paths.output("impact_added_mass"), "impact_added_mass")
    with pytest.raises(ValueError, match="no rows for strip 4"):
        _run_modes(paths)


def test_added_mass_at_draught_interpolates_each_strip_table():
    """Linear in the immersion between rows given in any order, 0 at zero immersion, 0 above the water."""
    got = beam.added_mass_at_draught(
        [1.0, 3.0, 0.0], [np.array([4.0, 2.0]), np.array([2.0, 4.0, 0.0]), np.array([])],
        [np.array([40.0, 20.0]), np.array([10.0, 30.0, 0.0]), np.array([])],
    )
    assert got == pytest.approx([10.0, 20.0, 0.0], rel=1e-15)
