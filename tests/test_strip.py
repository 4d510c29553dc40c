"""Tests of the linear strip theory (twostep.strip, twostep.waves), the case response
(twostep.response) and the transfer_functions and linear stages.

References used below:
- METHODS.md §2.2-2.3 coefficient tables, re-derived for this module (Gerritsma & Beukelman 1967,
  ISP 14(156); Salvesen, Tuck & Faltinsen 1970, SNAME Trans. 78), without transom terms.
- Watanabe & Guedes Soares (1999), Marine Structures 12(3) 153-170, Table 3, `Linear` column
  (src/twostep/data/watanabe1999_table3.csv).
- Journee (1992), Delft report 909, Tables 10-III/10-IV: measured zero-speed heave and pitch of the
  Wigley models III and IV (from a public transcription; the Fn 0.2 / 0.3 tables were not found).
The analytic Wigley form also serves as the synthetic hull (with synthetic coefficients) of the
identity tests.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from twostep import GRAVITY_M_S2 as G
from twostep import config as tconfig
from twostep import io, response, strip, waves
from twostep.quantities import ITEMS, STATIONS
from twostep.stages import Paths, run_stage
from twostep.stages import linear as linear_stage
from twostep.stages import transfer_functions as tf_stage
from twostep.strips import Strips

RHO = 1025.0
FORMS = ["relative_motion", "stf"]


# --------------------------------------------------------------------------- synthetic hull
def wigley_tables(n=40, L=100.0, B=10.0, T=6.25, k_yy=0.25, n_omega=240, omega_max=8.0):
    """Wigley hull y = B/2 (1 - xi^2)(1 - (z/T)^2), xi = 2(x - L/2)/L, with synthetic coefficients.

    Waterline breadth b = B(1 - xi^2), area (2/3) b T. Mass c0 + c2 xi^2 with total = displacement
    and gyradius k_yy L (strip sums). Coefficients: a33 = rho pi b^2/8 (1 + 0.4/(1 + nu b)),
    b33 = rho g^2 Abar^2/omega^3 with Abar = 2 sin(nu b/2) exp(-nu 2T/3) (a thin-section model
    with the right long-wave limit Abar -> nu b); any coefficients satisfy the identities tested.
    """
    edges = np.linspace(0.0, L, n + 1)
    x = 0.5 * (edges[:-1] + edges[1:])
    xi = 2 * (x - L / 2) / L
    b = B * (1 - xi**2)
    area = 2.0 / 3.0 * b * T
    dx = np.diff(edges)
    mass_total = RHO * np.sum(area * dx)
    e = (x - L / 2) ** 2
    mat = np.array([[np.sum(dx), np.sum(xi**2 * dx)], [np.sum(e * dx), np.sum(xi**2 * e * dx)]])
    c = np.linalg.solve(mat, [mass_total, mass_total * (k_yy * L) ** 2])
    m = c[0] + c[1] * xi**2
    ids = np.arange(n)
    sections = pd.DataFrame(
        dict(strip=ids, x_m=x, x_aft_m=edges[:-1], x_fore_m=edges[1:], keel_z_m=0.0, breadth_m=b,
             draught_m=T, area_m2=area, deck_breadth_m=b)
    )
    mass = pd.DataFrame(dict(strip=ids, x_m=x, mass_kg_m=m))
    om = np.linspace(0.02, omega_max, n_omega)
    W, Bb = np.meshgrid(om, b, indexing="ij")
    nu = W**2 / G
    a33 = RHO * np.pi * Bb**2 / 8 * (1 + 0.4 / (1 + nu * Bb))
    abar = 2 * np.sin(nu * Bb / 2) * np.exp(-nu * 2 * T / 3)
    b33 = RHO * G**2 * abar**2 / W**3
    coef = pd.DataFrame(
        dict(strip=np.tile(ids, n_omega), x_m=np.tile(x, n_omega), omega_rad_s=np.repeat(om, n),
             a33_kg_m=a33.ravel(), b33_kg_m_s=b33.ravel(), amplitude_ratio=abar.ravel())
    )
    return sections, mass, coef


@pytest.fixture(scope="module")
def wigley():
    sec, mass, coef = wigley_tables()
    return strip.strip_hull(Strips.from_columns(sec), mass, coef, length_m=100.0, water_density_kg_m3=RHO)


def speed(fn, L=100.0):
    return fn * math.sqrt(G * L)


# --------------------------------------------------------------------------- waves
def test_encounter_frequency_matches_config_and_definition():
    lam = np.array([50.0, 175.0, 400.0])
    U = 10.0
    we = waves.encounter_frequency(lam, U)
    k = 2 * np.pi / lam
    np.testing.assert_allclose(we, np.sqrt(G * k) + k * U, rtol=1e-14)
    assert we[1] == tconfig.encounter_frequency(175.0, U)
    with pytest.raises(ValueError, match="wavelength_m"):
        waves.wave_number([-1.0])


# --------------------------------------------------------------------------- limits
@pytest.mark.parametrize("form", FORMS)
@pytest.mark.parametrize("smith", [False, True])
def test_long_waves_ship_follows_the_surface(wigley, form, smith):
    """lambda = 50 L at zero speed: eta3 -> zeta(x_G), eta5 -> -d zeta/dx (bow-down = slope down forward)."""
    lam = np.array([50.0, 80.0]) * wigley.length_m
    sol = strip.solve(wigley, lam, speed_m_s=0.0, formulation=form, smith_correction=smith)
    k = sol.wave_number_rad_m
    zeta_g = np.exp(1j * k * wigley.x_g_m)
    # zeta = A e^{ikx}: the surface displacement s = zeta means eta3 = zeta(x_G), eta5 = -ik zeta(x_G)
    np.testing.assert_allclose(sol.heave / zeta_g, 1.0, atol=0.02)
    np.testing.assert_allclose(sol.pitch / (-1j * k * zeta_g), 1.0, atol=0.03)


@pytest.mark.parametrize("form", FORMS)
def test_long_waves_with_speed_ship_still_follows_the_surface(wigley, form):
    """Fn 0.25: r -> 0 as k -> 0, because D(s - zeta)/Dt = i(omega_e - omega) zeta - i k U zeta + O(k^2) = O(k^2).

    The speed terms of the coefficients (U B33, U^2 A33, U int x N') cancel against the speed
    terms of the excitation; the error must shrink as the wave gets longer.
    """
    lam = np.array([10.0, 30.0, 90.0]) * wigley.length_m
    sol = strip.solve(wigley, lam, speed_m_s=speed(0.25), formulation=form)
    k = sol.wave_number_rad_m
    zeta_g = np.exp(1j * k * wigley.x_g_m)
    e3 = np.abs(sol.heave / zeta_g - 1)
    e5 = np.abs(sol.pitch / (-1j * k * zeta_g) - 1)
    assert e3[-1] < 0.02 and e5[-1] < 0.02
    assert np.all(np.diff(e3) < 0) and np.all(np.diff(e5) < 0)


@pytest.mark.parametrize("form", FORMS)
def test_short_waves_response_vanishes(wigley, form):
    lam = np.array([0.12, 0.15]) * wigley.length_m
    sol = strip.solve(wigley, lam, speed_m_s=speed(0.2), formulation=form)
    assert np.all(np.abs(sol.heave) < 0.03)
    assert np.all(np.abs(sol.pitch) / sol.wave_number_rad_m < 0.03)
    # the relative motion then is the wave itself
    np.testing.assert_allclose(np.abs(sol.relative_motion([0.0, 100.0])), 1.0, atol=0.1)


# --------------------------------------------------------------------------- coefficient tables
def _table_impedance(hull, omega_e, U, form):
    """-omega^2 (M + A) + i omega B + C from METHODS.md §2.3 (GB) or §2.2 (STF) as strip sums."""
    a, b = strip.sectional_coefficients(hull, omega_e)
    dx, xi, bw = hull.width_m, hull.x_m - hull.x_g_m, hull.breadth_m
    out = []
    for w, aa, bb in zip(omega_e, a, b):
        s = lambda f: np.sum(f * dx)  # noqa: E731
        A0, B0 = s(aa), s(bb)
        rg = RHO * G
        M, I55 = hull.mass_kg, s(hull.mass_kg_m * xi**2)
        C = np.array([[rg * s(bw), -rg * s(xi * bw)], [-rg * s(xi * bw), rg * s(xi**2 * bw)]])
        if form == "relative_motion":
            A = np.array([[A0, -s(xi * aa)], [-s(xi * aa), s(xi**2 * aa)]])
            Bm = np.array([[B0, -s(xi * bb) + U * A0], [-s(xi * bb) - U * A0, s(xi**2 * bb)]])
            C = C + np.array([[0, U * B0], [0, -U * s(xi * bb) - U**2 * A0]])
        else:
            A = np.array(
                [[A0, -s(xi * aa) - U / w**2 * B0], [-s(xi * aa) + U / w**2 * B0, s(xi**2 * aa) + U**2 / w**2 * A0]]
            )
            Bm = np.array([[B0, -s(xi * bb) + U * A0], [-s(xi * bb) - U * A0, s(xi**2 * bb) + U**2 / w**2 * B0]])
        Mm = np.array([[M, 0], [0, I55]])
        out.append(-(w**2) * (Mm + A) + 1j * w * Bm + C)
    return np.array(out)


@pytest.mark.parametrize("form", FORMS)
@pytest.mark.parametrize("fn", [0.0, 0.25])
def test_impedance_matches_the_coefficient_tables(wigley, form, fn):
    """The distributed-load operator integrates to the GB / STF coefficient tables (closed ends).

    The only difference is the quadrature of the U d(m' V)/dx moment (boundary values against
    strip values), O(end-strip values) for a hull that closes at both ends.
    """
    lam = np.array([0.5, 1.0, 1.5, 3.0]) * wigley.length_m
    U = speed(fn)
    sol = strip.solve(wigley, lam, speed_m_s=U, formulation=form)
    ref = _table_impedance(wigley, sol.omega_e_rad_s, U, form)
    scale = np.abs(ref).max(axis=(1, 2))[:, None, None]
    diag_scale = np.sqrt(np.abs(ref[:, :1, :1] * ref[:, 1:, 1:]))
    err = np.abs(sol.impedance - ref)
    assert np.all(err[:, 0, 0] <= 1e-9 * scale[:, 0, 0])
    assert np.all(err / np.maximum(diag_scale, 1e-300) < 2e-3)


@pytest.mark.parametrize("form", FORMS)
def test_zero_speed_coupling_is_symmetric(wigley, form):
    lam = np.linspace(0.3, 3.0, 12) * wigley.length_m
    sol = strip.solve(wigley, lam, speed_m_s=0.0, formulation=form)
    k35, k53 = sol.impedance[:, 0, 1], sol.impedance[:, 1, 0]
    np.testing.assert_allclose(k35, k53, rtol=1e-10, atol=1e-12 * np.abs(sol.impedance).max())
    # with speed they differ (B35 - B53 = 2 U A33 in both theories)
    sol_u = strip.solve(wigley, lam, speed_m_s=speed(0.25), formulation=form)
    assert np.all(np.abs(sol_u.impedance[:, 0, 1] - sol_u.impedance[:, 1, 0]) > 1e-3 * np.abs(k35))


def test_formulations_agree_at_zero_speed(wigley):
    lam = np.linspace(0.3, 3.0, 8) * wigley.length_m
    a = strip.solve(wigley, lam, speed_m_s=0.0, formulation="relative_motion")
    b = strip.solve(wigley, lam, speed_m_s=0.0, formulation="stf")
    np.testing.assert_allclose(a.heave, b.heave, rtol=1e-10)
    np.testing.assert_allclose(a.pitch, b.pitch, rtol=1e-10)


def test_smith_correction_reduces_the_excitation(wigley):
    lam = np.array([0.6, 1.0, 2.0]) * wigley.length_m
    U = speed(0.2)
    off = strip.solve(wigley, lam, speed_m_s=U, smith_correction=False)
    on = strip.solve(wigley, lam, speed_m_s=U, smith_correction=True)
    # the hydrostatic (Froude-Krylov) part of the heave excitation is rho g int b zeta e^{-k T*}
    fk_off = RHO * G * np.sum(wigley.breadth_m * wigley.width_m)
    assert np.all(np.abs(on.excitation[:, 0]) < np.abs(off.excitation[:, 0]))
    assert abs(off.excitation[-1, 0]) < 1.05 * fk_off


# --------------------------------------------------------------------------- sectional loads
@pytest.mark.parametrize("form", FORMS)
@pytest.mark.parametrize("smith", [False, True])
def test_sectional_loads_close_at_the_far_end(wigley, form, smith):
    lam = np.linspace(0.3, 3.0, 20) * wigley.length_m
    sol = strip.solve(wigley, lam, speed_m_s=speed(0.25), formulation=form, smith_correction=smith)
    res = strip.closure_residuals(sol)
    assert res["shear"].max() < 1e-9 and res["moment"].max() < 1e-9


@pytest.mark.parametrize("form", FORMS)
def test_loads_from_table_motions_close_within_one_percent(wigley, form):
    """Motions from the analytic coefficient tables and exciting forces, loads from the distributed
    operator: independent paths that must agree to within 1 % of the peak moment at the far end."""
    lam = np.array([0.5, 0.8, 1.0, 1.3, 2.0]) * wigley.length_m
    U = speed(0.25)
    loads = strip.unit_loads(wigley, lam, speed_m_s=U, formulation=form)
    k, w0, we = loads["k"], loads["omega"], loads["omega_e"]
    a, b = strip.sectional_coefficients(wigley, we)
    dx, xi, bw = wigley.width_m, wigley.x_m - wigley.x_g_m, wigley.breadth_m
    zeta = np.exp(1j * k[:, None] * wigley.x_m[None, :])
    # excitation per unit length, METHODS.md §2.3 (GB) / the STF Froude-Krylov + diffraction form
    if form == "relative_motion":
        # GB: F'_exc = zeta [rho g b - w0^2 m' + i w0 (N' - U dm'/dx)] per unit length (METHODS.md
        # §2.3); integrated by parts over the closed hull the U dm'/dx term gives -k U w0 m', i.e.
        # -w0 we m' in total, and the moment gets -i U w0 int m' zeta
        per = zeta * (RHO * G * bw - we[:, None] * w0[:, None] * a + 1j * w0[:, None] * b)
        f3 = np.sum(per * dx, axis=1)
        f5 = -np.sum(xi * per * dx, axis=1) - U * np.sum(a * 1j * w0[:, None] * zeta * dx, axis=1)
    else:
        h = a - 1j * b / we[:, None]
        diff = 1j * we[:, None] * h * 1j * w0[:, None] * zeta  # STF h3, closed ends
        f3 = np.sum((RHO * G * bw * zeta + diff) * dx, axis=1)
        f5 = -np.sum(xi * (RHO * G * bw * zeta + diff) * dx, axis=1) - U / (1j * we) * np.sum(diff * dx, axis=1)
    K = _table_impedance(wigley, we, U, form)
    eta = np.linalg.solve(K, np.stack([f3, f5], axis=-1)[..., None])[..., 0]
    q = eta[:, :1] * loads["heave"] + eta[:, 1:] * loads["pitch"] + loads["wave"]
    cuts = np.concatenate([[0.0], wigley.x_fore_m])
    shear, moment = strip.sectional_loads(wigley, q, cuts)
    assert np.all(np.abs(moment[:, 0]) < 0.01 * np.abs(moment).max(axis=1))
    assert np.all(np.abs(shear[:, 0]) < 0.01 * np.abs(shear).max(axis=1))


def test_bending_moment_sign_hogging_positive():
    """Box barge, weight concentrated in the middle half: sagging, M(L/2) = -w L^2/16 (statics)."""
    n, L = 40, 100.0
    edges = np.linspace(0, L, n + 1)
    x = 0.5 * (edges[:-1] + edges[1:])
    area = np.full(n, 50.0)
    w = RHO * G * 50.0
    m = np.where(np.abs(x - L / 2) < L / 4, 2 * RHO * 50.0, 0.0)
    zero = np.zeros(n)
    strips = Strips(np.arange(n), x, edges[:-1], edges[1:], zero, np.full(n, 10.0), np.full(n, 5.0), area,
                    np.full(n, 10.0))
    hull = strip.StripHull(strips, m, np.array([0.1, 1.0]), np.zeros((2, n)), np.zeros((2, n)), L, RHO)
    msw = strip.still_water_bending_moment(hull, [L / 2, 0.0, L])
    np.testing.assert_allclose(msw[0], -w * L**2 / 16, rtol=1e-12)
    assert abs(msw[1]) < 1e-6 * abs(msw[0]) and abs(msw[2]) < 1e-6 * abs(msw[0])


# --------------------------------------------------------------------------- case tables
def _case_response(wigley, height=2.0, ratio=1.0, fn=0.2):
    L = wigley.length_m
    lam = ratio * L
    sol = strip.solve(wigley, [lam], speed_m_s=speed(fn, L))
    tf = tf_stage.transfer_function_table(sol)
    resp = response.case_response(tf, wavelength_over_length=ratio, height_m=height, length_m=L,
                                  speed_m_s=speed(fn, L))
    return resp, sol


def _case_tables(resp, *, n_periods, time_step_s, strip_x_m, strip_ids):
    """The linear stage's linear, relative_motion and summary_linear columns of a case response."""
    t = response.time_axis(response.sample_count(resp.omega_e_rad_s, n_periods, time_step_s), time_step_s)
    ids, xs = linear_stage.bow_strips(strip_ids, strip_x_m, resp.length_m)
    return (linear_stage.linear_table(resp, t), linear_stage.strip_histories(resp, ids, xs, t),
            linear_stage.summary_table(resp))


def test_time_histories_scale_exactly_with_wave_height(wigley):
    r1, _ = _case_response(wigley, height=2.0)
    r2, _ = _case_response(wigley, height=5.0)
    kw = dict(n_periods=10, time_step_s=0.05, strip_x_m=wigley.x_m, strip_ids=np.arange(wigley.x_m.size))
    t1 = _case_tables(r1, **kw)
    t2 = _case_tables(r2, **kw)
    for a, b in zip(t1[:2], t2[:2]):
        for col in a:
            if col in ("t_s", "strip", "x_m"):
                np.testing.assert_array_equal(a[col], b[col])
            else:
                np.testing.assert_allclose(b[col], 2.5 * a[col], rtol=1e-12, atol=1e-12 * np.abs(b[col]).max())
    np.testing.assert_allclose(t2[2]["linear"], 2.5 * t1[2]["linear"], rtol=1e-12)


def test_time_origin_and_double_amplitudes(wigley):
    resp, sol = _case_response(wigley, height=3.0)
    lin, rel, summary = _case_tables(resp, n_periods=10, time_step_s=0.01, strip_x_m=wigley.x_m,
                                     strip_ids=np.arange(wigley.x_m.size))
    te = 2 * np.pi / resp.omega_e_rad_s
    assert lin["t_s"][-1] >= 10 * te - 0.01 - 1e-9
    p = lin["pitch_deg"]
    amp = p.max()
    assert abs(p[0]) < 1e-9 * amp and p[1] < 0  # zero crossing bow-up: pitch decreasing
    da = dict(zip(summary["item"], summary["linear"]))
    assert list(da) == list(ITEMS) and list(summary["unit"]) == list(ITEMS.values())
    rel_tol = (resp.omega_e_rad_s * 0.01) ** 2
    assert abs((p.max() - p.min()) / da["PITCH"] - 1) < rel_tol
    for col, item in [("relative_motion_fp_m", "RwFP"), ("relative_motion_ap_m", "RwAP"),
                      ("acceleration_fp_m_s2", "VaFP"), ("acceleration_ap_m_s2", "VaAP"),
                      ("vbm_ss5_knm", "VBM5"), ("vbm_ss2_knm", "VBM2"), ("vbm_ss75_knm", "VBM7.5")]:
        v = lin[col]
        assert abs((v.max() - v.min()) / da[item] - 1) < rel_tol, col
    # wave at the AP: zeta(0, t) = A cos(omega_e t + theta0); relative motion = s - zeta
    heave = lin["heave_m"]
    s_fp_hist = heave - np.radians(lin["pitch_deg"]) * (wigley.length_m - wigley.x_g_m)
    np.testing.assert_allclose(lin["relative_motion_fp_m"], s_fp_hist - lin["wave_fp_m"], atol=1e-9)
    # the acceleration is the second time derivative of the displacement
    dt = 0.01
    acc_fd = np.gradient(np.gradient(s_fp_hist, dt), dt)[5:-5]
    np.testing.assert_allclose(lin["acceleration_fp_m_s2"][5:-5], acc_fd, atol=1e-3 * np.abs(acc_fd).max())


def test_relative_velocity_is_the_substantial_derivative(wigley):
    """Dr/Dt = dr/dt - U dr/dx, checked by finite differences of r(x, t) of the case."""
    resp, _ = _case_response(wigley, height=2.0, ratio=0.8)
    A = 1.0
    x, t, h = 80.0, 3.0, 1e-4
    th0 = response.phase_origin(resp.pitch)

    def r(xx, tt):
        return np.real(resp.relative_motion(xx) * A * np.exp(1j * (resp.omega_e_rad_s * tt + th0)))

    fd = (r(x, t + h) - r(x, t - h)) / (2 * h) - resp.speed_m_s * (r(x + h, t) - r(x - h, t)) / (2 * h)
    an = np.real(resp.relative_velocity(x) * A * np.exp(1j * (resp.omega_e_rad_s * t + th0)))
    assert abs(fd - an) < 1e-6 * max(1.0, abs(an))


# --------------------------------------------------------------------------- stages
def _synthetic_inputs(root, n=20):
    """The hull and hydro tables of a synthetic Wigley hull under ``root``, as the stages lay them out."""
    sec, mass, coef = wigley_tables(n=n, L=100.0, n_omega=120, omega_max=8.0)
    hydrostatics = pd.DataFrame({"quantity": ["displacement", "gm_l"], "value": [RHO * np.sum(sec.area_m2 * 5.0), 120.0],
                                 "unit": ["kg", "m"]})
    paths = Paths(root)
    io.write_tables({"sections": (sec, paths.output("sections")), "mass": (mass, paths.output("mass")),
                     "sectional_coefficients": (coef, paths.output("sectional_coefficients")),
                     "hydrostatics": (hydrostatics, paths.output("hydrostatics"))})
    return paths


TF_PARAMS = {  # the transfer_functions stage's parameters (stage_params) for the synthetic hull
    "linear": dict(formulation="relative_motion", smith_correction=False, wavelength_over_length_min=0.3,
                   wavelength_over_length_max=3.0, n_wavelengths=60),
    "ship": {"length_m": 100.0, "water_density_kg_m3": RHO, "pitch_gyradius_over_length": 0.25},
    "speed": {"froude_number": 0.2},
    "waves": {"wavelength_over_length": [0.5, 1.0, 1.234]},
}
LINEAR_PARAMS = {"linear": {"time_step_s": 0.05, "n_periods": 10}, "ship": {"length_m": 100.0},
                 "speed": {"froude_number": 0.2}, "output": {"strip_histories": True}}


def _one_case(ratio=1.234, wh=25):
    cfg = {"ship": {"length_m": 100.0}, "waves": {"wavelength_over_length": [ratio], "wavelength_over_height": [wh]}}
    return tconfig.cases(cfg)


@pytest.fixture(scope="module")
def synthetic_run(tmp_path_factory):
    """transfer_functions and linear (with the strip histories) on a synthetic hull, through run_stage."""
    paths = _synthetic_inputs(tmp_path_factory.mktemp("synthetic"))
    run_stage("transfer_functions", TF_PARAMS, paths, {})
    cases = _one_case()
    run_stage("linear", LINEAR_PARAMS, paths, cases)
    (cid,) = cases
    return paths, cid


def test_transfer_functions_stage_on_a_synthetic_hull(synthetic_run):
    tf = io.read_table(synthetic_run[0].output("transfer_functions"), "transfer_functions")
    ratios = np.unique(tf["wavelength_over_length"])
    assert ratios.size == 63 and 1.234 in ratios.tolist()
    assert set(tf["quantity"]) == set(strip.UNITS)
    bm = tf["x_m"][tf["quantity"] == "bending_moment"]
    assert all(np.any(np.isclose(bm, f * 100.0)) for f in STATIONS.values())


def test_linear_stage_on_a_synthetic_hull(synthetic_run):
    paths, cid = synthetic_run
    lin = io.read_table(paths.output("linear", cid), "linear")
    rel = io.read_table(paths.output("relative_motion", cid), "relative_motion")
    summ = io.read_table(paths.output("summary_linear", cid), "summary_linear")
    case = io.read_table(paths.output("case", cid), "case")
    assert list(summ["item"]) == list(ITEMS)
    assert rel["x_m"].min() >= 50.0 and np.unique(rel["strip"]).size == 10
    assert np.all(np.diff(lin["t_s"]) > 0)
    val = dict(zip(case["quantity"], case["value"]))
    assert int(val["n_samples"]) == lin["t_s"].size
    assert val["wave_amplitude_m"] == val["wave_height_m"] / 2 == _one_case()[cid]["height_m"] / 2
    np.testing.assert_allclose(val["encounter_period_s"], 2 * np.pi / val["encounter_omega_rad_s"], rtol=1e-15)
    # the relative motion file agrees with linear.csv at the strip nearest the FP
    last = rel["strip"] == rel["strip"].max()
    np.testing.assert_allclose(rel["t_s"][last], lin["t_s"])


def test_response_rebuilds_the_histories(synthetic_run):
    """response.csv + case.csv give the strip histories and the VBM of linear.csv (tables rounded to their digits)."""
    paths, cid = synthetic_run
    case = io.read_table(paths.output("case", cid), "case")
    val = dict(zip(case["quantity"], case["value"]))
    resp = io.read_table(paths.output("response", cid), "response")
    t = response.time_axis(int(val["n_samples"]), val["time_step_s"])

    def hist(quantity, x=None):
        m = (resp["quantity"] == quantity) & (True if x is None else np.isclose(resp["x_m"], x))
        q = resp["real"][m] + 1j * resp["imag"][m]
        return m, response.harmonic_history(q, val["wave_amplitude_m"], val["encounter_omega_rad_s"],
                                            val["phase_origin_rad"], t)

    rel = io.read_table(paths.output("relative_motion", cid), "relative_motion")
    for quantity, col in (("relative_motion", "relative_motion_m"), ("relative_velocity", "relative_velocity_m_s")):
        m, h = hist(quantity)
        assert np.all(resp["strip"][m] >= 0)
        np.testing.assert_array_equal(np.repeat(resp["strip"][m], t.size), rel["strip"])
        np.testing.assert_array_equal(io.round_significant(h.ravel(), io.TABLES["relative_motion"].digits), rel[col])
    lin = io.read_table(paths.output("linear", cid), "linear")
    m, _ = hist("bending_moment")
    assert np.all(resp["strip"][m] == -1) and np.all(np.diff(resp["x_m"][m]) > 0)
    for name, key in (("SS2", "ss2"), ("SS5", "ss5"), ("SS7.5", "ss75")):
        m, h = hist("bending_moment", STATIONS[name] * 100.0)
        assert m.sum() == 1
        np.testing.assert_array_equal(io.round_significant(h[0] / 1e3, io.TABLES["linear"].digits), lin[f"vbm_{key}_knm"])


def test_linear_stage_without_strip_histories_and_with_a_missing_wavelength(synthetic_run, tmp_path):
    paths, _ = synthetic_run
    other = Paths(tmp_path, inputs={"transfer_functions": paths.root, "sections": paths.root})
    params = dict(LINEAR_PARAMS, output={"strip_histories": False})
    cases = _one_case()
    run_stage("linear", params, other, cases)
    (cid,) = cases
    assert other.output("response", cid).exists() and not other.output("relative_motion", cid).exists()
    with pytest.raises(ValueError, match="case wavelength"):
        run_stage("linear", params, other, _one_case(ratio=0.77))


def test_bad_inputs_are_named(wigley):
    with pytest.raises(ValueError, match="linear.formulation"):
        strip.solve(wigley, [100.0], speed_m_s=1.0, formulation="panel")
    with pytest.raises(ValueError, match="outside the frequency grid"):
        strip.solve(wigley, [1.0], speed_m_s=5.0)
    sec, mass, coef = wigley_tables(n=10)
    strips = Strips.from_columns(sec)
    with pytest.raises(ValueError, match="mass: no mass_kg_m for strip"):
        strip.strip_hull(strips, mass[mass.strip != 4], coef, length_m=100.0, water_density_kg_m3=RHO)
    with pytest.raises(ValueError, match="sectional_coefficients: a33_kg_m or b33_kg_m_s missing"):
        strip.strip_hull(strips, mass, coef.iloc[1:], length_m=100.0, water_density_kg_m3=RHO)
    sec.loc[3, "x_aft_m"] += 0.5
    with pytest.raises(ValueError, match="contiguous"):
        Strips.from_columns(sec)


def test_strip_hull_reads_the_long_coefficient_table(wigley):
    """The (n_omega, n_strip) grids hold the table's values unchanged, whatever the row order."""
    sec, mass, coef = wigley_tables()
    shuffled = coef.sample(frac=1.0, random_state=1)
    hull = strip.strip_hull(Strips.from_columns(sec), mass.iloc[::-1], shuffled, length_m=100.0,
                            water_density_kg_m3=RHO)
    np.testing.assert_array_equal(hull.a33_kg_m, wigley.a33_kg_m)
    np.testing.assert_array_equal(hull.b33_kg_m_s, wigley.b33_kg_m_s)
    np.testing.assert_array_equal(hull.mass_kg_m, wigley.mass_kg_m)
    np.testing.assert_array_equal(hull.omega_rad_s, np.unique(coef["omega_rad_s"]))
    np.testing.assert_array_equal(wigley.a33_kg_m, coef["a33_kg_m"].to_numpy().reshape(-1, 40))


# --------------------------------------------------------------------------- S175 benchmark
TABLE3_BOUNDS = {"PITCH": 0.10, "RwFP": 0.10, "VaFP": 0.10, "VaAP": 0.10, "RwAP": 0.25, "VBM5": 0.20}


@pytest.fixture(scope="module")
def s175(tmp_path_factory):
    """The default S175 configuration through hull, hydro and our stages (conftest.Pipeline), for
    the default formulation and for stf + smith_correction, H/lambda = 1/30 cases."""
    import shutil

    from conftest import Pipeline, s175_config

    from twostep.stages import stage_params

    # the double amplitudes do not depend on the time step: a coarse one keeps the fixture fast
    cfg = s175_config(linear={"time_step_s": 0.2})
    base = Pipeline(tmp_path_factory.mktemp("s175"), cfg)
    base.hull()
    base.hydro()
    cases = [cid for cid, c in tconfig.cases(cfg).items() if c["wavelength_over_height"] == 30]
    out = {"cfg": cfg}
    # "summaries": the default formulation; "stf_smith": the option that matches the study's method
    variants = {"summaries": {}, "stf_smith": {"formulation": "stf", "smith_correction": True}}
    for name, lin in variants.items():
        p = Pipeline(tmp_path_factory.mktemp(name), s175_config(linear={"time_step_s": 0.2, **lin}))
        shutil.copytree(base.root, p.root, dirs_exist_ok=True)
        p.transfer_functions()
        if name == "summaries":
            out["sol"] = tf_stage.solution(stage_params(p.cfg, "transfer_functions"), p.paths)
        out[name] = {}
        for cid in cases:
            p.linear(cid)
            out[name][cid] = pd.read_csv(p.path("summary_linear", cid)).set_index("item")["linear"]
    return out


def _study_linear(ratio, item, hl="1/30"):
    from importlib import resources

    t3 = pd.read_csv(str(resources.files("twostep") / "data" / "watanabe1999_table3.csv"))
    sel = t3[(t3["program"] == "Linear") & (t3["wavelength_over_L"] == ratio)
             & (t3["waveheight_over_wavelength"] == hl) & (t3["item"] == item)]
    return float(sel["double_amplitude"].iloc[0])


def test_s175_sectional_loads_close(s175):
    res = strip.closure_residuals(s175["sol"])
    assert res["shear"].max() < 0.01 and res["moment"].max() < 0.01


def test_s175_study_vbm_is_in_tonne_force_metres(s175):
    """Our VBM5 in kN m over the printed values at lambda/L = 1 and 2 is near g = 9.81, not 1.

    Our motions agree with the study's linear motions to within ~25 %, so a factor 9.8 in the
    moment can only be the unit: the printed numbers are tf m (1 tf m = 9.80665 kN m).
    """
    for ratio in (1.0, 2.0):
        cid = tconfig.case_id(ratio, 30)
        r = s175["summaries"][cid]["VBM5"] / _study_linear(ratio, "VBM5")
        assert abs(math.log(r / 9.80665)) < abs(math.log(r)) / 4


# Measured with the default (relative_motion, no Smith correction) S175 model: ours / study Linear.
_MISS = {
    (1.0, "PITCH"): "1.13", (1.0, "RwFP"): "1.11", (1.0, "VaFP"): "1.13", (1.0, "VaAP"): "1.15",
    (1.0, "RwAP"): "1.34", (2.0, "PITCH"): "1.11", (2.0, "RwFP"): "1.25", (2.0, "VaFP"): "1.16",
    (2.0, "VBM5"): "0.76",
}
_WHY = {
    "motion": "the default (IST2: relative motion, no Smith correction) takes the wave pressure at the surface over "
              "the whole draught, e^(-k T*) = 0.75-0.85 at lambda/L 1-2, i.e. 15-25 % more excitation than the "
              "study's linear method; with stf + smith_correction every item is within its bound "
              "(test_s175_stf_smith_against_table3_linear); RwAP amplifies the pitch excess through the "
              "cancellation of s and zeta at the AP",
    "VBM5": "at lambda/L 2 the amidships VBM depends on where the speed-dependent load sits: Gerritsma-Beukelman keep "
            "N' Dr/Dt outside D/Dt (STF, no Smith: 1.16; STF + Smith: 0.98; GB + Smith: 0.60), so this is the "
            "formulation, not the depth correction",
}


def _reason(r, i):
    why = _WHY["VBM5"] if i == "VBM5" else _WHY["motion"]
    return f"ours/study = {_MISS[(r, i)]} outside +-{TABLE3_BOUNDS[i]:.0%}: {why}; not tuned away"


@pytest.mark.parametrize(
    "ratio,item",
    [
        pytest.param(r, i, marks=pytest.mark.xfail(strict=True, reason=_reason(r, i)))
        if (r, i) in _MISS else (r, i)
        for r in (1.0, 2.0) for i in TABLE3_BOUNDS
    ],
)
def test_s175_against_table3_linear(s175, ratio, item):
    """Watanabe & Guedes Soares (1999) Table 3 `Linear` column, H/lambda = 1/30 (linear: 1/20 is the same)."""
    ours = s175["summaries"][tconfig.case_id(ratio, 30)][item]
    ref = _study_linear(ratio, item)
    if item.startswith("VBM"):
        ref *= 9.80665  # tf m -> kN m (test_s175_study_vbm_is_in_tonne_force_metres)
    assert abs(ours / ref - 1) <= TABLE3_BOUNDS[item]


@pytest.mark.parametrize("ratio", [1.0, 2.0])
@pytest.mark.parametrize("item", list(TABLE3_BOUNDS))
def test_s175_stf_smith_against_table3_linear(s175, ratio, item):
    """The stf + smith_correction option against the same Table 3 `Linear` values and bounds."""
    ours = s175["stf_smith"][tconfig.case_id(ratio, 30)][item]
    ref = _study_linear(ratio, item) * (9.80665 if item.startswith("VBM") else 1.0)
    assert abs(ours / ref - 1) <= TABLE3_BOUNDS[item]


# --------------------------------------------------------------------------- Wigley experiments
# Journee, J.M.J., 1992. Experiments and calculations on four Wigley hullforms. Delft University of
# Technology, Ship Hydromechanics Laboratory, report 909: Tables 10-III and 10-IV (p. 57-58), zero
# speed, regular head waves, model free in heave and pitch: lambda/L -> (z_a/zeta_a,
# theta_a L/(2 pi zeta_a)). The numbers are those of a public transcription (page-verified by its
# author, not re-checked here against the original); the forward-speed tables (Fn 0.2, 0.3) were not
# found. Form (alpha = 0): y = B/2 (1 - zeta^2)(1 - xi^2)(1 + 0.2 xi^2), xi = 2x/L - 1,
# zeta = (d - z)/d; L = 3 m, d = 0.1875 m, B = 0.3 m (III) / 0.6 m (IV), k_yy = 0.25 L, fresh water.
WIGLEY_TABLE10 = {
    "III": {1.0: (0.29, 0.57), 1.25: (0.45, 0.63), 1.5: (0.57, 0.57), 1.75: (0.67, 0.54), 2.0: (0.74, 0.50)},
    "IV": {1.0: (0.30, 0.57), 1.25: (0.43, 0.62), 1.5: (0.65, 0.69), 1.75: (0.71, 0.60), 2.0: (0.79, 0.54)},
}
WIGLEY_BEAM = {"III": 0.3, "IV": 0.6}
# A-priori bounds for strip theory at lambda/L >= 1 (the tolerances of a public zero-speed panel-code
# comparison against the same tables): heave 15 %, pitch 25 %.
WIGLEY_TOL = {"heave": 0.15, "pitch": 0.25}


def _wigley_offsets(path, B, L=3.0, d=0.1875, n=21):
    rows = []
    for i, x in enumerate(np.linspace(0.0, L, n)):
        xi = 2 * x / L - 1
        for zeta in np.linspace(1.0, 0.0, 11):
            rows.append((i, x, d * (1 - zeta), B / 2 * (1 - zeta**2) * (1 - xi**2) * (1 + 0.2 * xi**2)))
        for z in (0.25, 0.3):  # wall-sided above the waterline
            rows.append((i, x, z, B / 2 * (1 - xi**2) * (1 + 0.2 * xi**2)))
    pd.DataFrame(rows, columns=["station", "x_from_ap_m", "z_above_base_m", "half_breadth_m"]).to_csv(path, index=False)


@pytest.fixture(scope="module")
def wigley_models(tmp_path_factory):
    """Hull and hydro stages of the Wigley models III and IV, then the strip model (zero speed)."""
    from conftest import Pipeline, default_config

    d = tmp_path_factory.mktemp("wigley")
    out = {}
    for model, B in WIGLEY_BEAM.items():
        _wigley_offsets(d / f"offsets_{model}.csv", B)
        cfg = default_config()
        cfg["ship"].update(offsets_csv=str(d / f"offsets_{model}.csv"), length_m=3.0, breadth_m=B, draught_m=0.1875,
                           depth_m=0.3, kg_m=0.17, pitch_gyradius_over_length=0.25, water_density_kg_m3=1000.0)
        cfg["hull"].update(flare_extension="vertical")
        cfg["hydro"].update(omega_min_rad_s=1.0, omega_max_rad_s=9.0)
        cfg["speed"]["froude_number"] = 0.0
        tconfig.check_config(cfg)
        p = Pipeline(d / model, cfg).hull().hydro()
        out[model] = tf_stage.read_strip_hull(p.paths, length_m=3.0, water_density_kg_m3=1000.0)
    return out


def _wigley_ratios(hull, model, smith):
    ratios = sorted(WIGLEY_TABLE10[model])
    sol = strip.solve(hull, np.array(ratios) * 3.0, speed_m_s=0.0, smith_correction=smith)
    heave = np.abs(sol.heave) / np.array([WIGLEY_TABLE10[model][r][0] for r in ratios])
    pitch = np.abs(sol.pitch) * 3.0 / (2 * np.pi) / np.array([WIGLEY_TABLE10[model][r][1] for r in ratios])
    return {"heave": heave, "pitch": pitch}


_WIGLEY_HEAVE_NO_SMITH = (
    "default without the Smith correction: computed/measured heave 1.12-1.39 (III 1.28 1.34 1.30 1.24 1.20, "
    "IV 1.22 1.39 1.14 1.17 1.12 at lambda/L 1-2): the wave pressure taken at the surface over the whole "
    "draught overestimates the heave excitation by 1/e^(-k T*) = 1.14-1.30 here; not tuned away"
)
_WIGLEY_IV_PITCH_SMITH = (
    "model IV (B/L = 0.2) with the Smith correction: computed/measured pitch 0.89 0.87 0.75 0.80 0.81 at "
    "lambda/L 1-2, 0.75 at 1.5 just outside 25 %: the mean-draught equivalent depth cuts the pitch "
    "excitation by e^(-k T*) = 0.88 there, and the measured pitch of the beamy model peaks at 1.5 "
    "(0.62, 0.69, 0.60) where the strip model is flat (0.54-0.52); not tuned away"
)


@pytest.mark.parametrize(
    "model,quantity,smith",
    [
        pytest.param(m, q, s, marks=pytest.mark.xfail(strict=True, reason=why)) if why else (m, q, s)
        for m in WIGLEY_BEAM
        for q, s in (("pitch", False), ("heave", False), ("heave", True), ("pitch", True))
        for why in [
            _WIGLEY_HEAVE_NO_SMITH if (q, s) == ("heave", False)
            else _WIGLEY_IV_PITCH_SMITH if (m, q, s) == ("IV", "pitch", True) else None
        ]
    ],
)
def test_wigley_zero_speed_against_journee_1992(wigley_models, model, quantity, smith):
    r = _wigley_ratios(wigley_models[model], model, smith)[quantity]
    assert np.all(np.abs(r - 1) <= WIGLEY_TOL[quantity]), np.round(r, 3)


def test_transfer_function_lookup_and_interpolation(wigley):
    sol = strip.solve(wigley, [100.0, 150.0], speed_m_s=speed(0.2))
    tf = tf_stage.transfer_function_table(sol)
    cuts = strip.output_positions(wigley)["cuts"]
    exact = sol.sectional_loads(cuts)[1][1]
    np.testing.assert_allclose(response.transfer_function(tf, 1.5, "bending_moment", cuts), exact, rtol=1e-8)
    # between tabulated cuts: linear interpolation of a smooth moment, within 1 % of its peak
    mid = 0.5 * (cuts[1:] + cuts[:-1])
    got = response.transfer_function(tf, 1.5, "bending_moment", mid)
    ref = sol.sectional_loads(mid)[1][1]
    assert np.max(np.abs(got - ref)) < 0.01 * np.abs(exact).max()
    assert abs(response.transfer_function(tf, 1.0, "pitch") - sol.pitch[0]) < 1e-8 * abs(sol.pitch[0])
    with pytest.raises(ValueError, match="outside the tabulated range"):
        response.transfer_function(tf, 1.0, "bending_moment", [200.0])
