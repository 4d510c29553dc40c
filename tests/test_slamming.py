"""Slamming stage: impact-force models against the analytic wedge-entry solutions, detection,
immersion-history identities, convergence with the time step, and the stage's tables.

The inputs are built synthetically (wedge or flared sections with an analytic flat-plate
added mass, harmonic relative motions), so that these tests do not depend on the hydro and
linear stages or on ``results/`` of the checkout; the S175 test at the end runs those stages.
"""

from __future__ import annotations

import importlib.util
import math

import numpy as np
import pandas as pd
import pytest
from scipy import integrate, optimize

from twostep import GRAVITY_M_S2, io, slamming
from twostep.response import harmonic_history, time_axis
from twostep.stages import Paths, case_values, run_stage
from twostep.stages import slamming as stage
from twostep.strips import Strips

RHO = 1025.0
L = 175.0
T = 9.5
DEPTH = 15.4
G = GRAVITY_M_S2


# ------------------------------------------------------------------------------ synthetic hull
def wedge_profile(beta_deg):
    tb = math.tan(math.radians(beta_deg))
    return lambda z: np.asarray(z, float) / tb, lambda z: np.full_like(np.asarray(z, float), 1.0 / tb)


def flared_profile(beta_deg=15.0, flare=0.08):
    """Half-breadth y = z/tan(beta) + flare z^2: a fine V bottom with bow flare above."""
    tb = math.tan(math.radians(beta_deg))
    return (lambda z: np.asarray(z, float) / tb + flare * np.asarray(z, float) ** 2,
            lambda z: 1.0 / tb + 2 * flare * np.asarray(z, float))


def synthetic_tables(xs, profile, *, n_draughts=200, deck_m=DEPTH):
    """sections, contours and impact tables of strips with the same section ``profile``.

    The impact table is the flat-plate (von Kármán) added mass of the immersed section,
    m = rho pi y(d)^2 / 2, dm/dd = rho pi y y', from d = 0 to the deck (keel at z = 0).
    """
    y, dy = profile
    edges = np.concatenate([[xs[0] - 2], (xs[1:] + xs[:-1]) / 2, [xs[-1] + 2]])  # contiguous strips
    sections = pd.DataFrame(
        {
            "strip": np.arange(len(xs)), "x_m": xs, "x_aft_m": edges[:-1], "x_fore_m": edges[1:],
            "keel_z_m": 0.0, "breadth_m": 2 * y(T), "draught_m": T, "area_m2": 1.0,
            "deck_breadth_m": 2 * y(deck_m),
        }
    )
    z = np.linspace(0.0, deck_m, 400)
    contours = pd.concat(
        [pd.DataFrame({"strip": i, "x_m": x, "z_m": z, "half_breadth_m": y(z), "extended": 0}) for i, x in enumerate(xs)],
        ignore_index=True,
    )
    d = np.linspace(0.0, deck_m, n_draughts)
    impact = pd.concat(
        [
            pd.DataFrame(
                {"strip": i, "x_m": x, "draught_m": d, "breadth_m": 2 * y(d),
                 "m_inf_kg_m": RHO * math.pi * y(d) ** 2 / 2, "dm_inf_dd_kg_m2": RHO * math.pi * y(d) * dy(d)}
            )
            for i, x in enumerate(xs)
        ],
        ignore_index=True,
    )
    return sections, contours, impact


def harmonic_motion(xs, amplitudes_m, omega, *, dt=0.01, n_periods=10, phases=None):
    """relative_motion table: r = R cos(omega t + phi), Dr/Dt = -R omega sin(omega t + phi)."""
    t = np.arange(0.0, n_periods * 2 * math.pi / omega + 1e-9, dt)
    phases = np.zeros(len(xs)) if phases is None else phases
    frames = []
    for i, (x, a, p) in enumerate(zip(xs, amplitudes_m, phases)):
        frames.append(pd.DataFrame({
            "t_s": t, "strip": i, "x_m": x,
            "relative_motion_m": a * np.cos(omega * t + p),
            "relative_velocity_m_s": -a * omega * np.sin(omega * t + p),
        }))
    return pd.concat(frames, ignore_index=True)


DEFAULTS = dict(
    forebody_from_x_over_l=0.6, threshold_velocity_coefficient=0.093, bottom_model="wagner",
    bottom_height_over_draught=0.1, min_deadrise_deg=5.0, ochi_motter_k0=None,
    momentum_slamming=True, swell_up_factor=1.0,
)


def columns(df: pd.DataFrame) -> dict:
    """A table as the stage holds it: column name -> numpy array."""
    return {c: df[c].to_numpy() for c in df.columns}


def tables(rm, sections, impact, contours, **kw):
    """The slam_events and slam_loads tables (DataFrames) of the relative motions ``rm`` (long format)."""
    r = rm.pivot(index="t_s", columns="strip", values="relative_motion_m").sort_index()
    v = rm.pivot(index="t_s", columns="strip", values="relative_velocity_m_s").sort_index()
    x = rm.groupby("strip")["x_m"].first()[r.columns]
    events, loads = stage.slam_tables(
        r.index.to_numpy(float), r.columns.to_numpy(), x.to_numpy(float), r.to_numpy().T, v.to_numpy().T,
        Strips.from_columns(columns(sections)), columns(impact), columns(contours),
        length_m=L, water_density_kg_m3=RHO, **{**DEFAULTS, **kw},
    )
    return pd.DataFrame(events), pd.DataFrame(loads)


def one_section(profile, beta_deg=None, *, h_b=0.1 * T, deck=DEPTH):
    sections, contours, impact = synthetic_tables(np.array([160.0]), profile, deck_m=deck)
    return slamming.StripSection.from_strip(
        Strips.from_columns(columns(sections)), 0, impact["draught_m"], impact["m_inf_kg_m"], contours["z_m"],
        contours["half_breadth_m"], bottom_height_over_draught=h_b / T, min_deadrise_deg=1.0,
    )


# ------------------------------------------------------------------------------ wedge entry
def wagner_half_width(h, beta):
    """c from Wagner's condition int_0^{pi/2} f(c sin th) dth = (pi/2) h for f(y) = y tan(beta), solved numerically."""
    f = lambda c: integrate.quad(lambda th: c * math.sin(th) * math.tan(beta), 0, math.pi / 2)[0] - math.pi / 2 * h
    return optimize.brentq(f, 1e-12, 100 * h / math.tan(beta) + 1)


@pytest.mark.parametrize("beta_deg", [5.0, 10.0, 20.0, 30.0])
def test_wedge_force_against_von_karman_and_wagner_momentum(beta_deg):
    """Constant-speed wedge entry: F = d(mV)/dt with m = rho pi c^2/2, c from the undisturbed
    surface (von Kármán 1929) or from Wagner's (1932) condition, differentiated numerically;
    and the closed forms F = rho pi V^3 t/tan^2 b and (pi^3/4) rho V^3 t/tan^2 b (METHODS §4.1-4.2)."""
    beta, V = math.radians(beta_deg), 4.0
    t = np.linspace(0.02, 0.3, 15)
    dt = 1e-5
    m_vk = lambda tt: RHO * math.pi * (V * tt / math.tan(beta)) ** 2 / 2
    m_w = lambda tt: RHO * math.pi * wagner_half_width(V * tt, beta) ** 2 / 2
    f_vk_ref = np.array([(m_vk(tt + dt) - m_vk(tt - dt)) / (2 * dt) * V for tt in t])
    f_w_ref = np.array([(m_w(tt + dt) - m_w(tt - dt)) / (2 * dt) * V for tt in t])
    f_vk = slamming.wedge_impact_force(V * t, V, beta, model="von_karman", water_density_kg_m3=RHO)
    f_w = slamming.wedge_impact_force(V * t, V, beta, model="wagner", water_density_kg_m3=RHO)
    np.testing.assert_allclose(f_vk, f_vk_ref, rtol=1e-6)
    np.testing.assert_allclose(f_w, f_w_ref, rtol=1e-5)
    np.testing.assert_allclose(f_vk, RHO * math.pi * V**3 * t / math.tan(beta) ** 2, rtol=1e-12)
    np.testing.assert_allclose(f_w / f_vk, (math.pi / 2) ** 2, rtol=1e-12)
    # Ochi-Motter form with k0 = pi/tan(beta) over the undisturbed wetted breadth is von Kármán
    f_om = slamming.pressure_impact_force(2 * V * t / math.tan(beta), V, k0=math.pi / math.tan(beta), water_density_kg_m3=RHO)
    np.testing.assert_allclose(f_om, f_vk, rtol=1e-12)


def test_wagner_coefficient_table_of_methods():
    """F/(rho V^3 t) of Wagner at 10 and 30 degrees: 249.3 and 23.3 (METHODS §4.3 table, a recomputation)."""
    for beta_deg, ref in ((10.0, 249.3), (30.0, 23.3)):
        f = slamming.wedge_impact_force(1.0, 1.0, math.radians(beta_deg), model="wagner", water_density_kg_m3=1.0)
        assert float(f) == pytest.approx(ref, rel=2e-3)


def test_local_deadrise_of_a_wedge_and_a_flat_bottom():
    y, _ = wedge_profile(12.0)
    z = np.linspace(0, 6, 50)
    beta = slamming.local_deadrise(z, y(z), keel_z_m=0.0, height_m=0.95, min_deadrise_deg=1.0)
    assert math.degrees(beta) == pytest.approx(12.0, abs=1e-9)
    flat = slamming.local_deadrise([0, 0, 5], [0, 20, 20], keel_z_m=0.0, height_m=0.95, min_deadrise_deg=5.0)
    assert math.degrees(flat) == pytest.approx(5.0)


@pytest.mark.parametrize("model", ["wagner", "von_karman", "ochi_motter", "none"])
def test_constant_speed_entry_through_the_strip_model(model):
    """An emerged wedge section re-entering at constant speed V > v*: the strip model's force in the
    bottom region (d < h_b) is the analytic wedge force C rho V^2 d/tan^2 b (C = pi for von Kármán,
    for ochi_motter with k0 = pi/tan b and for 'none', whose momentum force of the flat-plate table
    is von Kármán's), its impulse C rho V h_b^2/(2 tan^2 b); above h_b the momentum force of the
    flat-plate table, rho pi V^2 d/tan^2 b (the secants at the intervals' midpoints are exact for
    m ~ d^2)."""
    beta_deg, V, t0 = 10.0, 5.0, 0.5
    tb = math.tan(math.radians(beta_deg))
    sec = one_section(wedge_profile(beta_deg))
    assert math.degrees(sec.deadrise_rad) == pytest.approx(beta_deg, abs=1e-6)
    t = np.arange(0.0, 1.2 + 1e-9, 0.01)
    d = V * (t - t0)
    k0 = math.pi / tb
    fb, fm, ev = slamming.strip_slamming(
        t, d, np.full_like(t, V), sec, bottom_model=model, momentum_slamming=True,
        threshold_velocity_m_s=slamming.threshold_velocity(L), water_density_kg_m3=RHO, ochi_motter_k0=k0,
    )
    h_b = sec.bottom_height_m
    c = {"wagner": math.pi**3 / 4, "von_karman": math.pi, "ochi_motter": math.pi, "none": math.pi}[model]
    bottom = (d > 0) & (d < h_b - 1e-9)
    # 'none': below the first midpoint of the table the slope is held (the flat-plate limit)
    exact = bottom & (d > (sec.table_draught_m[1] / 2 if model == "none" else 0.0))
    np.testing.assert_allclose(fb[exact], c * RHO * V**2 * d[exact] / tb**2, rtol=1e-9)
    assert np.all(fb[~bottom] == 0) and np.all(fm[bottom] == 0)
    after = d > h_b + 1e-9
    np.testing.assert_allclose(fm[after], RHO * math.pi * V**2 * d[after] / tb**2, rtol=1e-9)
    (b,) = [e for e in ev if e["kind"] == "bottom"]
    assert b["t_s"] == pytest.approx(t0, abs=1e-9)
    assert b["entry_velocity_m_s"] == pytest.approx(V) and b["threshold_rate_m_s"] == pytest.approx(V)
    assert b["deadrise_deg"] == pytest.approx(beta_deg, abs=1e-6)
    assert b["impulse_n_s_m"] == pytest.approx(c * RHO * V * h_b**2 / (2 * tb**2), rel=1e-9 if model != "none" else 2e-3)  # none: the held slope below d_1/2
    assert b["peak_force_n_m"] == pytest.approx(c * RHO * V * V * h_b / tb**2, rel=1e-9)
    (m,) = [e for e in ev if e["kind"] == "momentum"]
    assert m["t_start_s"] == pytest.approx(t0 + h_b / V, abs=1e-9) and m["entry_velocity_m_s"] == pytest.approx(V)


def test_threshold_velocity_decides_the_bottom_slam():
    """Ochi: v* = 0.093 sqrt(g L) = 3.85 m/s for the S175; a re-entry just below it is no bottom slam
    but takes the same force: the threshold decides what is counted, not which physics acts."""
    v_star = slamming.threshold_velocity(L)
    assert v_star == pytest.approx(0.093 * math.sqrt(G * L)) and v_star == pytest.approx(3.853, abs=1e-3)
    sec = one_section(wedge_profile(10.0))
    t = np.arange(0.0, 2.0, 0.01)
    V = v_star
    forces = []
    for threshold, kind in ((1.02 * V, "bottom_entry"), (0.98 * V, "bottom")):
        fb, fm, ev = slamming.strip_slamming(t, V * (t - 0.5), np.full_like(t, V), sec, bottom_model="wagner",
                                             momentum_slamming=True, threshold_velocity_m_s=threshold, water_density_kg_m3=RHO)
        assert [e["kind"] for e in ev if e["kind"].startswith("bottom")] == [kind]
        forces.append((fb, fm))
    np.testing.assert_array_equal(forces[0][0], forces[1][0])
    np.testing.assert_array_equal(forces[0][1], forces[1][1])


def test_threshold_is_tested_on_the_rate_in_the_ships_frame():
    """The force law takes Dd/Dt, Ochi's threshold the rate given as threshold_rate_m_s (-dr/dt at
    the strip): a re-entry at Dd/Dt below v* is a slam when the ship-frame rate is above it."""
    v_star = slamming.threshold_velocity(L)
    sec = one_section(wedge_profile(10.0))
    t = np.arange(0.0, 2.0, 0.01)
    V = 0.9 * v_star
    for rate, kind in ((0.95 * v_star, "bottom_entry"), (1.05 * v_star, "bottom")):
        _, _, ev = slamming.strip_slamming(t, V * (t - 0.5), np.full_like(t, V), sec, bottom_model="von_karman",
                                           momentum_slamming=True, threshold_velocity_m_s=v_star, water_density_kg_m3=RHO,
                                           threshold_rate_m_s=np.full_like(t, rate))
        (b,) = [e for e in ev if e["kind"].startswith("bottom")]
        assert b["kind"] == kind and b["threshold_rate_m_s"] == pytest.approx(rate) and b["entry_velocity_m_s"] == pytest.approx(V)


def flat_bottom_profile(half_breadth=12.0, bilge=1.5):
    """A barge-like section: a flat bottom of half-breadth ``half_breadth - bilge`` and a round bilge."""
    def y(z):
        z = np.asarray(z, float)
        zc = np.minimum(z, bilge)
        return half_breadth - bilge + np.sqrt(np.maximum(bilge**2 - (bilge - zc) ** 2, 0.0))
    return y, None


@pytest.mark.parametrize("model", ["wagner", "von_karman", "ochi_motter", "none"])
def test_every_force_near_a_flat_keel_is_at_most_the_deadrise_bound(model):
    """Issue 16: a flat-bottomed strip whose keel emerges by 3 cm and re-enters at 2.2 m/s, below
    the threshold (as strip 26 of the S175 at wl1.00_h20). Its flat-plate added mass jumps within
    centimetres, so the table's momentum force is unbounded there (1.8 MN/m at d = 0.08 m before
    the fix); every force of the bottom region must be at most the wedge at the minimum deadrise,
    C rho d V^2/tan^2(5 deg) (C = pi^3/4 for wagner, pi otherwise), and none of them counts as a slam."""
    y, _ = flat_bottom_profile()
    xs = np.array([115.0])
    sections, contours, impact = synthetic_tables(xs, (y, lambda z: np.gradient(y(z), z)))
    d_tab = impact["draught_m"].to_numpy()
    # m_inf of the flat plate of the section's wetted half-breadth (no derivative needed: the stage uses m_inf)
    impact["m_inf_kg_m"] = RHO * math.pi * y(d_tab) ** 2 / 2 * (d_tab > 0)
    sec = slamming.StripSection.from_strip(
        Strips.from_columns(columns(sections)), 0, impact["draught_m"], impact["m_inf_kg_m"], contours["z_m"],
        contours["half_breadth_m"], bottom_height_over_draught=0.1, min_deadrise_deg=5.0,
    )
    t = np.arange(0.0, 12.0, 0.005)
    # d = T - R cos(w t) with R - T = 3 cm; the rate of the force law Dd/Dt = 2.2 m/s while entering
    # (Dr/Dt and dr/dt differ in phase at the bow: the keel can re-enter at 2.2 m/s after 3 cm)
    w = OMEGA_E
    d, v = T - (T + 0.03) * np.cos(w * t), 2.2 * np.sign(np.sin(w * t))
    fb, fm, ev = slamming.strip_slamming(t, d, v, sec, bottom_model=model, momentum_slamming=True,
                                         threshold_velocity_m_s=slamming.threshold_velocity(L), water_density_kg_m3=RHO,
                                         ochi_motter_k0=50.0)
    c = math.pi**3 / 4 if model == "wagner" else math.pi  # Wagner's wedge bounds Wagner's model
    bound = c * RHO * np.maximum(d, 0) * v**2 / math.tan(math.radians(5.0)) ** 2
    region = (d > 0) & (d < sec.bottom_height_m) & (v > 0)
    assert region.sum() > 5 and (fb[region] > 0).all()
    assert (fb <= bound * (1 + 1e-12)).all()
    assert not [e for e in ev if e["kind"] == "bottom"] and [e for e in ev if e["kind"] == "bottom_entry"]
    # the table's own momentum force there, which acted before the fix, is far above the bound
    near = region & (d < 0.08)
    assert near.any() and (slamming._momentum_force(sec, d[near], v[near]) > 10 * bound[near]).all()


def test_momentum_force_does_not_depend_on_the_table_spacing():
    """The same flared section tabulated at 40 and at 400 immersions: the momentum impulse and peak of
    a harmonic entry agree within 0.5 % (the secants at the intervals' midpoints are second-order)."""
    out = []
    for n in (40, 400):
        xs = np.array([0.9 * L])
        sections, contours, impact = synthetic_tables(xs, flared_profile(), n_draughts=n)
        events, _ = tables(harmonic_motion(xs, [6.0], OMEGA_E), sections, impact, contours, bottom_model="none")
        full = events[(events["complete"] == 1) & (events["kind"] == "momentum")]
        out.append((full["impulse_kn_s_m"].mean(), full["peak_force_kn_m"].mean()))
    np.testing.assert_allclose(out[0], out[1], rtol=5e-3)


# ------------------------------------------------------------------------------ harmonic motions
OMEGA_E = 0.75  # rad/s, an encounter frequency of the S175 at Fn 0.25 near lambda/L = 1


def steep_case(dt=0.01, **kw):
    xs = np.linspace(0.62 * L, 0.99 * L, 6)
    sections, contours, impact = synthetic_tables(xs, flared_profile())
    amps = np.linspace(8.0, 13.0, len(xs))  # the bow strips emerge (R > T) and go above the deck (R > 5.9 m)
    rm = harmonic_motion(xs, amps, OMEGA_E, dt=dt, phases=np.linspace(0, -0.6, len(xs)))
    return tables(rm, sections, impact, contours, **kw), rm


def test_forces_point_up_and_vanish_while_leaving_the_water():
    (events, loads), rm = steep_case()
    merged = loads.merge(rm, on=["t_s", "strip", "x_m"])
    immersion_rate = -merged["relative_velocity_m_s"]
    assert (loads["f_bottom_kn_m"] >= 0).all() and (loads["f_momentum_kn_m"] >= 0).all()
    leaving = immersion_rate <= 0
    assert (merged.loc[leaving, ["f_bottom_kn_m", "f_momentum_kn_m"]].to_numpy() == 0).all()
    # the two columns never act together: the bottom model replaces the momentum force
    assert not ((loads["f_bottom_kn_m"] > 0) & (loads["f_momentum_kn_m"] > 0)).any()
    assert {"bottom", "momentum"} <= set(events["kind"]) <= {"bottom", "bottom_entry", "momentum"}
    assert (loads["f_bottom_kn_m"] > 0).any() and (loads["f_momentum_kn_m"] > 0).any()
    # no force while the keel is out of the water
    dry = (T - merged["relative_motion_m"]) <= 0
    assert (merged.loc[dry, ["f_bottom_kn_m", "f_momentum_kn_m"]].to_numpy() == 0).all()


def test_impulse_converges_when_the_time_step_is_halved():
    (ev1, _), _ = steep_case(dt=0.01)
    (ev2, _), _ = steep_case(dt=0.005)
    ev1, ev2 = ev1[ev1["complete"] == 1], ev2[ev2["complete"] == 1]
    assert len(ev1) == len(ev2) > 20
    key = ["strip", "kind"]
    for (_, a), (_, b) in zip(ev1.sort_values(key + ["t_s"]).groupby(key), ev2.sort_values(key + ["t_s"]).groupby(key)):
        assert len(a) == len(b)
        np.testing.assert_allclose(a["t_s"].to_numpy(), b["t_s"].to_numpy(), atol=0.02)
        np.testing.assert_allclose(a["impulse_kn_s_m"].to_numpy(), b["impulse_kn_s_m"].to_numpy(), rtol=0.02)
        np.testing.assert_allclose(a["peak_force_kn_m"].to_numpy(), b["peak_force_kn_m"].to_numpy(), rtol=0.02)


def test_momentum_impulse_of_a_harmonic_entry_is_analytic():
    """m_inf linear in d (dm/dd = k), d = T - R cos(wt): the impulse of one entry is
    int_0^{pi/w} k (R w sin wt)^2 dt = k R^2 w pi/2; no emergence, no bottom slam, no deck."""
    k, R = 2.0e4, 4.0
    xs = np.array([0.9 * L])
    sections, contours, impact = synthetic_tables(xs, wedge_profile(20.0))
    impact["m_inf_kg_m"] = k * impact["draught_m"]
    impact["dm_inf_dd_kg_m2"] = k
    events, loads = tables(harmonic_motion(xs, [R], OMEGA_E), sections, impact, contours)
    assert set(events["kind"]) == {"momentum"}
    full = events[events["complete"] == 1]
    assert len(full) >= 8
    np.testing.assert_allclose(full["impulse_kn_s_m"], k * R**2 * OMEGA_E * math.pi / 2 / 1e3, rtol=1e-3)
    np.testing.assert_allclose(full["peak_force_kn_m"], k * (R * OMEGA_E) ** 2 / 1e3, rtol=1e-4)
    # the pulse starts at the trough of r, where the entry starts: the entry velocity is 0 there
    np.testing.assert_allclose(full["entry_velocity_m_s"], 0.0, atol=R * OMEGA_E * OMEGA_E * 0.01)
    assert (full["time_above_deck_s"] == 0).all()


def test_time_above_deck_and_no_force_above_the_deck():
    """R > D - T: each cycle the water stands above the deck for 2 arccos((D - T)/R)/w, and dm/dd = 0 there."""
    R = 8.0
    xs = np.array([0.9 * L])
    sections, contours, impact = synthetic_tables(xs, flared_profile())
    rm = harmonic_motion(xs, [R], OMEGA_E, dt=0.005)
    events, loads = tables(rm, sections, impact, contours, bottom_model="none")
    full = events[events["complete"] == 1]
    expected = 2 * math.acos((DEPTH - T) / R) / OMEGA_E
    np.testing.assert_allclose(full["time_above_deck_s"], expected, atol=0.002)
    d = T - rm["relative_motion_m"].to_numpy()
    # the table lists the loaded samples only: none of them has the water above the deck
    d_loaded = np.interp(loads["t_s"].to_numpy(), rm["t_s"].to_numpy(), d)
    assert len(loads) and not (d_loaded > DEPTH + 1e-6).any()
    assert (d > DEPTH + 1e-6).any()


def test_small_wave_gives_no_bottom_slam():
    """lambda/L 0.5, lambda/H 30 (H = 2.92 m): synthetic relative motions of twice the wave
    amplitude (an upper bound in short waves, where the heave and pitch responses are below
    the wave amplitude) never lift the keel out of the water: no bottom slam at any strip.
    (The S175 pipeline check of this case is in test_s175_small_wave_no_bottom_slam.)"""
    amplitude = 0.5 * L / 30 / 2
    xs = np.linspace(0.6 * L, L, 9)
    sections, contours, impact = synthetic_tables(xs, flared_profile())
    lam = 0.5 * L
    U = 0.25 * math.sqrt(G * L)
    k = 2 * math.pi / lam
    we = math.sqrt(G * k) + k * U
    rm = harmonic_motion(xs, np.full(len(xs), 2 * amplitude), we, phases=k * xs)
    events, loads = tables(rm, sections, impact, contours)
    assert (T - rm["relative_motion_m"]).min() > 0
    assert not (events["kind"] == "bottom").any()
    assert (loads["f_bottom_kn_m"] == 0).all()


def test_swell_up_factor_scales_the_immersion():
    d, dd = slamming.immersion_history([1.0, -2.0], [0.5, -1.0], 9.5, swell_up_factor=1.2)
    np.testing.assert_allclose(d, [9.5 - 1.2, 9.5 + 2.4])
    np.testing.assert_allclose(dd, [-0.6, 1.2])


# ------------------------------------------------------------------------------ bad input, stage
def test_bad_input_is_named():
    xs = np.array([0.9 * L])
    sections, contours, impact = synthetic_tables(xs, wedge_profile(15.0))
    rm = harmonic_motion(xs, [3.0], OMEGA_E)
    with pytest.raises(slamming.SlammingError, match="ochi_motter_k0"):
        tables(rm, sections, impact, contours, bottom_model="ochi_motter")
    with pytest.raises(slamming.SlammingError, match="forebody_from_x_over_l"):
        tables(rm, sections, impact, contours, forebody_from_x_over_l=0.95)
    with pytest.raises(slamming.SlammingError, match="bottom_model"):
        tables(rm, sections, impact, contours, bottom_model="kaplan")
    shifted = impact.assign(x_m=impact["x_m"] + 1.0)
    with pytest.raises(slamming.SlammingError, match="impact_added_mass.csv: strip 0 at x_m"):
        tables(rm, sections, shifted, contours)
    with pytest.raises(slamming.SlammingError, match="uniform time axis"):
        tables(rm[rm["t_s"] != rm["t_s"].iloc[5]], sections, impact, contours)


def synthetic_stage_inputs(root, case_id="synthetic"):
    """The stage's input tables under ``root``: the steep case's hull with one more strip aft of the
    forebody (0.55 L), and case.csv/response.csv whose amplitudes give its harmonic relative
    motions (A = 1 m, theta0 = 0: Q_r = R e^{i phi}, Q_v = i omega R e^{i phi})."""
    xs = np.concatenate([[0.55 * L], np.linspace(0.62 * L, 0.99 * L, 6)])
    amps = np.concatenate([[6.0], np.linspace(8.0, 13.0, 6)])
    phases = np.concatenate([[0.3], np.linspace(0, -0.6, 6)])
    sections, contours, impact = synthetic_tables(xs, flared_profile())
    rm = harmonic_motion(xs, amps, OMEGA_E, phases=phases)
    n_t = rm["t_s"].nunique()
    case = {"wavelength_m": L, "wave_height_m": 2.0, "wave_amplitude_m": 1.0, "wave_number_rad_m": 2 * math.pi / L,
            "omega_rad_s": OMEGA_E, "encounter_omega_rad_s": OMEGA_E, "encounter_period_s": 2 * math.pi / OMEGA_E,
            "phase_origin_rad": 0.0, "time_step_s": 0.01, "n_samples": float(n_t)}
    q_r = amps * np.exp(1j * phases)
    q_v = 1j * OMEGA_E * q_r
    response = pd.DataFrame({
        "quantity": ["relative_motion"] * len(xs) + ["relative_velocity"] * len(xs),
        "strip": np.tile(np.arange(len(xs)), 2), "x_m": np.tile(xs, 2),
        "real": np.concatenate([q_r.real, q_v.real]), "imag": np.concatenate([q_r.imag, q_v.imag]),
        "unit": ["m/m"] * len(xs) + ["m/s/m"] * len(xs),
    })
    paths = Paths(root)
    io.write_tables({
        "sections": (sections, paths.output("sections")), "contours": (contours, paths.output("contours")),
        "impact_added_mass": (impact, paths.output("impact_added_mass")),
        "case": ({"quantity": np.array(list(case), object), "value": np.array(list(case.values())),
                  "unit": np.array(["m", "m", "m", "rad/m", "rad/s", "rad/s", "s", "rad", "s", "-"], object)},
                 paths.output("case", case_id)),
        "response": (response, paths.output("response", case_id)),
    })
    return paths, rm, (sections, contours, impact)


@pytest.fixture(scope="module")
def synthetic_stage(tmp_path_factory):
    paths, rm, hull = synthetic_stage_inputs(tmp_path_factory.mktemp("slamming"))
    run_stage("slamming", {"slamming": DEFAULTS, "ship": {"length_m": L, "water_density_kg_m3": RHO}}, paths, {"synthetic": {}})
    return paths, rm, hull


def test_stage_writes_the_documented_tables(synthetic_stage):
    """run_stage: the forebody strips only, the tables of the direct histories (the amplitudes give
    the same motions to rounding), events numbered in time order, loads compressed."""
    paths, rm, (sections, contours, impact) = synthetic_stage
    ev = io.read_table(paths.output("slam_events", "synthetic"), "slam_events")
    ld = io.read_table(paths.output("slam_loads", "synthetic"), "slam_loads")
    assert paths.output("slam_loads", "synthetic").name.endswith(".csv.gz")
    events, loads = tables(rm, sections, impact, contours)
    # the loaded samples only, every one with a force; the same forces on the (time, strip) grid
    assert set(ld["strip"]) == set(range(1, 7)) and ld.n_rows < rm["t_s"].nunique() * 6
    assert ((ld["f_momentum_kn_m"] != 0) | (ld["f_bottom_kn_m"] != 0)).all()
    t = np.sort(rm["t_s"].unique())
    dt = t[1] - t[0]

    def grid(tab, column):
        g = np.zeros((t.size, 7))
        g[np.rint((np.asarray(tab["t_s"]) - t[0]) / dt).astype(int), np.asarray(tab["strip"])] = np.asarray(tab[column])
        return g

    for column in ("f_momentum_kn_m", "f_bottom_kn_m"):
        ref = grid(loads, column)
        np.testing.assert_allclose(grid(ld, column), ref, rtol=1e-9, atol=1e-9 * max(ref.max(), 1.0))
    assert ev.n_rows == len(events) and (ev["event"] == np.arange(ev.n_rows)).all()
    assert (ev["kind"] == events["kind"].to_numpy()).all() and (ev["strip"] == events["strip"].to_numpy()).all()
    np.testing.assert_allclose(ev["impulse_kn_s_m"], events["impulse_kn_s_m"], rtol=1e-8)
    assert (np.diff(ev["t_s"]) >= 0).all()


def test_stage_bad_input_is_named(tmp_path):
    paths, _, _ = synthetic_stage_inputs(tmp_path)
    params = {"slamming": {**DEFAULTS, "forebody_from_x_over_l": 0.995}, "ship": {"length_m": L, "water_density_kg_m3": RHO}}
    with pytest.raises(slamming.SlammingError, match="forebody_from_x_over_l.*response.csv"):
        run_stage("slamming", params, paths, {"synthetic": {}})
    with pytest.raises(slamming.SlammingError, match="ochi_motter_k0"):
        run_stage("slamming", {**params, "slamming": {**DEFAULTS, "bottom_model": "ochi_motter"}}, paths, {"synthetic": {}})
    assert not paths.output("slam_events", "synthetic").exists()


def test_plot_is_written(synthetic_stage):
    paths, _, _ = synthetic_stage
    run_stage("plot_slamming", {}, paths, {"synthetic": {}})
    assert (paths.root / "results/figures/slamming_synthetic.png").stat().st_size > 10_000


# ------------------------------------------------------------------------------ workflow
UPSTREAM = ("hull", "hydro", "transfer_functions", "linear")


@pytest.fixture(scope="module")
def s175_small_wave(tmp_path_factory):
    """The S175 at Fn 0.25 in lambda/L 0.5, lambda/H 30 through the hull, hydro, transfer_functions,
    linear and slamming stages (run_stage), in a temporary root."""
    missing = [s for s in UPSTREAM if importlib.util.find_spec(f"twostep.stages.{s}") is None]
    if missing:
        pytest.skip(f"stage modules not written yet: {missing}")
    from conftest import s175_config
    from twostep.config import cases
    from twostep.stages import stage_params

    cfg = s175_config(waves={"wavelength_over_length": [0.5], "wavelength_over_height": [30]})
    all_cases = cases(cfg)
    paths = Paths(tmp_path_factory.mktemp("s175"))
    for name in (*UPSTREAM, "slamming"):
        run_stage(name, stage_params(cfg, name), paths, all_cases)
    (case_id,) = all_cases
    return paths, case_id


def test_s175_small_wave_no_bottom_slam(s175_small_wave):
    """The keel of every strip from 0.5 L to the FP stays in the water (d = T - r > 0 throughout,
    r rebuilt from response.csv), so there is no bottom slam."""
    paths, case_id = s175_small_wave
    response = io.read_table(paths.output("response", case_id), "response")
    wave = case_values(io.read_table(paths.output("case", case_id), "case"))
    rm = response.where(response["quantity"] == "relative_motion")
    t = time_axis(int(wave["n_samples"]), wave["time_step_s"])
    r = harmonic_history(rm["real"] + 1j * rm["imag"], wave["wave_amplitude_m"], wave["encounter_omega_rad_s"],
                         wave["phase_origin_rad"], t)
    strips = Strips.from_columns(io.read_table(paths.output("sections"), "sections"))
    draught = strips.draught_m[strips.index(rm["strip"])]
    assert rm["x_m"].min() >= 0.5 * L - 5.0 and rm["x_m"].max() > 0.95 * L
    assert (draught[:, None] - r).min() > 0
    events = io.read_table(paths.output("slam_events", case_id), "slam_events")
    assert not (events["kind"] == "bottom").any()
    assert (io.read_table(paths.output("slam_loads", case_id), "slam_loads")["f_bottom_kn_m"] == 0).all()


def test_ships_frame_rate_is_the_derivative_of_the_relative_motion(tmp_path):
    """forebody_histories: dr/dt (Ochi's rate, i omega_e r in the amplitudes) is the time derivative
    of the rebuilt r to the accuracy of a central difference (an identity, independent of Dr/Dt)."""
    paths, _, _ = synthetic_stage_inputs(tmp_path)
    case = case_values(io.read_table(paths.output("case", "synthetic"), "case"))
    response = io.read_table(paths.output("response", "synthetic"), "response")
    t, _, _, r, _, r_dot = stage.forebody_histories(response, case, length_m=L, forebody_from_x_over_l=0.6)
    dt = t[1] - t[0]
    central = (r[:, 2:] - r[:, :-2]) / (2 * dt)
    scale = np.abs(r_dot).max()
    assert np.abs(central - r_dot[:, 1:-1]).max() < (OMEGA_E * dt) ** 2 * scale  # the O(dt^2) error of the difference


@pytest.mark.slow
def test_s175_peak_force_and_vbm_do_not_depend_on_the_impact_table_spacing(tmp_path):
    """Issue 16: from hydro.n_impact_draughts 80 (the default) to 160 (half the spacing), the peak slam
    force and the two-step VBM5 (double amplitude, hogging, sagging) of the S175 at lambda/L 1 and 2,
    H/lambda 1/20 change by less than 3 %. (Before the fix, the second-order end formula of the
    table's derivative and the flat-plate force near the keel moved them with the spacing.)"""
    import shutil

    from conftest import Pipeline, s175_config

    cases = ["wl1.00_h20", "wl2.00_h20"]
    out = {}
    for n in (80, 160):
        root = tmp_path / f"n{n}"
        p = Pipeline(root, s175_config(hydro={"n_impact_draughts": n}))
        if n == 80:
            p.all(cases)
        else:  # reuse everything upstream of the impact table
            shutil.copytree(tmp_path / "n80" / "results", root / "results")
            p.hydro()
            for name in ("slamming", "whipping", "validity", "superpose"):
                p.stage(name, cases)
        for c in cases:
            ev = io.read_table(p.path("slam_events", c), "slam_events")
            sm = io.read_table(p.path("summary", c), "summary")
            items = dict(zip(sm["item"], sm["two_step"]))
            out[n, c] = [ev["peak_force_kn_m"].max(), *(items[k] for k in ("VBM5", "VBM5_hogging", "VBM5_sagging"))]
    for c in cases:
        np.testing.assert_allclose(out[160, c], out[80, c], rtol=0.03, err_msg=c)


# ------------------------------------------------------------------------------ the definition, sample by sample
# strip_slamming computes the events of its definition without the fine grid of the whole record
# (closed-form sums over the steps whose fine samples share a regime). The reference below is that
# definition read literally: every fine sample interpolated, the regimes as runs of fine samples, each
# pulse closed at the interpolated crossings, its impulse by the trapezoidal rule over its samples.
def _ref_runs(mask):
    m = np.concatenate([[False], mask, [False]]).astype(np.int8)
    edges = np.flatnonzero(np.diff(m))
    return [(int(a), int(b) - 1) for a, b in zip(edges[::2], edges[1::2])]


def _ref_cross(t, y, i, level):
    y0, y1 = y[i - 1], y[i]
    w = (level - y0) / (y1 - y0) if y1 != y0 else 1.0
    return t[i - 1] + w * (t[i] - t[i - 1]), w


def _ref_boundary(t, d, v, i_out, i_in, levels):
    best = None
    for y, lev in [(v, 0.0)] + [(d, lv) for lv in levels]:
        y0, y1 = y[i_out] - lev, y[i_in] - lev
        if y0 == y1 or y0 * y1 > 0:
            continue
        w = y0 / (y0 - y1)
        best = w if best is None or w > best else best
    if best is None:
        return None
    return tuple(y[i_out] + best * (y[i_in] - y[i_out]) for y in (t, d, v))


def _ref_pulse(t, d, v, f, active, p, q, force, levels):
    head_t, head_f, tail_t, tail_f, v0 = [], [], [], [], float(v[p])
    if p > 0 and not active[p - 1] and (b := _ref_boundary(t, d, v, p - 1, p, levels)) is not None:
        head_t, head_f, v0 = [b[0]], [float(force(np.array(b[1]), np.array(b[2])))], float(b[2])
    if q < len(t) - 1 and not active[q + 1] and (b := _ref_boundary(t, d, v, q + 1, q, levels)) is not None:
        tail_t, tail_f = [b[0]], [float(force(np.array(b[1]), np.array(b[2])))]
    ts, fs = np.concatenate([head_t, t[p : q + 1], tail_t]), np.concatenate([head_f, f[p : q + 1], tail_f])
    return float(np.sum(np.diff(ts) * (fs[1:] + fs[:-1]) / 2.0)), float(fs.max()), float(ts[0]), float(ts[-1]), v0


def reference_strip_slamming(t_s, d_c, v_c, section, *, bottom_model, momentum_slamming, threshold_velocity_m_s, water_density_kg_m3,
                             ochi_motter_k0=None, threshold_rate_m_s=None, substeps=slamming.SUBSTEPS):
    """strip_slamming's definition on the whole fine grid, loop by loop (forces at the samples, event records)."""
    from functools import partial

    t = np.asarray(t_s, float)
    tf = np.linspace(t[0], t[-1], (len(t) - 1) * substeps + 1)
    d, v = np.interp(tf, t, d_c), np.interp(tf, t, v_c)
    s = v if threshold_rate_m_s is None else np.interp(tf, t, threshold_rate_m_s)
    bottom_force = partial(slamming._bottom_force, section, model=bottom_model, water_density_kg_m3=water_density_kg_m3,
                           ochi_motter_k0=ochi_motter_k0)
    momentum_force = partial(slamming._momentum_force, section)
    h_b, deck = section.bottom_height_m, section.deck_immersion_m
    levels = (0.0, h_b, deck)
    entering = v > 0.0
    in_bottom = entering & (d > 0.0) & (d < h_b)
    if bottom_model == "none" and not momentum_slamming:
        in_bottom[:] = False
    in_mom = entering & (d > 0.0) & (d >= h_b) & (d < deck) if momentum_slamming else np.zeros(d.shape, bool)
    f_bot, f_mom = np.zeros_like(d), np.zeros_like(d)
    f_bot[in_bottom] = bottom_force(d[in_bottom], v[in_bottom])
    f_mom[in_mom] = momentum_force(d[in_mom], v[in_mom])
    above = d > deck
    phases, events = _ref_runs(entering), []
    for k, (a, b) in enumerate(phases):
        if not (d[a : b + 1] > 0.0).any():
            continue
        cycle_end = phases[k + 1][0] if k + 1 < len(phases) else len(tf)
        deck_time = 0.0
        for p, q in _ref_runs(above[a:cycle_end]):
            p, q = a + p, a + q
            t0 = _ref_cross(tf, d, p, deck)[0] if p > 0 else tf[p]
            t1 = _ref_cross(tf, d, q + 1, deck)[0] if q + 1 < len(tf) else tf[q]
            deck_time += t1 - t0
        common = dict(strip=section.strip, x_m=section.x_m, deadrise_deg=math.degrees(section.deadrise_rad),
                      complete=int(a > 0 and b < len(tf) - 1), time_above_deck_s=float(deck_time))
        for p, q in _ref_runs(in_bottom[a : b + 1]):
            p, q = a + p, a + q
            imp, peak, t0, t1, v0 = _ref_pulse(tf, d, v, f_bot, in_bottom, p, q, bottom_force, levels)
            rate = None
            if p > 0 and d[p - 1] <= 0.0 < d[p]:
                w = _ref_cross(tf, d, p, 0.0)[1]
                rate = float(s[p - 1] + w * (s[p] - s[p - 1]))
            slam = rate is not None and rate > threshold_velocity_m_s
            events.append(dict(kind="bottom" if slam else "bottom_entry", t_s=t0, t_start_s=t0, t_end_s=t1, entry_velocity_m_s=v0,
                               threshold_rate_m_s=float("nan") if rate is None else rate, peak_force_n_m=peak, impulse_n_s_m=imp,
                               **common))
        runs = _ref_runs(in_mom[a : b + 1])
        if runs:
            pulses = [_ref_pulse(tf, d, v, f_mom, in_mom, a + p, a + q, momentum_force, levels) for p, q in runs]
            seg = f_mom[a : b + 1]
            events.append(dict(kind="momentum", t_s=float(tf[a + int(np.argmax(seg))]) if seg.max() > 0 else pulses[0][2],
                               t_start_s=pulses[0][2], t_end_s=pulses[-1][3], entry_velocity_m_s=pulses[0][4],
                               threshold_rate_m_s=float("nan"), peak_force_n_m=max(pk[1] for pk in pulses),
                               impulse_n_s_m=sum(pk[0] for pk in pulses), **common))
    return f_bot[::substeps], f_mom[::substeps], events


def irregular_immersion(draught, *, hours=0.02, dt=0.01, scale=1.0, seed=0, n=40):
    """A random multi-harmonic relative motion about ``draught`` (periods 5 to 16 s): d, Dd/Dt and a
    ship-frame rate that differs from it (as the substantial and local rates do)."""
    rng = np.random.default_rng(seed)
    t = np.arange(int(hours * 3600 / dt) + 1) * dt
    w = rng.uniform(2 * np.pi / 16, 2 * np.pi / 5, n)
    a = scale * rng.rayleigh(1.0, n) / math.sqrt(n) * 6.0
    ph = rng.uniform(0, 2 * np.pi, n)
    arg = np.outer(t, w) + ph
    r = np.cos(arg) @ a
    rate = -np.sin(arg) @ (a * w)
    return t, draught - r, -0.9 * rate + 0.05 * np.cos(arg) @ (a * w), -rate  # the last: dd/dt


def _tumblehome_section():
    """A section whose added mass decreases with the immersion over part of the table (negative
    slopes: no momentum force there) and whose table is not equally spaced."""
    sections, contours, impact = synthetic_tables(np.array([160.0]), flared_profile(), n_draughts=60, deck_m=DEPTH)
    d = np.concatenate([np.linspace(0.0, 6.0, 25), np.linspace(6.3, DEPTH, 20)])
    m = RHO * math.pi * (d / math.tan(math.radians(15.0))) ** 2 / 2 * (1 - 0.25 * np.exp(-(((d - 11.0) / 0.8) ** 2)))
    return slamming.StripSection.from_strip(
        Strips.from_columns(columns(sections)), 0, d, m, contours["z_m"], contours["half_breadth_m"],
        bottom_height_over_draught=0.1, min_deadrise_deg=5.0,
    )


def _assert_same_events(ref, got):
    assert len(ref) == len(got)
    for e_ref, e_got in zip(ref, got):
        assert set(e_ref) == set(e_got) == set(slamming.EVENT_KEYS)
        for key, x in e_ref.items():
            y = e_got[key]
            if isinstance(x, str) or isinstance(x, (int, np.integer)):
                assert x == y, (key, x, y)
            elif math.isnan(x):
                assert math.isnan(y), key
            else:
                assert y == pytest.approx(x, rel=1e-12, abs=1e-300), key


@pytest.mark.parametrize("model", ["von_karman", "wagner", "ochi_motter", "none"])
@pytest.mark.parametrize("momentum", [True, False])
def test_strip_slamming_is_its_definition_sample_by_sample(model, momentum):
    """The closed-form sums over whole steps give the definition's forces to the bit and its events to
    1e-12: irregular motions with keel emergence, slow and fast re-entries, deck submergence, on a
    flared section (equally spaced table) and a tumblehome one (unequal spacing, negative slopes)."""
    seen = []
    for section, scale, seed in ((one_section(flared_profile()), 1.0, 1), (one_section(flared_profile()), 1.6, 2),
                                 (_tumblehome_section(), 1.3, 3)):
        t, d, dd, rate = irregular_immersion(section.draught_m, scale=scale, seed=seed)
        assert d.min() < 0 and (scale < 1.5 or d.max() > section.deck_immersion_m)  # emergence; the deck under water
        kw = dict(bottom_model=model, momentum_slamming=momentum, threshold_velocity_m_s=3.85, water_density_kg_m3=RHO,
                  ochi_motter_k0=4.0, threshold_rate_m_s=rate)
        fb_ref, fm_ref, ev_ref = reference_strip_slamming(t, d, dd, section, **kw)
        fb, fm, ev = slamming.strip_slamming(t, d, dd, section, **kw)
        assert np.array_equal(fb, fb_ref) and np.array_equal(fm, fm_ref)
        _assert_same_events(ev_ref, ev)
        seen += ev_ref
    kinds = {e["kind"] for e in seen}
    if model != "none" or momentum:  # every kind of event and the time above the deck are exercised
        assert kinds == ({"bottom", "bottom_entry", "momentum"} if momentum else {"bottom", "bottom_entry"})
        assert any(e["time_above_deck_s"] > 0 for e in seen)
    cols = slamming.strip_slamming(t, d, dd, section, as_columns=True, **kw)[2]
    assert list(cols) == list(slamming.EVENT_KEYS) and all(len(c) == len(ev) for c in cols.values())


def test_strip_slamming_on_a_time_axis_that_linspace_rounds():
    """A time axis not of the form k dt (an offset start, a step that is not a binary fraction): the
    fine samples at the nodes are the fine grid's, not the samples, and the results still the definition's."""
    section = one_section(flared_profile())
    t, d, dd, rate = irregular_immersion(section.draught_m, hours=0.01, dt=0.0137, seed=5)
    t = t + 1234.567
    grid_nodes = np.linspace(t[0], t[-1], (len(t) - 1) * slamming.SUBSTEPS + 1)[:: slamming.SUBSTEPS]
    assert (grid_nodes != t).any()
    kw = dict(bottom_model="wagner", momentum_slamming=True, threshold_velocity_m_s=3.85, water_density_kg_m3=RHO)
    fb_ref, fm_ref, ev_ref = reference_strip_slamming(t, d, dd, section, **kw)
    fb, fm, ev = slamming.strip_slamming(t, d, dd, section, **kw)
    assert np.array_equal(fb, fb_ref) and np.array_equal(fm, fm_ref)
    _assert_same_events(ev_ref, ev)
