"""The irregular seas through the stage layer: a realization of the S175 in the default sea state
checked against the spectra it comes from (the standard deviations against sqrt(m0), the bottom
slams against Ochi's closed form), a vanishing sea state, reproducibility, and the config."""

from __future__ import annotations

import math

import numpy as np
import pytest

from conftest import Pipeline, default_config, planned_jobs, run_snakemake, s175_config, write_config
from twostep import io
from twostep.config import ConfigError, check_config, realizations

#: Variance over mean of the bottom-slam count of a strip at the S175's bow in a 3-hour record:
#: 1.5-1.9 measured over 200-300 realizations (slams come in wave groups); 2 bounds it.
SLAM_COUNT_DISPERSION = 2.0


@pytest.fixture(scope="module")
def base(tmp_path_factory):
    """The default S175 config (no variants) run to the modes: the inputs of the sea-state stages."""
    root = tmp_path_factory.mktemp("seastates")
    cfg = s175_config(variants={})
    pipe = Pipeline(root, cfg)
    for name in ("hull", "stiffness", "hydro", "transfer_functions", "modes"):
        pipe.stage(name)
    return pipe


def with_sea_states(pipe: Pipeline, sea_states: list[dict]) -> Pipeline:
    """A pipeline on the same tables with other sea states."""
    cfg = dict(pipe.cfg)
    cfg["sea_states"] = check_config({**{k: v for k, v in pipe.cfg.items()}, "sea_states": sea_states})["sea_states"]
    return Pipeline(pipe.root, cfg)


@pytest.fixture(scope="module")
def default_sea(base):
    """The default sea state (one 3-hour realization) through both sea-state stages."""
    base.sea_states()
    sid = base.cfg["sea_states"][0]["id"]
    return base, sid


def table(pipe, key, sid):
    return io.read_table(pipe.path(key, sid), key)


def test_linear_std_matches_spectral_moment(default_sea):
    """Every linear record's sample std is sqrt(m0) of its response spectrum (an integral over the
    transfer functions on another grid) within three of the standard errors the stage states for
    the record's length (about 2-4 % over 3 h), and that error is the size expected of 3 h."""
    pipe, sid = default_sea
    st = table(pipe, "sea_statistics", sid)
    ratio = st["sim_std_linear"] / np.sqrt(st["m0"])
    assert np.all(np.abs(ratio - 1) < 3 * st["sim_std_error"]), dict(zip(st["item"], ratio))
    assert np.all((st["sim_std_error"] > 0.002) & (st["sim_std_error"] < 0.06)), dict(zip(st["item"], st["sim_std_error"]))


def test_bottom_slam_rate_matches_ochi(default_sea):
    """The bottom slams counted in the record at the strips that slam most (the forefoot) match
    Ochi's closed form from the same spectra within three Poisson standard errors: two independent
    computations of the rate of re-entries faster than the threshold of a Gaussian relative motion."""
    pipe, sid = default_sea
    rates = table(pipe, "sea_slam_rates", sid)
    busy = rates["slams"] >= 20
    assert busy.sum() >= 2, "the default sea state should slam at several strips"
    sim, ochi = rates["slams_per_hour_simulated"][busy], rates["slams_per_hour_ochi"][busy]
    hours = pipe.cfg["sea_states"][0]["duration_s"] / 3600.0
    # the standard error of a count with Ochi's mean: slams come in wave groups, and the variance of
    # the count at the S175's bow is 1.5-1.9 times its mean over 200-300 independent 3-hour records
    # (tests/test_seastate.py), so the Poisson variance is doubled
    error = np.sqrt(SLAM_COUNT_DISPERSION * ochi / hours)
    assert np.all(np.abs(sim - ochi) < 3 * error), list(zip(rates["x_m"][busy], sim, ochi, error))


def test_whipping_raises_the_extremes(default_sea):
    """In a sea state that slams, the two-step extremes of the moments are at least the linear ones
    at midship in sagging (the slams add to the sagging moment), and the whipping factors are finite."""
    pipe, sid = default_sea
    st = table(pipe, "sea_statistics", sid)
    i = list(st["item"]).index("VBM5")
    assert st["whipping_factor_sag"][i] > 1.0
    assert np.isfinite(st["whipping_factor_hog"][i])
    peaks = table(pipe, "sea_peaks", sid)
    assert len(peaks["cycle"]) > 3 * 500  # three moments, ~1,300 wave cycles in 3 h


def test_vanishing_sea_state_has_no_slams(base):
    """A sea state of vanishing Hs: no bottom slam, and a whipping factor of 1 (the momentum force of
    the bow flare at the still-water line goes with the square of the immersion rate)."""
    pipe = with_sea_states(base, [{"id": "calm", "hs_m": 0.01, "tp_s": 10.0, "duration_s": 600.0}])
    pipe.sea_states()
    ev = table(pipe, "sea_slam_events", "calm/r1")
    assert not np.any(np.asarray(ev["kind"]) == "bottom")
    st = table(pipe, "sea_statistics", "calm")
    moments = np.isin(st["item"], ["VBM7.5", "VBM5", "VBM2"])
    for col in ("whipping_factor_hog", "whipping_factor_sag"):
        np.testing.assert_allclose(st[col][moments], 1.0, atol=1e-3)
    assert np.all(table(pipe, "sea_slam_rates", "calm")["slams"] == 0)


def test_realizations_are_reproducible_and_distinct(base):
    """The same seed gives the same record; another realization of it another."""
    sea = [{"id": "short", "hs_m": 5.0, "tp_s": 10.0, "duration_s": 300.0, "realizations": 2, "seed": 7}]
    pipe = with_sea_states(base, sea)
    pipe.stage("sea_realization")
    first = [table(pipe, "sea_responses", f"short/r{k}")["std_linear"] for k in (1, 2)]
    pipe.stage("sea_realization", ["short/r1"])
    again = table(pipe, "sea_responses", "short/r1")["std_linear"]
    np.testing.assert_array_equal(first[0], again)
    assert not np.allclose(first[0], first[1])


def test_sea_state_config_is_checked():
    """A sea state without Hs, with a wrong spectrum or a repeated id is refused with its key."""
    for bad, words in (
        ([{"id": "a", "tp_s": 10.0}], "'hs_m' is a required property"),
        ([{"id": "a", "hs_m": 5.0, "tp_s": 10.0, "spectrum": "bretschneider"}], "'sea_states.0.spectrum'"),
        ([{"id": "a", "hs_m": 5.0, "tp_s": 10.0}, {"id": "a", "hs_m": 6.0, "tp_s": 11.0}], "the id 'a' 2 times"),
        ([{"id": "A b", "hs_m": 5.0, "tp_s": 10.0}], "'sea_states.0.id'"),
    ):
        cfg = s175_config(variants={})
        cfg["sea_states"] = bad
        with pytest.raises(ConfigError, match=None) as err:
            check_config(cfg)
        assert words in str(err.value), str(err.value)
    cfg = check_config({**s175_config(variants={}), "sea_states": [{"id": "a", "hs_m": 5.0, "tp_s": 10.0, "realizations": 3.0}]})
    assert list(realizations(cfg)) == ["a/r1", "a/r2", "a/r3"]
    assert cfg["sea_states"][0]["spectrum"] == "jonswap" and cfg["sea_states"][0]["realizations"] == 3


def test_no_sea_state_plans_no_sea_state_job(tmp_path):
    """``sea_states: []`` plans no sea-state job; the default plans one job per realization."""
    cfg = default_config()
    cfg["jobs"] = {**cfg.get("jobs", {}), "ensemble": False}
    write_config(tmp_path, cfg)
    jobs = planned_jobs(run_snakemake(tmp_path, "-n"))
    assert "sea_realization_batch1" in jobs and "sea_statistics" in jobs and "plot_seastates" in jobs
    cfg["sea_states"] = []
    write_config(tmp_path, cfg)
    jobs = planned_jobs(run_snakemake(tmp_path, "-n"))
    assert not [j for j in jobs if j.startswith(("sea_", "plot_seastates"))], jobs


def test_linear_moment_peaks_are_rayleigh(default_sea):
    """The linear VBM5's cycle maxima of the realization follow the Rayleigh law of scale sqrt(m0)
    of its spectrum (Kolmogorov-Smirnov, p > 0.01), every k-th cycle taken so that the peaks tested
    are independent (k from the decorrelation of the wave groups, twostep.seastate); the two-step
    sagging peaks, which the slams raise, do not."""
    from twostep import seastate
    from twostep.stages.sea_realization import linear_model, spectrum_of
    from twostep.stages.sea_statistics import spectral_model

    pipe, sid = default_sea
    sea = pipe.cfg["sea_states"][0]
    lm = linear_model(pipe.cfg, pipe.paths)
    model = spectral_model(lm, [lm["length_m"]])
    omega = model["omega"]
    omega_e, s_e = seastate.encounter_spectrum(omega, model["items"]["VBM5"], spectrum_of(sea)(omega), lm["speed_m_s"])
    st = table(pipe, "sea_statistics", sid)
    i = list(st["item"]).index("VBM5")
    k = math.ceil(seastate.peak_decorrelation_time(omega_e, s_e) / st["tz_s"][i])
    peaks = table(pipe, "sea_peaks", sid)
    rows = np.asarray(peaks["item"]) == "VBM5"
    linear = np.asarray(peaks["linear_hog_knm"])[rows][::k]
    assert linear.size > 100
    assert seastate.rayleigh_fit(linear, st["m0"][i]).pvalue > 0.01
    two_step = np.asarray(peaks["two_step_sag_knm"])[rows][::k]
    assert seastate.rayleigh_fit(two_step, st["m0"][i]).pvalue < 0.01


def test_sea_state_figures(default_sea):
    """The three figures of the sea state are written as PNG files."""
    from twostep.stages import figure_paths, run_stage, stage_params

    pipe, sid = default_sea
    run_stage("plot_seastates", stage_params(pipe.cfg, "plot_seastates"), pipe.paths, {})
    files = figure_paths("plot_seastates", [], pipe.cfg)
    assert len(files) == 3 and all(sid in f for f in files)
    for f in files:
        assert (pipe.root / f).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", f


def test_summary_lists_the_sea_state(default_sea):
    """The run's summary gets a line per sea state, under 100 columns, with its whipping factors."""
    from twostep.stages.summary import sea_state_lines

    pipe, sid = default_sea
    st = table(pipe, "sea_statistics", sid)
    lines = sea_state_lines(pipe.cfg["sea_states"], {sid: st}, {sid: table(pipe, "sea_slam_rates", sid)})
    assert max(map(len, lines)) <= 100
    row = next(line for line in lines if line.startswith(f"| {sid}"))
    i = list(st["item"]).index("VBM5")
    assert f"{st['whipping_factor_sag'][i]:.2f}" in row and f"{st['max_two_step_sag'][i] / 1e6:.3f}" in row
