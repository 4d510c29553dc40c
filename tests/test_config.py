"""Configuration validation: every bad value stops the run before any job, naming key, value and expectation."""

from __future__ import annotations

import copy

import pandas as pd
import pytest

from conftest import REPO, default_config, run_snakemake, write_config
from twostep.config import ConfigError, case_ids, cases, check_config

SCHEMA = REPO / "workflow" / "schemas" / "config.schema.yaml"


def with_value(path: str, value):
    cfg = default_config()
    *parents, last = path.split(".")
    node = cfg
    for p in parents:
        node = node.setdefault(p, {})
    node[last] = value
    return cfg


BAD_CONFIGS = {
    "unknown key": (with_value("ship.lenght_m", 175.0), r"unknown key 'ship.lenght_m'; expected one of: .*length_m"),
    "unknown section": (with_value("slaming.x", 1), r"unknown key 'slaming'"),
    "wrong type": (with_value("ship.length_m", "long"), r"'ship.length_m' = 'long': expected a value of type number"),
    "negative length": (with_value("ship.length_m", -175.0), r"'ship.length_m' = -175.0: expected a value > 0"),
    "zero breadth": (with_value("ship.breadth_m", 0), r"'ship.breadth_m' = 0: expected a value > 0"),
    "draught above depth": (
        with_value("ship.draught_m", 16.0),
        r"'ship.draught_m' = 16.0: expected a draught below 'ship.depth_m' = 15.4",
    ),
    "negative Froude number": (with_value("speed.froude_number", -0.1), r"'speed.froude_number' = -0.1: expected a value >= 0"),
    "zero wavelength": (
        with_value("waves.wavelength_over_length", [0.0, 1.0]),
        r"'waves.wavelength_over_length.0' = 0.0: expected a value > 0",
    ),
    "negative wavelength": (
        with_value("waves.wavelength_over_length", [1.0, -2.0]),
        r"'waves.wavelength_over_length.1' = -2.0: expected a value > 0",
    ),
    "steeper than breaking": (
        with_value("waves.wavelength_over_height", [30, 6]),
        r"'waves.wavelength_over_height.1' = 6: expected a value >= 7 \(H/lambda must not exceed the breaking limit 1/7\)",
    ),
    "missing hull file": (
        with_value("ship.offsets_csv", "no/such/hull.csv"),
        r"'ship.offsets_csv' = 'no/such/hull.csv': expected an existing file",
    ),
    "bad enum": (with_value("linear.formulation", "panel"), r"'linear.formulation' = 'panel': expected one of \['relative_motion', 'stf'\]"),
    "more whipping modes than computed": (
        with_value("whipping.n_elastic_modes", 9),
        r"'whipping.n_elastic_modes' = 9: expected at most 'modes.n_elastic_modes' = 7",
    ),
    "ochi-motter without its coefficient": (
        with_value("slamming.bottom_model", "ochi_motter"),
        r"'slamming.ochi_motter_k0' = None: expected a number > 0 with 'slamming.bottom_model' = 'ochi_motter'",
    ),
    "frequency grid too narrow": (
        with_value("hydro.omega_max_rad_s", 1.0),
        r"'hydro.omega_max_rad_s' = 1.0: expected at least the highest encounter frequency",
    ),
}


@pytest.mark.parametrize("case", list(BAD_CONFIGS))
def test_bad_config_is_named(case):
    cfg, message = BAD_CONFIGS[case]
    with pytest.raises(ConfigError, match=message):
        check_config(copy.deepcopy(cfg), SCHEMA)


# Snakemake calls the same check_config when it parses the Snakefile; these cases show the whole
# path (message on the terminal, no results) without paying two seconds of start-up for each.
THROUGH_SNAKEMAKE = ["unknown key", "wrong type", "draught above depth", "steeper than breaking", "missing hull file"]


@pytest.mark.parametrize("case", THROUGH_SNAKEMAKE)
def test_bad_config_stops_snakemake_before_any_job(tmp_path, case):
    cfg, message = BAD_CONFIGS[case]
    write_config(tmp_path, cfg)
    proc = run_snakemake(tmp_path, "-j1", check=False)
    assert proc.returncode != 0
    assert pd.Series([proc.stderr]).str.contains(message).iloc[0], proc.stderr
    assert not (tmp_path / "results").exists()


def test_bad_hull_stops_snakemake_before_any_job(tmp_path):
    bad = tmp_path / "bad_hull.csv"
    rows = pd.read_csv(REPO / "src" / "twostep" / "data" / "s175_offsets.csv", comment="#")
    rows.loc[40, "half_breadth_m"] = -1.0
    rows.to_csv(bad, index=False)
    write_config(tmp_path, with_value("ship.offsets_csv", str(bad)))
    proc = run_snakemake(tmp_path, "-j1", check=False)
    assert proc.returncode != 0
    assert "line 42: half_breadth_m = -1.0: expected a value >= 0" in proc.stderr
    assert not (tmp_path / "results").exists()


def test_default_config_is_the_1999_study():
    cfg = check_config(default_config(), SCHEMA)
    assert cfg["ship"]["offsets_csv"] is None
    assert cfg["speed"]["froude_number"] == 0.25
    ids = case_ids(cfg)
    assert len(ids) == 9
    assert {"wl0.50_h30", "wl1.00_h20", "wl2.00_h10"} <= set(ids)
    c = cases(cfg)["wl1.00_h20"]
    assert c["wavelength_m"] == pytest.approx(175.0) and c["height_m"] == pytest.approx(8.75)


def test_defaults_are_filled_in_for_missing_sections():
    cfg = default_config()
    for key in ("hull", "hydro", "linear", "modes", "whipping"):
        cfg.pop(key)
    check_config(cfg, SCHEMA)
    assert cfg["hull"]["n_strips"] == 40
    assert cfg["whipping"]["log_decrement"] == 0.051


def test_config_yaml_values_are_the_schema_defaults():
    """The README's table gives the schema defaults: the shipped config.yaml must use them."""
    import yaml

    schema = yaml.safe_load(SCHEMA.read_text())
    cfg = default_config()
    for section, values in cfg.items():
        if section in ("variants", "sea_states"):  # a mapping of names, a list: the default ensemble, sea states
            assert values == schema["properties"][section]["default"]
            continue
        props = schema["properties"][section].get("properties", {})
        for key, value in values.items():
            assert key in props, f"{section}.{key} is not in the schema"
            assert value == props[key].get("default"), f"{section}.{key} = {value!r} but the schema default is {props[key].get('default')!r}"


# --------------------------------------------------------------------------- a partial config
def test_a_partial_config_is_completed_with_the_schema_defaults():
    """Only the keys it changes: every other key, and every section it leaves out or leaves empty
    (``ship:`` with nothing under it, which YAML reads as null), takes the schema's default."""
    cfg = check_config({"hull": {"n_strips": 20}, "ship": None, "waves": {"wavelength_over_length": [1.0]}}, SCHEMA)
    assert cfg["hull"]["n_strips"] == 20 and cfg["hull"]["midship_inertia_m4"] == 60.0
    assert cfg["ship"]["length_m"] == 175.0 and cfg["speed"]["froude_number"] == 0.25
    assert case_ids(cfg) == ["wl1.00_h30", "wl1.00_h20", "wl1.00_h10"]
    assert check_config({"speed": {}}, SCHEMA) == check_config(default_config(), SCHEMA)
    with pytest.raises(ConfigError, match=r"'\(top level\)': 'ship' is a required property"):
        check_config({}, SCHEMA)  # a config that gives no key at all, as Snakemake refuses an empty file


# --------------------------------------------------------------------------- snakemake --config
@pytest.mark.parametrize(
    "key, text, value",
    [
        ("whipping.log_decrement", "0.1", 0.1),
        ("hull.youngs_modulus_pa", "2.06e11", 2.06e11),  # Python's float, not YAML 1.1's string
        ("ship.length_m", "175", 175),
        ("whipping.n_elastic_modes", "4", 4),
        ("whipping.n_elastic_modes", "4.0", 4),
        ("slamming.momentum_slamming", "false", False),
        ("linear.smith_correction", "True", True),
        ("slamming.ochi_motter_k0", "null", None),
        ("slamming.ochi_motter_k0", "0.5", 0.5),
        ("slamming.bottom_model", "wagner", "wagner"),
        ("ship.offsets_csv", "hull.csv", "hull.csv"),
        ("ship.offsets_csv", "~", None),
        ("waves.wavelength_over_length.0", "1.5", 1.5),
    ],
)
def test_command_line_values_get_the_schema_type(key, text, value):
    from twostep.config import command_line_value, load_schema

    spec = load_schema(SCHEMA)
    for part in key.split("."):
        spec = spec["items"] if part.isdigit() else spec["properties"][part]
    got = command_line_value(text, spec, key)
    assert got == value and type(got) is type(value)


@pytest.mark.parametrize(
    "section, given, message",
    [
        ("whipping", {"log_decrement": "abc"}, r"'whipping.log_decrement' = 'abc' \(from snakemake --config\): expected a number$"),
        ("whipping", {"n_elastic_modes": "4.5"}, r"'whipping.n_elastic_modes' = '4.5' .*: expected an integer$"),
        ("slamming", {"momentum_slamming": "no"}, r"'slamming.momentum_slamming' = 'no' .*: expected true or false$"),
        ("slamming", {"ochi_motter_k0": "big"}, r"'slamming.ochi_motter_k0' = 'big' .*: expected a number or null$"),
        ("waves", {"wavelength_over_height": ["30", "x"]}, r"'waves.wavelength_over_height.1' = 'x' .*: expected a number$"),
        ("waves", {"wavelength_over_length": "1.0"}, r"'waves.wavelength_over_length' = '1.0' .*: expected a list"),
    ],
)
def test_a_command_line_value_of_the_wrong_type_names_the_key(section, given, message):
    from twostep.config import apply_command_line_types

    cfg = default_config()
    cfg[section].update(given)  # as Snakemake merges --config into the config file's values
    with pytest.raises(ConfigError, match=message):
        apply_command_line_types(cfg, {section: given}, SCHEMA)


def test_command_line_values_are_typed_in_place_and_checked():
    from twostep.config import apply_command_line_types

    given = {"whipping": {"log_decrement": "0.06"}, "waves": {"wavelength_over_length": ["1.0", "2.0"]}}
    cfg = default_config()
    for section, values in given.items():
        cfg[section].update(values)
    assert apply_command_line_types(cfg, given, SCHEMA) == ["whipping.log_decrement", "waves.wavelength_over_length"]
    check_config(cfg, SCHEMA)
    assert cfg["whipping"]["log_decrement"] == 0.06 and cfg["waves"]["wavelength_over_length"] == [1.0, 2.0]
    assert cfg["waves"]["wavelength_over_height"] == [30, 20, 10]  # the file's, untouched


def test_a_wrong_command_line_value_stops_snakemake_naming_the_key(tmp_path):
    """Through Snakemake: --config 'section={key: value}' arrives as text; a value that is not of
    its key's type is refused before any job, a value that is passes the checks (typed)."""
    write_config(tmp_path, {"waves": {"wavelength_over_length": [1.0], "wavelength_over_height": [20]}})
    proc = run_snakemake(tmp_path, "-n", "--config", "whipping={n_elastic_modes: four}", check=False)
    assert proc.returncode != 0
    assert "'whipping.n_elastic_modes' = 'four' (from snakemake --config): expected an integer" in proc.stdout + proc.stderr
    proc = run_snakemake(tmp_path, "-n", "--config", "whipping={log_decrement: 2}", check=False)
    assert proc.returncode != 0  # typed, then out of bounds: the schema's message, with where it came from
    assert "'whipping.log_decrement' = 2: expected a value <= 1 [snakemake --config]" in proc.stdout + proc.stderr
    run_snakemake(tmp_path, "-n", "--config", "whipping={log_decrement: 0.06, n_elastic_modes: 4}")
