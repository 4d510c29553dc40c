"""Whipping: exact modal integration, periodic steady state, force summation, the two readings.

References: closed-form responses of the linear oscillator (ramp, free vibration, Duhamel's
integral evaluated by adaptive quadrature), statics of a beam under a uniform load, identities of
linear time-invariant systems (causality; a response with no memory of the previous period), and
the eigenproblem K phi = omega^2 M phi solved again with K scaled.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy import integrate

from twostep import superpose, whipping
from twostep.strip import loads_at_cuts


def test_ramp_load_is_integrated_exactly():
    """Undamped oscillator under F = a t from rest: q = (a/K)(t - sin(w t)/w)."""
    w, m, a = 2 * np.pi * 0.7, 3.0e7, 1.0e6
    t = np.arange(0, 20, 0.05)
    q, qd, qdd = whipping.modal_response(t, a * t, omega_rad_s=w, zeta=0.0, mass_kg=m)
    k = m * w**2
    assert np.allclose(q, a / k * (t - np.sin(w * t) / w), rtol=0, atol=1e-10 * a / k * t[-1])
    assert np.allclose(qd, a / k * (1 - np.cos(w * t)), rtol=0, atol=1e-9 * a / k)
    assert np.allclose(qdd, a / k * w * np.sin(w * t), rtol=0, atol=1e-9 * a / k * w)


def test_undamped_free_vibration_conserves_energy():
    w, m = 2 * np.pi * 1.3, 5.0e6
    t = np.arange(0, 60, 0.01)
    q, qd, _ = whipping.modal_response(t, np.zeros_like(t), omega_rad_s=w, zeta=0.0, mass_kg=m, initial_state=[0.1, 0.0])
    energy = 0.5 * m * qd**2 + 0.5 * m * w**2 * q**2
    assert np.ptp(energy) / energy[0] < 1e-9


def test_damped_free_vibration_decays_by_the_log_decrement():
    delta = 0.051
    zeta = delta / np.sqrt(4 * np.pi**2 + delta**2)
    w, m = 2 * np.pi * 0.8, 1.0e7
    t = np.arange(0, 40, 0.001)
    q, _, _ = whipping.modal_response(t, np.zeros_like(t), omega_rad_s=w, zeta=zeta, mass_kg=m, initial_state=[1.0, 0.0])
    peaks = q[1:-1][(q[1:-1] > q[:-2]) & (q[1:-1] > q[2:])]
    assert np.log(peaks[:-1] / peaks[1:]) == pytest.approx(np.full(len(peaks) - 1, delta), rel=1e-3)


def test_short_pulse_gives_the_duhamel_response():
    """A triangular pulse: the response against Duhamel's integral evaluated by quadrature."""
    w, zeta, m = 2 * np.pi * 0.75, 0.008117, 2.0e7
    wd = w * np.sqrt(1 - zeta**2)
    dt, t_pulse, f0 = 0.01, 0.06, 5.0e6
    t = np.arange(0, 10, dt)
    f = np.interp(t, [0, 0.02, t_pulse / 2 + 0.02, t_pulse + 0.02], [0, 0, f0, 0], right=0.0)
    q, _, _ = whipping.modal_response(t, f, omega_rad_s=w, zeta=zeta, mass_kg=m)

    def duhamel(tt):
        g = lambda s: np.interp(s, t, f) * np.exp(-zeta * w * (tt - s)) * np.sin(wd * (tt - s)) / (m * wd)
        return integrate.quad(g, 0, min(tt, t_pulse + 0.02), points=[0.02, 0.05], limit=200)[0]

    for tt in (0.5, 1.3, 4.0, 9.5):
        i = int(round(tt / dt))
        assert q[i] == pytest.approx(duhamel(t[i]), rel=1e-6)


def test_periodic_steady_state_repeats_and_is_what_a_long_run_reaches():
    w, zeta, m, period = 2 * np.pi * 0.7, 0.008117, 1.0e7, 6.5
    dt = 0.01
    t = np.arange(0, 40 * period, dt)
    phase = np.mod(t, period)
    f = np.where(phase < 0.3, 1e6 * np.sin(np.pi * phase / 0.3), 0.0)
    y0 = whipping.periodic_initial_state(t[: int(10 * period / dt)], f[: int(10 * period / dt)], period, omega_rad_s=w, zeta=zeta, mass_kg=m)
    q, _, _ = whipping.modal_response(t, f, omega_rad_s=w, zeta=zeta, mass_kg=m, initial_state=y0)
    n = int(round(period / dt))
    steady = np.abs(q).max()
    # after one period it repeats (to the sampling of the period on the time grid)
    assert np.abs(q[n : 2 * n] - q[: n]).max() < 2e-3 * steady
    # a run from rest approaches it: after 40 periods the difference is exp(-zeta w 40 T) smaller
    q_rest, _, _ = whipping.modal_response(t, f, omega_rad_s=w, zeta=zeta, mass_kg=m)
    late = slice(len(t) - n, len(t))
    decay = np.exp(-zeta * w * t[-n])
    assert np.abs(q_rest[late] - q[late]).max() < 1.5 * decay * np.abs(y0[0]) + 2e-3 * steady


def test_loads_at_cuts_of_a_uniform_load():
    L, n, qv = 100.0, 50, 2.0e5
    edges = np.linspace(0, L, n + 1)
    cuts = np.array([0.0, 13.3, 50.0, 81.7, 100.0])
    shear, moment = loads_at_cuts(edges[:-1], edges[1:], np.full((1, n), qv), cuts)
    assert shear[0] == pytest.approx(qv * (L - cuts), abs=1e-6)
    assert moment[0] == pytest.approx(-qv * (L - cuts) ** 2 / 2, abs=1e-3)


def test_no_load_gives_no_whipping():
    t = np.arange(0, 30, 0.01)
    x = np.linspace(1, 99, 10)
    shapes = np.vstack([np.ones(10), (x - 50) / 50, np.cos(np.pi * x / 100)])
    out = whipping.whipping_response(
        t, np.zeros((len(t), 10)), x_m=x, width_m=np.full(10, 9.8), wet_mass_kg_m=np.full(10, 1e5),
        shapes=shapes, omega_rad_s=np.array([0, 0, 4.0]), zeta=np.array([0, 0, 0.01]),
        generalised_mass_kg=np.array([1e8, 3e7, 5e7]), x_cuts_m=np.array([20.0, 50.0]), initial_state="periodic", period_s=6.5,
    )
    assert np.all(out["moment_nm"] == 0) and np.all(out["q"] == 0)


def test_force_summation_of_inertia_loads_gives_the_modal_bending_moment():
    """Free vibration of an elastic mode: the inertia load m w^2 phi summed forward of a cut is the
    bending moment of the mode that the beam model computes from its element forces."""
    from twostep import beam

    n, L = 80, 175.0
    edges = np.linspace(0, L, n + 1)
    x, wd = 0.5 * (edges[1:] + edges[:-1]), np.diff(edges)
    m = 1.5e5 * (1 - 0.6 * ((x - L / 2) / (L / 2)) ** 2)  # fuller amidships
    ei = 1.2e13 * np.ones(n)
    modes = beam.free_free_modes(edges, m, ei, theory="euler_bernoulli", n_elements=80, n_elastic_modes=2)
    cuts = np.array([0.2, 0.5, 0.75]) * L
    for r in (2, 3):
        phi = whipping.interpolate_shapes(modes.node_x_m, modes.deflection_m[r], x)[0]
        load = (m * modes.omega_rad_s[r] ** 2 * phi)[None, :]
        _, moment = loads_at_cuts(x - wd / 2, x + wd / 2, load, cuts)
        expected = np.interp(cuts, modes.node_x_m, modes.bending_moment_nm[r])
        peak = np.abs(modes.bending_moment_nm[r]).max()
        assert np.abs(moment[0] - expected).max() < 0.01 * peak


def test_matrix_exponential_of_an_oscillator_is_the_closed_form():
    """exp(A t) of q'' + 2 zeta w q' + w^2 q = 0 in state form against the closed-form transition
    matrix, over one time step and over the ten encounter periods of the periodic state; and the
    rigid mode's exp([[0, t], [0, 0]]) = [[1, t], [0, 1]]."""
    w, z = 6.0, 0.05
    a = np.array([[0.0, 1.0], [-(w**2), -2 * z * w]])
    wd = w * np.sqrt(1 - z**2)
    for t in (0.01, 0.37, 65.1):
        e, c, s = np.exp(-z * w * t), np.cos(wd * t), np.sin(wd * t)
        exact = e * np.array([[c + z * w / wd * s, s / wd], [-(w**2) / wd * s, c - z * w / wd * s]])
        assert np.allclose(whipping.expm(a * t), exact, rtol=1e-12, atol=1e-14 * np.abs(exact).max())
    assert np.allclose(whipping.expm(np.array([[0.0, 0.3], [0.0, 0.0]])), [[1.0, 0.3], [0.0, 1.0]], rtol=1e-15, atol=1e-15)


def test_damping_ratio_of_the_study_log_decrement():
    """zeta = delta / sqrt(4 pi^2 + delta^2): 0.008117 for the study's 0.051, and a free decay with it
    loses exactly the log decrement per cycle (checked in the decay test above)."""
    assert whipping.damping_ratio(0.051) == pytest.approx(0.0081166, rel=1e-4)
    assert whipping.damping_ratio(0.0) == 0.0


def test_block_recursion_is_the_step_by_step_recursion():
    """linear_recursion (blocks of steps, one matrix product each) against the plain loop
    y_{k+1} = Phi y_k + u_k, for damped elastic and rigid modes, record lengths that are and are
    not multiples of the block, and a non-zero initial state."""
    rng = np.random.default_rng(3)
    w, z = np.array([0.0, 0.0, 6.0, 40.0]), np.array([0.0, 0.0, 0.008, 0.05])
    mats = [whipping.first_order_hold(*whipping._state_space(w[r], z[r], 1e7), 0.01) for r in range(4)]
    phi = np.array([p for p, _, _ in mats])
    for n in (1, 31, 32, 1000):
        u = rng.normal(size=(4, n, 2))
        y0 = rng.normal(size=(4, 2))
        ref = np.empty((4, n + 1, 2))
        ref[:, 0] = y0
        for k in range(n):
            ref[:, k + 1] = np.einsum("mij,mj->mi", phi, ref[:, k]) + u[:, k]
        for block in (1, 16, 32):
            got = whipping.linear_recursion(phi, u, y0, block=block)
            assert np.abs(got - ref).max() <= 1e-12 * np.abs(ref).max()
            rows = np.unique(rng.integers(0, n + 1, size=min(n + 1, 7)))
            some = whipping.linear_recursion(phi, u, y0, block=block, rows=rows)
            assert np.abs(some - ref[:, rows]).max() <= 1e-12 * np.abs(ref).max()


# --------------------------------------------------------------------------- the two readings
def _beam_model(zeta_elastic: float):
    """A free-free beam of 20 strips (its own FE modes: heave, pitch, 2- and 3-node) for the readings."""
    from twostep import beam

    n, length = 20, 100.0
    edges = np.linspace(0.0, length, n + 1)
    x, width = 0.5 * (edges[1:] + edges[:-1]), np.diff(edges)
    mass = np.full(n, 2.0e5)
    modes = beam.free_free_modes(edges, mass, np.full(n, 5.0e12), theory="euler_bernoulli", n_elements=40, n_elastic_modes=2)
    shapes, gen = whipping.strip_consistent_modes(whipping.interpolate_shapes(modes.node_x_m, modes.deflection_m, x), mass * width,
                                                  n_rigid=2)
    zeta = np.where(modes.omega_rad_s > 0, zeta_elastic, 0.0)
    return dict(x_m=x, width_m=width, wet_mass_kg_m=mass, shapes=shapes, omega_rad_s=modes.omega_rad_s, zeta=zeta,
                generalised_mass_kg=gen)


def _periodic_slams(n_periods=8, steps=650, dt=0.01, first=130):
    """A bow slam load repeating every ``steps`` samples exactly (period steps * dt), the first at ``first``."""
    t = np.arange(n_periods * steps) * dt
    load = np.zeros((t.size, 20))
    pulse = np.sin(np.pi * np.arange(1, 12) / 12.0)  # 11 samples, zero at both ends of the pulse
    for k in range(n_periods):
        i = first + k * steps
        if i + pulse.size <= t.size:
            load[i : i + pulse.size, 17:] = 4.0e5 * pulse[:, None] * np.array([0.5, 1.0, 0.7])
    return t, load, steps * dt


def test_first_slam_window_starts_at_the_first_load_and_lasts_one_period():
    t = np.arange(1000) * 0.01
    loaded = np.zeros(1000, bool)
    loaded[[137, 140, 800]] = True
    w = superpose.first_slam_window(t, loaded, 2.5)
    assert np.flatnonzero(w)[0] == 137 and w.sum() == 250  # 1.37 s <= t < 3.87 s
    none = superpose.first_slam_window(t, np.zeros(1000, bool), 2.5)
    assert np.array_equal(none, superpose.last_period(t, 2.5))  # no slam: read as the two-step


def test_first_slam_is_the_response_to_the_first_slam_alone_and_the_periodic_state_without_memory():
    """first_slam (from rest, one period from the first load) is, by causality, the response to the
    first cycle's loads alone; with damping that leaves no ringing after one period it is also the
    periodic state's reading (two_step), to the ringing left, exp(-zeta w T). With the study's
    damping the periodic state carries the earlier slams' ringing and differs."""
    t, load, period = _periodic_slams()
    window = superpose.first_slam_window(t, load.any(axis=1), period)
    steady = superpose.last_period(t, period)
    alone = load.copy()
    alone[np.flatnonzero(window)[-1] + 1 :] = 0.0  # only the first cycle's slam
    linear = 3.0e6 * np.sin(2 * np.pi * t / period)  # a periodic wave moment [kN m]
    cut = np.array([50.0])
    readings = {}
    for zeta in (0.8, whipping.damping_ratio(0.051)):
        model = _beam_model(zeta)
        rest = whipping.whipping_response(t, load, **model, x_cuts_m=cut, initial_state="rest")["moment_nm"][:, 0] / 1e3
        first = whipping.whipping_response(t, alone, **model, x_cuts_m=cut, initial_state="rest")["moment_nm"][:, 0] / 1e3
        periodic = whipping.whipping_response(t, load, **model, x_cuts_m=cut, period_s=period)["moment_nm"][:, 0] / 1e3
        assert np.abs(rest[window] - first[window]).max() <= 1e-12 * np.abs(first).max()
        readings[zeta] = (superpose.moment_items(linear, rest, window), superpose.moment_items(linear, periodic, steady),
                          np.ptp(rest[window]), np.ptp(periodic[steady]))
    w_min = _beam_model(0.8)["omega_rad_s"][2]
    ringing = np.exp(-0.8 * w_min * period)
    assert ringing < 1e-12
    first_slam, two_step, _, _ = readings[0.8]
    assert first_slam == pytest.approx(two_step, rel=1e-9)
    _, _, whip_first, whip_periodic = readings[whipping.damping_ratio(0.051)]
    assert abs(whip_periodic / whip_first - 1) > 0.05


def test_summary_of_a_case_without_slams_is_the_linear_response_in_every_column():
    t = np.arange(2000) * 0.01
    period = 6.5
    lin = {c: np.sin(2 * np.pi * t / period + k) * (k + 1) for k, c in enumerate(
        ["acceleration_fp_m_s2", "acceleration_ap_m_s2", "vbm_ss2_knm", "vbm_ss5_knm", "vbm_ss75_knm"])}
    zero = {c: np.zeros_like(t) for c in lin}
    window = superpose.first_slam_window(t, np.zeros(t.size, bool), period)
    items = {"PITCH": 1.0, "RwFP": 2.0, "RwAP": 3.0, "VaFP": 2.0, "VaAP": 4.0, "VBM7.5": 10.0, "VBM5": 8.0, "VBM2": 6.0}
    rows = superpose.summary_rows(items, lin, {"two_step": (zero, superpose.last_period(t, period)), "first_slam": (zero, window)})
    for item, linear, two_step, first_slam, _ in rows:
        assert two_step == first_slam
        if not item.endswith(("hogging", "sagging")) and item not in ("PITCH", "RwFP", "RwAP"):
            assert two_step == pytest.approx(superpose.double_amplitude(lin[{"VaFP": "acceleration_fp_m_s2",
                "VaAP": "acceleration_ap_m_s2", "VBM7.5": "vbm_ss75_knm", "VBM5": "vbm_ss5_knm", "VBM2": "vbm_ss2_knm"}[item]]
                [superpose.last_period(t, period)]), rel=1e-15)


def test_scaled_stiffness_is_the_response_of_the_beam_with_its_stiffness_scaled():
    """The scan's premise, checked against the eigenproblem solved again: a Timoshenko beam with EI and
    kappa G A times s has the same mode shapes and generalised masses and every frequency times
    sqrt(s), so scaled_stiffness_moments at s is whipping_response with the modes of that beam."""
    from twostep import beam

    n, length = 30, 150.0
    edges = np.linspace(0.0, length, n + 1)
    x, width = 0.5 * (edges[1:] + edges[:-1]), np.diff(edges)
    mass = 1.5e5 * (1 - 0.5 * ((x - 75.0) / 75.0) ** 2)
    ei, kga = 8.0e12 * (1 - 0.4 * ((x - 75.0) / 75.0) ** 2), np.full(n, 3.0e10)
    t, load, period = _periodic_slams(n_periods=4, steps=700)
    load = np.concatenate([np.zeros((t.size, 10)), load], axis=1)[:, :n]
    cut = np.array([75.0])

    def model(s):
        modes = beam.free_free_modes(edges, mass, s * ei, s * kga, rotary_kg_m=mass * 2.0, n_elements=60, n_elastic_modes=3)
        phi, gen = whipping.strip_consistent_modes(whipping.interpolate_shapes(modes.node_x_m, modes.deflection_m, x),
                                                   mass * width, n_rigid=2)
        return modes, dict(x_m=x, width_m=width, wet_mass_kg_m=mass, shapes=phi, omega_rad_s=modes.omega_rad_s,
                           zeta=np.where(modes.omega_rad_s > 0, 0.008, 0.0), generalised_mass_kg=gen)

    base_modes, base = model(1.0)
    factors = np.array([0.7, 1.0, 1.3])
    scanned = whipping.scaled_stiffness_moments(t, load, factors, **base, x_cuts_m=cut, period_s=period)
    for k, s in enumerate(factors):
        modes, m = model(s)
        assert modes.omega_rad_s[2:] == pytest.approx(np.sqrt(s) * base_modes.omega_rad_s[2:], rel=1e-10)
        assert np.abs(m["shapes"] - base["shapes"]).max() < 1e-9
        direct = whipping.whipping_response(t, load, **m, x_cuts_m=cut, period_s=period)["moment_nm"]
        assert np.abs(scanned[k] - direct).max() <= 1e-7 * np.abs(direct).max()
    same = whipping.whipping_response(t, load, **base, x_cuts_m=cut, period_s=period)["moment_nm"]
    assert np.abs(scanned[1] - same).max() <= 1e-12 * np.abs(same).max()  # factor 1: the whipping itself


# --------------------------------------------------------------------------- long records: recursive filters
def _piecewise_linear_forces(rng, n, n_modes, *, scale=1.0e6):
    """Slam-like generalised forces: sparse half-sine pulses and a slow component."""
    f = np.zeros((n, n_modes))
    for k in rng.integers(0, n - 40, 60):
        f[k : k + 25] += scale * rng.uniform(0.2, 1.0, n_modes) * np.sin(np.linspace(0, np.pi, 25))[:, None]
    return f + 0.1 * scale * np.sin(np.arange(n)[:, None] * rng.uniform(0.001, 0.01, n_modes))


def test_filtered_recursion_is_the_block_recursion():
    """modal_histories by scipy.signal.lfilter (complex first-order sections) against the block recursion
    of the same first-order hold: rigid, undamped, lightly and heavily damped elastic modes from 0.5 to
    40 Hz, from rest and from a given state, every output within 1e-10 of its largest; the accelerations
    alone (coordinates=False, no rigid coordinate computed) are those of the full call to the bit."""
    rng = np.random.default_rng(11)
    w = 2 * np.pi * np.array([0.0, 0.0, 0.5, 0.7, 2.3, 12.0, 40.0, 1.1])
    z = np.array([0.0, 0.0, 0.008117, 0.008117, 0.05, 0.3, 0.02, 0.0])
    m = rng.uniform(1e7, 1e9, w.size)
    t = np.arange(20000) * 0.01
    f = _piecewise_linear_forces(rng, t.size, w.size)
    y0 = rng.normal(size=(w.size, 2)) * np.array([1e-2, 1e-1])
    for state in (None, y0):
        ref = whipping.modal_responses(t, f, omega_rad_s=w, zeta=z, mass_kg=m, initial_state=state)
        q, qd = whipping.filtered_states(t, f, omega_rad_s=w, zeta=z, mass_kg=m, initial_state=state)
        qdd = f / m - 2 * z * w * qd - w**2 * q
        for got, exp in zip((q, qd, qdd), ref):
            assert np.all(np.abs(got - exp).max(axis=0) <= 1e-10 * np.abs(exp).max(axis=0))
    full = whipping.modal_histories(t, f, omega_rad_s=w, zeta=z, mass_kg=m, initial_state="rest", method="lfilter")
    blocks = whipping.modal_histories(t, f, omega_rad_s=w, zeta=z, mass_kg=m, initial_state="rest", method="blocks")
    only = whipping.modal_histories(t, f, omega_rad_s=w, zeta=z, mass_kg=m, initial_state="rest", method="lfilter",
                                    coordinates=False)
    assert only[0] is None and only[1] is None and np.array_equal(only[2], full[2])
    assert np.all(np.abs(full[2] - blocks[2]).max(axis=0) <= 1e-10 * np.abs(blocks[2]).max(axis=0))
    assert np.array_equal(full[2][:, :2], f[:, :2] / m[:2])  # a rigid mode's acceleration is Q/M


def test_filtered_step_response_of_a_damped_oscillator_is_the_closed_form(monkeypatch):
    """A force stepped to F0 at t = 0 on a damped mode from rest, integrated by the method 'auto'
    picks for a record of LFILTER_MIN_SAMPLES samples or more (set low here to keep the test short):
    q = F0/K [1 - e^(-zeta w t) (cos wd t + zeta w/wd sin wd t)] and
    q_dot = F0/K (w^2/wd) e^(-zeta w t) sin wd t, within 1e-10 of F0/K."""
    w, zeta, m, f0 = 2 * np.pi * 0.7, 0.008117, 3.0e8, 2.0e7
    t = np.arange(60000) * 0.01
    k, wd = m * w**2, w * np.sqrt(1 - zeta**2)
    decay = np.exp(-zeta * w * t)
    kw = dict(omega_rad_s=[w], zeta=[zeta], mass_kg=[m], initial_state="rest")
    force = np.full((t.size, 1), f0)
    monkeypatch.setattr(whipping, "LFILTER_MIN_SAMPLES", t.size)
    q, qd, _ = whipping.modal_histories(t, force, **kw)
    assert np.abs(q[:, 0] - f0 / k * (1 - decay * (np.cos(wd * t) + zeta * w / wd * np.sin(wd * t)))).max() < 1e-10 * f0 / k
    assert np.abs(qd[:, 0] - f0 / k * w**2 / wd * decay * np.sin(wd * t)).max() < 1e-10 * f0 / k * w
    assert np.array_equal(q, whipping.modal_histories(t, force, method="lfilter", **kw)[0])  # 'auto' filtered
    monkeypatch.setattr(whipping, "LFILTER_MIN_SAMPLES", t.size + 1)
    assert np.array_equal(whipping.modal_histories(t, force, **kw)[0], whipping.modal_histories(t, force, method="blocks", **kw)[0])


def test_second_order_filter_of_the_notes_is_the_recursion():
    """The real second-order form stated in modal_filters' notes, a = (1, -tr Phi, det Phi) and
    b = (g1, Phi g1 + g0 + a1 g1, Phi g0 + a1 g0), with lfilter's initial conditions set from the
    state at t0, reproduces the state recursion (to its rounding, larger than the first-order form's)."""
    from scipy.signal import lfilter

    rng = np.random.default_rng(5)
    w, zeta, m, dt = 2 * np.pi * 1.3, 0.02, 1e8, 0.01
    t = np.arange(5000) * dt
    f = _piecewise_linear_forces(rng, t.size, 1)[:, 0]
    y0 = np.array([0.01, -0.05])
    phi, g0, g1 = whipping.first_order_hold(*whipping._state_space(w, zeta, m), dt)
    a = np.array([1.0, -np.trace(phi), np.linalg.det(phi)])
    b = np.stack([g1, phi @ g1 + g0 + a[1] * g1, phi @ g0 + a[1] * g0], axis=1)  # rows: q, q_dot
    ref = whipping.modal_response(t, f, omega_rad_s=w, zeta=zeta, mass_kg=m, initial_state=y0)
    y1 = phi @ y0 + g0 * f[0] + g1 * f[1]
    for i in range(2):
        zi = [y0[i] - b[i, 0] * f[0], y1[i] - b[i, 0] * f[1] - b[i, 1] * f[0] + a[1] * y0[i]]
        got = lfilter(b[i], a, f, zi=zi)[0]
        assert np.abs(got - ref[i]).max() <= 1e-9 * np.abs(ref[i]).max()


def test_periodic_state_by_filter_is_the_block_one():
    t, load, period = _periodic_slams()
    model = _beam_model(whipping.damping_ratio(0.051))
    forces = whipping.modal_forces(load, model["shapes"], model["width_m"])
    kw = dict(omega_rad_s=model["omega_rad_s"], zeta=model["zeta"], mass_kg=model["generalised_mass_kg"], initial_state="periodic",
              period_s=period)
    filt = whipping.modal_histories(t, forces, method="lfilter", **kw)
    blocks = whipping.modal_histories(t, forces, method="blocks", **kw)
    for got, exp in zip(filt, blocks):
        assert np.all(np.abs(got - exp).max(axis=0) <= 1e-10 * np.abs(exp).max(axis=0))


@pytest.mark.parametrize("initial_state", ["rest", "periodic"])
def test_whipping_moments_is_whipping_response(initial_state):
    """The lean chain for long records (loads at the forebody strips only, the moments at a few cuts, the
    accelerations at a few points) gives whipping_response's moment, shear and accelerations, by the
    block recursion and by the filters, within 1e-10 of their largest."""
    t, load, period = _periodic_slams()
    model = _beam_model(whipping.damping_ratio(0.051))
    fb = np.array([16, 17, 18, 19])  # strip 16 carries no load: a zero row
    cuts = np.array([20.0, 50.0, 75.0])
    keep = np.array([True, True, True, False])  # the moment's modes; the accelerations' are all four
    points = model["shapes"][:, [0, -1]]
    ref = whipping.whipping_response(t, load, **model, x_cuts_m=cuts, initial_state=initial_state, period_s=period,
                                     inertia_modes=keep)
    ref_acc = ref["q_ddot"] @ points
    for method in ("blocks", "lfilter"):
        got = whipping.whipping_moments(t, load[:, fb].T, fb, **model, x_cuts_m=cuts, inertia_modes=keep, point_shapes=points,
                                        initial_state=initial_state, period_s=period, method=method)
        for key, exp in (("moment_nm", ref["moment_nm"]), ("shear_n", ref["shear_n"]), ("acceleration_m_s2", ref_acc),
                         ("q_ddot", ref["q_ddot"])):
            assert got[key].shape == exp.shape
            assert np.abs(got[key] - exp).max() <= 1e-10 * np.abs(exp).max(), (method, key)
    assert np.abs(ref["moment_nm"]).max() > 0


def test_whipping_moments_bad_input_is_named():
    t, load, period = _periodic_slams(n_periods=2)
    model = _beam_model(0.01)
    cuts = np.array([50.0])
    fb = np.array([17, 18, 19])
    with pytest.raises(ValueError, match=r"forebody_load_n_m: shape \(1300, 3\); expected \(n_fb, nt\) = \(3, 1300\)"):
        whipping.whipping_moments(t, load[:, fb], fb, **model, x_cuts_m=cuts)
    with pytest.raises(ValueError, match=r"forebody_strips: \[17, 18, 20\]; expected distinct positions from 0 to 19"):
        whipping.whipping_moments(t, load[:, fb].T, np.array([17, 18, 20]), **model, x_cuts_m=cuts)
    with pytest.raises(ValueError, match="point_shapes: shape"):
        whipping.whipping_moments(t, load[:, fb].T, fb, **model, x_cuts_m=cuts, point_shapes=np.zeros((3, 2)))
    with pytest.raises(ValueError, match="method = 'fast'"):
        whipping.whipping_moments(t, load[:, fb].T, fb, **model, x_cuts_m=cuts, method="fast")
    with pytest.raises(ValueError, match="modal_filters: .* expected omega > 0 and 0 <= zeta < 1"):
        whipping.modal_filters([4.0], [1.2], [1e7], 0.01)
