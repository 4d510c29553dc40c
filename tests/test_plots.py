"""The figure jobs (twostep.plots): every job through the stage layer on small synthetic tables,
the steady-cycle selection, the PNG writer, and the figures that are reused from case to case."""

from __future__ import annotations

import math

import numpy as np
import pytest
from PIL import Image

from twostep import io
from twostep.plots import last_periods
from twostep.stages import PLOTS, Paths, case_scalars, figure_paths, run_stage

L = 175.0
PERIOD = 6.0  # encounter period of the synthetic cases [s]
DT = 0.05
N_PERIODS = 4
CASES = {
    "c30": {"wavelength_over_length": 1.0, "wavelength_over_height": 30.0, "wavelength_m": L, "height_m": L / 30},
    "c20": {"wavelength_over_length": 1.0, "wavelength_over_height": 20.0, "wavelength_m": L, "height_m": L / 20},
}
PARAMS = {
    "plot_hydro": {"ship": {"length_m": L, "water_density_kg_m3": 1025.0, "name": "S175", "offsets_csv": None}},
    # the study's ship at its speed: the study's points are drawn
    "plot_linear": {"ship": {"name": "S175", "offsets_csv": None, "length_m": L, "breadth_m": 25.4, "draught_m": 9.5,
                             "kg_m": 9.55, "pitch_gyradius_over_length": 0.24, "water_density_kg_m3": 1025.0},
                    "speed": {"froude_number": 0.25}, "hull": {"mass_csv": None}},
    "plot_modes": {},
    "plot_slamming": {},
    "plot_cases": {},
    "plot_benchmark": {"ship": {"length_m": L, "name": "S175", "offsets_csv": None}},
    "plot_stiffness_scan": {},
    "plot_ensemble": {"ship": {"length_m": L, "name": "S175", "offsets_csv": None}},
}
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def table(key: str, n: int, **given) -> dict:
    """Table ``key`` of ``n`` rows: the ``given`` columns, every other documented column 0."""
    cols = {c: np.asarray(given.pop(c)) if c in given else np.zeros(n) for c in io.columns(key)}
    assert not given, f"not columns of {key}: {list(given)}"
    return cols


def text(*values) -> np.ndarray:
    return np.array(values, dtype=object)


def hull_tables(paths: Paths) -> dict:
    """Sections, sectional coefficients, impact added mass, transfer functions and modes of a 10-strip hull."""
    strips = np.arange(10)
    x = (strips + 0.5) * L / 10
    omega = np.linspace(0.2, 3.0, 15)
    draught = np.linspace(0.0, 15.0, 12)
    wl = np.linspace(0.5, 2.0, 9)
    tf_q = [("heave", L / 2), ("pitch", L / 2), ("relative_motion", 0.0), ("relative_motion", L),
            ("bending_moment", L / 2)]
    tf_rows = [(w, q, xq) for q, xq in tf_q for w in wl]
    xs = np.linspace(0.0, L, 11)
    modes = np.arange(5)
    return {
        "sections": (table("sections", 10, strip=strips, x_m=x, breadth_m=np.full(10, 20.0),
                           draught_m=np.full(10, 9.5), area_m2=np.full(10, 150.0)), paths.output("sections")),
        "sectional_coefficients": (table("sectional_coefficients", 150, strip=np.repeat(strips, 15),
                                         x_m=np.repeat(x, 15), omega_rad_s=np.tile(omega, 10),
                                         a33_kg_m=np.tile(2e5 / omega, 10),
                                         b33_kg_m_s=np.tile(1e5 * omega * np.exp(-omega), 10)),
                                   paths.output("sectional_coefficients")),
        "impact_added_mass": (table("impact_added_mass", 120, strip=np.repeat(strips, 12), x_m=np.repeat(x, 12),
                                    draught_m=np.tile(draught, 10), m_inf_kg_m=np.tile(300 * draught**2, 10),
                                    dm_inf_dd_kg_m2=np.tile(600 * draught, 10)), paths.output("impact_added_mass")),
        "transfer_functions": (table("transfer_functions", len(tf_rows),
                                     wavelength_over_length=np.array([r[0] for r in tf_rows]),
                                     wavelength_m=np.array([r[0] * L for r in tf_rows]),
                                     quantity=text(*[r[1] for r in tf_rows]), x_m=np.array([r[2] for r in tf_rows]),
                                     amplitude=np.array([1.0 + np.sin(r[0]) for r in tf_rows]),
                                     unit=text(*["m/m"] * len(tf_rows))), paths.output("transfer_functions")),
        "mode_frequencies": (table("mode_frequencies", 5, mode=modes,
                                   name=text("heave", "pitch", "2-node", "3-node", "4-node"),
                                   dry_hz=np.array([0, 0, 1.2, 2.8, 4.5]), wet_hz=np.array([0, 0, 0.9, 2.1, 3.4])),
                             paths.output("mode_frequencies")),
        "mode_shapes": (table("mode_shapes", 55, x_m=np.tile(xs, 5), mode=np.repeat(modes, 11),
                              deflection_m=np.concatenate([np.cos(m * np.pi * xs / L) for m in modes]),
                              bending_moment_nm=np.concatenate([1e9 * np.sin(np.pi * xs / L) * m for m in modes])),
                        paths.output("mode_shapes")),
    }


def case_tables(paths: Paths, cid: str, height_m: float) -> dict:
    """Case, time histories, response, slam events and loads, summary and envelope of one case."""
    omega_e = 2 * math.pi / PERIOD
    n = int(math.floor(N_PERIODS * PERIOD / DT * (1 + 1e-9))) + 1
    t = np.arange(n) * DT
    a = height_m / 2
    scalars = {"wave_amplitude_m": a, "encounter_omega_rad_s": omega_e, "encounter_period_s": PERIOD,
               "phase_origin_rad": 0.3, "time_step_s": DT, "n_samples": float(n)}
    rm = 3 * a * np.cos(omega_e * t + 0.3)
    whip = 50 * a * np.sin(2 * math.pi * 0.9 * t) * np.exp(-0.1 * (t % PERIOD))
    strips = np.arange(6, 10)
    x = (strips + 0.5) * L / 10
    slam_t = [k * PERIOD + 1.0 for k in range(N_PERIODS)]
    events = [(s, xs, kind, ts + 0.05 * s)
              for ts in slam_t for s, xs in zip(strips, x) for kind in ("bottom", "momentum")]
    pulse = np.concatenate([np.exp(-(((t - ts) / 0.2) ** 2)) for ts in slam_t]).reshape(N_PERIODS, n).sum(0)
    force = np.outer(pulse, 1e3 * a * (1 + np.arange(4)))  # (t, strip)
    items = ["RwFP", "VBM5", "VBM5_hogging", "VBM5_sagging"]
    c = L / height_m  # lambda/H
    scan = np.linspace(0.7, 1.3, 7)
    xe = np.linspace(0.0, L, 11)
    env = 1e4 * a * np.sin(np.pi * xe / L)
    return {
        "case": (table("case", len(scalars), quantity=text(*scalars), value=np.array(list(scalars.values())),
                       unit=text(*["-"] * len(scalars))), paths.output("case", cid)),
        "linear": (table("linear", n, t_s=t, relative_motion_fp_m=rm, vbm_ss5_knm=1e4 * a * np.sin(omega_e * t)),
                   paths.output("linear", cid)),
        "total": (table("total", n, t_s=t, vbm_ss5_linear_knm=1e4 * a * np.sin(omega_e * t), vbm_ss5_whipping_knm=whip,
                        vbm_ss5_total_knm=1e4 * a * np.sin(omega_e * t) + whip), paths.output("total", cid)),
        "response": (table("response", 4, quantity=text(*["relative_motion"] * 4), strip=strips, x_m=x,
                           real=np.linspace(1.0, 3.0, 4), imag=np.linspace(0.0, 1.0, 4), unit=text(*["m/m"] * 4)),
                     paths.output("response", cid)),
        "slam_events": (table("slam_events", len(events), event=np.arange(len(events)),
                              strip=np.array([e[0] for e in events]),
                              x_m=np.array([e[1] for e in events]), kind=text(*[e[2] for e in events]),
                              t_s=np.array([e[3] for e in events])), paths.output("slam_events", cid)),
        "slam_loads": (table("slam_loads", n * 4, t_s=np.repeat(t, 4), strip=np.tile(strips, n), x_m=np.tile(x, n),
                             f_bottom_kn_m=0.2 * force.ravel(), f_momentum_kn_m=0.8 * force.ravel()),
                       paths.output("slam_loads", cid)),
        "summary": (table("summary", 4, item=text(*items), linear=a * np.array([2.0, 1e4, 5e3, 5e3]),
                          two_step=a * np.array([2.0, 2e4, 9e3, 1.1e4]), unit=text("m", "kN m", "kN m", "kN m")),
                    paths.output("summary", cid)),
        "envelope": (table("envelope", 11, x_m=xe, hogging_linear_knm=env, sagging_linear_knm=env,
                           hogging_total_knm=1.5 * env, sagging_total_knm=2 * env), paths.output("envelope", cid)),
        # the steeper case fails a check (its figures mark it)
        "validity": (table("validity", 2, check=text("wave_steepness", "deck_submergence_fp"),
                           value=np.array([1 / c, 2.0 if c < 25 else -1.0]), limit=np.array([1 / 7, 0.0]),
                           unit=text("-", "m"), ok=np.array([1, int(c >= 25)])), paths.output("validity", cid)),
        "stiffness_scan": (table("stiffness_scan", 7, factor=scan, two_node_wet_hz=0.9 * np.sqrt(scan),
                                 vbm5_knm=2e4 * a * (1 + 0.3 * np.sin(8 * scan)), vbm5_first_slam_knm=np.full(7, 2e4 * a)),
                           paths.output("stiffness_scan", cid)),
    }


def benchmark_table(paths: Paths) -> dict:
    """Table 3 rows of both cases for RwFP and VBM5, some study values missing."""
    rows = [(cid, c["wavelength_over_height"], item) for cid, c in CASES.items() for item in ("RwFP", "VBM5")]
    n = len(rows)
    study = {f"study_{p}": np.linspace(1.0, 2.0, n) * (10 + i) for i, p in enumerate("ABCDE")}
    study["study_B"][0] = np.nan
    return {"table3": (table("table3", n, case=text(*[r[0] for r in rows]), wavelength_over_length=np.ones(n),
                             wavelength_over_height=np.array([r[1] for r in rows]), item=text(*[r[2] for r in rows]),
                             unit=text(*["m" if r[2] == "RwFP" else "kN m" for r in rows]), study_F=np.full(n, np.nan), **{"study_B*": np.full(n, np.nan)},
                             study_Linear=np.linspace(20, 30, n), ratio_linear=np.ones(n), elastic_min=np.ones(n),
                             elastic_max=np.ones(n), two_step_vs_elastic=text(*["within"] * n),
                             vbm_unit_of_study=text(*[""] * n), comparable=np.ones(n, dtype=int), note=text(*[""] * n),
                             **study), paths.output("table3"))}


@pytest.fixture(scope="module")
def root(tmp_path_factory):
    """A root with every input table of every plot job, for the cases of :data:`CASES`."""
    paths = Paths(tmp_path_factory.mktemp("plots"))
    tables = {**hull_tables(paths), **benchmark_table(paths)}
    io.write_tables(tables)
    for cid, c in CASES.items():
        io.write_tables(case_tables(paths, cid, c["height_m"]))
    run_stage("ensemble", {}, paths, CASES)  # the base run alone
    return paths.root


def assert_png(path) -> None:
    assert path.read_bytes()[:8] == PNG_SIGNATURE, path
    with Image.open(path) as im:
        im.verify()


@pytest.mark.parametrize("name", [n for n in PLOTS if n != "plot_seastates"])  # tests/test_seastates.py draws it
def test_every_figure_is_written(root, name):
    """Every figure of the job, for every case of a per-case job, is a PNG (and none is left over)."""
    cases = CASES if PLOTS[name].per_case or name in ("plot_benchmark", "plot_stiffness_scan", "plot_ensemble") else {}
    expected = [root / f for f in figure_paths(name, CASES if PLOTS[name].per_case else [])]
    for f in expected:
        f.unlink(missing_ok=True)
    run_stage(name, PARAMS[name], Paths(root), cases)
    for f in expected:
        assert_png(f)


# ------------------------------------------------------------------------------ steady cycle
def test_last_periods_picks_the_last_two_periods():
    """An integer number of samples per period: exactly 2 N samples, the first one period-pair
    after t_end - 2 T (a sample at exactly t_end - 2 T belongs to the third period from the end)."""
    dt, period, n_per = 0.01, 1.0, 100
    t = np.arange(10 * n_per + 1) * dt
    s = last_periods(t, period)
    assert (s.start, s.stop) == (8 * n_per + 1, t.size)
    assert t[s].size == 2 * n_per
    np.testing.assert_allclose(t[s][[0, -1]], [8.01, 10.0])


def test_last_periods_odd_period_and_one_period_as_the_summary():
    from twostep.superpose import last_period

    t = np.arange(6509) * 0.01
    period = 6.508463146954462
    s = last_periods(t, period)
    inside = t >= t[-1] - 2 * period * (1 - 1e-9)
    assert np.array_equal(np.flatnonzero(inside), np.arange(s.start, s.stop))
    assert s.stop - s.start in (math.floor(2 * period / 0.01), math.ceil(2 * period / 0.01))
    one = last_periods(t, period, n_periods=1)
    assert np.array_equal(np.flatnonzero(last_period(t, period)), np.arange(one.start, one.stop))


def test_last_periods_short_record_and_bad_period():
    t = np.arange(50) * 0.01
    assert last_periods(t, 1.0) == slice(0, 50)
    assert last_periods(np.array([]), 1.0) == slice(0, 0)
    with pytest.raises(ValueError, match="period_s"):
        last_periods(t, 0.0)


# ------------------------------------------------------------------------------ what the figures show
def _pixels(path) -> np.ndarray:
    with Image.open(path) as im:
        return np.asarray(im.convert("RGB"))


def test_time_history_shows_the_steady_cycle_and_reuse_changes_nothing(root, tmp_path):
    """The time axis is the last two periods; a figure reused for a second case draws the pixels
    of a fresh one."""
    from twostep.plots.cases import TimeHistoryFigure

    paths = Paths(root)

    def args(cid):
        return (io.read_table(paths.input("linear", cid), "linear"), io.read_table(paths.input("total", cid), "total"),
                PERIOD, cid)

    reused = TimeHistoryFigure()
    reused.draw(*args("c30"), tmp_path / "first.png")
    reused.draw(*args("c20"), tmp_path / "reused.png")
    t_end = (int(math.floor(N_PERIODS * PERIOD / DT * (1 + 1e-9)))) * DT
    np.testing.assert_allclose(reused.axes[-1].get_xlim(), [t_end - 2 * PERIOD + DT, t_end])
    assert reused.axes[1].get_ylim()[1] > 1.25 * max(line.get_ydata().max() for line in reused.axes[1].get_lines()[:2])
    TimeHistoryFigure().draw(*args("c20"), tmp_path / "fresh.png")
    assert np.array_equal(_pixels(tmp_path / "reused.png"), _pixels(tmp_path / "fresh.png"))


def test_slamming_axes_line_up_and_reuse_changes_nothing(root, tmp_path):
    from twostep.plots.slamming import FORCE_PERCENTILE, SlammingFigure, bow_relative_motion

    paths = Paths(root)

    def args(cid):
        bow = bow_relative_motion(io.read_table(paths.input("response", cid), "response"), case_scalars(paths, cid))
        return (bow, 9.5, 15.0, io.read_table(paths.input("slam_events", cid), "slam_events"),
                io.read_table(paths.input("slam_loads", cid), "slam_loads"), PERIOD)

    reused = SlammingFigure()
    reused.draw(*args("c30"), tmp_path / "first.png", title="c30")
    reused.draw(*args("c20"), tmp_path / "reused.png", title="c20")
    box_r, box_f = reused.ax_r.get_position(), reused.ax_f.get_position()
    assert (box_r.x0, box_r.x1) == pytest.approx((box_f.x0, box_f.x1))
    assert reused.ax_r.get_xlim() == reused.ax_f.get_xlim()
    assert reused.ax_r.xaxis.get_ticklabels()[0].get_visible()
    loads = args("c20")[4]
    shown = loads["t_s"] >= reused.ax_r.get_xlim()[0]
    force = (loads["f_bottom_kn_m"] + loads["f_momentum_kn_m"])[shown]
    assert reused.image.norm.vmax == pytest.approx(np.percentile(force[force > 0], FORCE_PERCENTILE))
    assert reused.colorbar.extend == "max"
    SlammingFigure().draw(*args("c20"), tmp_path / "fresh.png", title="c20")
    assert np.array_equal(_pixels(tmp_path / "reused.png"), _pixels(tmp_path / "fresh.png"))
