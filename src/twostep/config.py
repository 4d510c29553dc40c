"""Validation of the workflow configuration, and the wave cases it defines.

:func:`check_config` runs when the Snakefile is parsed, before any job: the JSON Schema
(``workflow/schemas/config.schema.yaml``) checks keys, types and bounds and fills in
defaults; the checks that a schema cannot express (draught below depth, input files that
exist, frequency grid covering the encounter frequencies) follow. Every error names the key,
the value and what was expected.
"""

from __future__ import annotations

import math
from importlib import resources
from pathlib import Path

import yaml

from twostep import GRAVITY_M_S2


class ConfigError(ValueError):
    """A configuration value that the workflow cannot run with."""


#: The JSON Schema of config.yaml: keys, types, bounds and the one source of every default.
SCHEMA_PATH = Path(__file__).resolve().parents[2] / "workflow" / "schemas" / "config.schema.yaml"


def embedded_offsets() -> Path:
    """Path of the S175 offsets shipped with the package."""
    return Path(str(resources.files("twostep") / "data" / "s175_offsets.csv"))


def offsets_file(config: dict) -> str:
    """The hull offsets file the configuration asks for (the embedded S175 if none)."""
    path = config["ship"].get("offsets_csv")
    return str(embedded_offsets()) if path is None else str(path)


def case_id(wavelength_over_length: float, wavelength_over_height: float) -> str:
    """Wave case id ``wl{lambda/L:.2f}_h{lambda/H}``, e.g. ``wl1.00_h30``."""
    n = wavelength_over_height
    n_txt = f"{int(n)}" if float(n).is_integer() else f"{n:g}"
    return f"wl{wavelength_over_length:.2f}_h{n_txt}"


def cases(config: dict) -> dict[str, dict]:
    """Every wave case: id -> wavelength_over_length, wavelength_over_height, wavelength_m, height_m."""
    length = config["ship"]["length_m"]
    out = {}
    for wl in config["waves"]["wavelength_over_length"]:
        for wh in config["waves"]["wavelength_over_height"]:
            lam = wl * length
            out[case_id(wl, wh)] = {
                "wavelength_over_length": float(wl),
                "wavelength_over_height": float(wh),
                "wavelength_m": lam,
                "height_m": lam / wh,
            }
    return out


def case_ids(config: dict) -> list[str]:
    """The ids of :func:`cases`, in config order."""
    return list(cases(config))


def _key(path) -> str:
    return ".".join(str(p) for p in path) or "(top level)"


def _schema_errors(config: dict, schema: dict) -> list[str]:
    import jsonschema

    validator = jsonschema.Draft202012Validator(schema)
    messages = []
    for err in sorted(validator.iter_errors(config), key=lambda e: list(map(str, e.path))):
        where = _key(err.path)
        if err.validator == "additionalProperties":
            allowed = sorted(err.schema.get("properties", {}))
            extra = sorted(set(err.instance) - set(allowed))
            for name in extra:
                key = f"{where}.{name}" if err.path else name
                messages.append(f"unknown key '{key}'; expected one of: {', '.join(allowed)}")
            continue
        if err.validator == "required":
            messages.append(f"'{where}': {err.message}")
            continue
        expected = {
            "type": f"a value of type {err.validator_value}",
            "minimum": f"a value >= {err.validator_value}",
            "exclusiveMinimum": f"a value > {err.validator_value}",
            "maximum": f"a value <= {err.validator_value}",
            "exclusiveMaximum": f"a value < {err.validator_value}",
            "enum": f"one of {err.validator_value}",
            "minItems": f"a list of at least {err.validator_value} item(s)",
        }.get(err.validator, err.message)
        hint = ""
        if where.startswith("waves.wavelength_over_height") and err.validator == "minimum":
            hint = " (H/lambda must not exceed the breaking limit 1/7)"
        messages.append(f"'{where}' = {err.instance!r}: expected {expected}{hint}")
    return messages


def _cross_errors(config: dict) -> list[str]:
    ship = config["ship"]
    msgs = []
    if ship["draught_m"] >= ship["depth_m"]:
        msgs.append(
            f"'ship.draught_m' = {ship['draught_m']!r}: expected a draught below "
            f"'ship.depth_m' = {ship['depth_m']!r}"
        )
    for key in ("offsets_csv",):
        path = ship.get(key)
        if path is not None and not Path(path).is_file():
            msgs.append(f"'ship.{key}' = {path!r}: expected an existing file (relative to the working directory)")
    hull = config.get("hull", {})
    for key in ("mass_csv", "stiffness_csv"):
        path = hull.get(key)
        if path is not None and not Path(path).is_file():
            msgs.append(f"'hull.{key}' = {path!r}: expected an existing file (relative to the working directory)")
    if hull and hull["stiffness_parallel_from_x_over_l"] >= hull["stiffness_parallel_to_x_over_l"]:
        msgs.append(
            f"'hull.stiffness_parallel_from_x_over_l' = {hull['stiffness_parallel_from_x_over_l']!r}: "
            f"expected a value below 'hull.stiffness_parallel_to_x_over_l' = "
            f"{hull['stiffness_parallel_to_x_over_l']!r}"
        )
    lin = config.get("linear", {})
    if lin and lin["wavelength_over_length_min"] >= lin["wavelength_over_length_max"]:
        msgs.append(
            f"'linear.wavelength_over_length_min' = {lin['wavelength_over_length_min']!r}: expected a "
            f"value below 'linear.wavelength_over_length_max' = {lin['wavelength_over_length_max']!r}"
        )
    hydro = config.get("hydro", {})
    if hydro and hydro["omega_min_rad_s"] >= hydro["omega_max_rad_s"]:
        msgs.append(
            f"'hydro.omega_min_rad_s' = {hydro['omega_min_rad_s']!r}: expected a value below "
            f"'hydro.omega_max_rad_s' = {hydro['omega_max_rad_s']!r}"
        )
    elif hydro and lin:
        we_lo, we_hi = encounter_frequency_range(config)
        if we_lo < hydro["omega_min_rad_s"]:
            msgs.append(
                f"'hydro.omega_min_rad_s' = {hydro['omega_min_rad_s']!r}: expected at most the lowest "
                f"encounter frequency of the wavelength grid and cases, {we_lo:.4f} rad/s"
            )
        if we_hi > hydro["omega_max_rad_s"]:
            msgs.append(
                f"'hydro.omega_max_rad_s' = {hydro['omega_max_rad_s']!r}: expected at least the highest "
                f"encounter frequency of the wavelength grid and cases, {we_hi:.4f} rad/s"
            )
    slam = config.get("slamming", {})
    if slam and slam["bottom_model"] == "ochi_motter" and slam["ochi_motter_k0"] is None:
        msgs.append(
            "'slamming.ochi_motter_k0' = None: expected a number > 0 with 'slamming.bottom_model' = "
            "'ochi_motter' (no published default could be verified)"
        )
    whip, modes = config.get("whipping", {}), config.get("modes", {})
    if whip and modes and whip["n_elastic_modes"] > modes["n_elastic_modes"]:
        msgs.append(
            f"'whipping.n_elastic_modes' = {whip['n_elastic_modes']!r}: expected at most "
            f"'modes.n_elastic_modes' = {modes['n_elastic_modes']!r}, the elastic modes the modes stage computes"
        )
    return msgs


def encounter_frequency(wavelength_m: float, speed_m_s: float) -> float:
    """Encounter frequency in head seas, deep water: omega + k U [rad/s]."""
    k = 2.0 * math.pi / wavelength_m
    return math.sqrt(GRAVITY_M_S2 * k) + k * speed_m_s


def ship_speed(config: dict) -> float:
    """Forward speed U = Fn sqrt(g L) [m/s]."""
    return config["speed"]["froude_number"] * math.sqrt(GRAVITY_M_S2 * config["ship"]["length_m"])


def encounter_period(config: dict, case: str) -> float:
    """Encounter period 2 pi / omega_e of the wave case ``case`` [s]."""
    return 2.0 * math.pi / encounter_frequency(cases(config)[case]["wavelength_m"], ship_speed(config))


def encounter_frequency_range(config: dict) -> tuple[float, float]:
    """Lowest and highest encounter frequency of the transfer-function grid and the cases [rad/s]."""
    length = config["ship"]["length_m"]
    lin = config["linear"]
    ratios = list(config["waves"]["wavelength_over_length"]) + [
        lin["wavelength_over_length_min"],
        lin["wavelength_over_length_max"],
    ]
    u = ship_speed(config)
    we = [encounter_frequency(r * length, u) for r in ratios]
    return min(we), max(we)


def load_config(path) -> dict:
    """Read a config.yaml, validate it and fill in the schema's defaults (:func:`check_config`)."""
    config = yaml.safe_load(Path(path).read_text()) or {}
    return check_config(config, SCHEMA_PATH)


def schema_defaults(section: str) -> dict:
    """The schema's default of every key of config section ``section``."""
    schema = yaml.safe_load(SCHEMA_PATH.read_text())
    return {k: v.get("default") for k, v in schema["properties"][section]["properties"].items()}


def batches(case_ids: list[str], cases_per_batch: int) -> dict[str, list[str]]:
    """Case ids in batches of ``cases_per_batch``, in config order: ``batch1`` -> [ids], ..."""
    n = max(1, int(cases_per_batch))
    return {f"batch{i // n + 1}": case_ids[i : i + n] for i in range(0, len(case_ids), n)}


def check_config(config: dict, schema_path=SCHEMA_PATH) -> dict:
    """Validate ``config`` in place (defaults filled in); raise :class:`ConfigError` listing every problem."""
    schema = yaml.safe_load(Path(str(schema_path)).read_text())
    errors = _schema_errors(config, schema)
    if not errors:
        from snakemake.utils import validate

        validate(config, str(schema_path), set_default=True)
        errors = _cross_errors(config)
    if errors:
        raise ConfigError("invalid configuration:\n  - " + "\n  - ".join(errors))
    return config
