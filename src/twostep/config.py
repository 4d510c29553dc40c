"""Validation of the workflow configuration, and the wave cases it defines.

:func:`check_config` runs when the Snakefile is parsed, before any job: the JSON Schema
(``workflow/schemas/config.schema.yaml``) checks keys, types and bounds and fills in
defaults; the checks that a schema cannot express (finite numbers, draught below depth, input
files that exist, a custom hull's own dimensions, frequency grid covering the encounter
frequencies) follow. Every error names the key, the value and what was expected. The checks that
need the input files (offsets, mass, stiffness, the time step against the hull's modes) are in
:mod:`twostep.checks`.

:func:`read_yaml` reads a config file strictly: a key given twice in one mapping and a YAML syntax
error are reported with their file line, where a plain YAML loader keeps the last value silently.
"""

from __future__ import annotations

import copy
import math
import re
from functools import lru_cache
from importlib import resources
from pathlib import Path

import yaml

from twostep import GRAVITY_M_S2
from twostep.packaged import schema_path


class ConfigError(ValueError):
    """A configuration value (or an input file it names) that the workflow cannot run with."""


#: The JSON Schema of config.yaml: keys, types, bounds and the one source of every default (the
#: package's copy in a wheel, the clone's file in an editable install: :mod:`twostep.packaged`).
SCHEMA_PATH = schema_path()

#: The ``ship`` keys a hull of the user's own (``ship.offsets_csv`` set) must state in the config:
#: the schema's defaults are the S175's.
CUSTOM_HULL_KEYS = ("length_m", "breadth_m", "draught_m", "depth_m", "kg_m")


def embedded_offsets() -> Path:
    """Path of the S175 offsets shipped with the package."""
    return Path(str(resources.files("twostep") / "data" / "s175_offsets.csv"))


def offsets_file(config: dict) -> str:
    """The hull offsets file the configuration asks for (the embedded S175 if none)."""
    path = config["ship"].get("offsets_csv")
    return str(embedded_offsets()) if path is None else str(path)


# --------------------------------------------------------------------------- YAML
class StrictLoader(getattr(yaml, "CSafeLoader", yaml.SafeLoader)):
    """The safe YAML loader of the config files (no Python objects, no templating; libyaml's if installed).

    :func:`read_yaml` composes the document with it, records the line of every key and refuses a
    key given twice before constructing the values.
    """


def _yaml_problem(path, exc: yaml.YAMLError) -> str:
    """A YAML error as ``file, line L, column C: problem``."""
    mark = getattr(exc, "problem_mark", None) or getattr(exc, "context_mark", None)
    where = f"{path}, line {mark.line + 1}, column {mark.column + 1}" if mark is not None else str(path)
    problem = getattr(exc, "problem", None) or str(exc)
    context, start = getattr(exc, "context", None), getattr(exc, "context_mark", None)
    if context and start is not None and mark is not None and start.line != mark.line:
        context = f"{context} that starts on line {start.line + 1}"
    return f"{where}: {problem}" + (f" ({context})" if context else "") + "; expected valid YAML"


def _walk_nodes(loader, node, path: tuple, lines: dict, problems: list, source) -> None:
    """Record the line of every key and list item below ``node``; a key given twice is a problem."""
    if isinstance(node, yaml.MappingNode):
        seen: dict = {}
        for key_node, value_node in node.value:
            key = loader.construct_object(key_node, deep=True)
            here = path + (key,)
            line = key_node.start_mark.line + 1
            name = ".".join(map(str, here))
            if key in seen:
                problems.append(
                    f"{source}, line {line}: key '{name}' given twice (first on line {seen[key]}); expected each "
                    "key once (YAML would keep the last value without a word)"
                )
            seen.setdefault(key, line)
            lines.setdefault(name, line)
            _walk_nodes(loader, value_node, here, lines, problems, source)
    elif isinstance(node, yaml.SequenceNode):
        for i, item in enumerate(node.value):
            here = path + (i,)
            lines.setdefault(".".join(map(str, here)), item.start_mark.line + 1)
            _walk_nodes(loader, item, here, lines, problems, source)


def read_yaml(path) -> tuple[object, dict[str, int]]:
    """Read a YAML config file strictly.

    Parameters
    ----------
    path : str or Path
        The file.

    Returns
    -------
    data : object
        The document (None for an empty file).
    lines : dict
        Key path (``ship.kg_m``, ``waves.wavelength_over_length.1``) -> 1-based line of the key or
        list item.

    Raises
    ------
    ConfigError
        If the file cannot be read, is not valid YAML (the message gives the line and column), holds
        a tag the safe loader refuses (``!!python/...``), or gives a key twice in one mapping (every
        repeated key with its line and the line of its first occurrence).
    """
    try:
        text = Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise ConfigError(f"config file {path}: cannot be read ({exc})") from exc
    loader = StrictLoader(text)
    lines: dict[str, int] = {}
    problems: list[str] = []
    try:
        node = loader.get_single_node()
        if node is not None:
            _walk_nodes(loader, node, (), lines, problems, path)
        data = None if node is None else loader.construct_document(node)
    except yaml.YAMLError as exc:
        raise ConfigError(f"invalid configuration file:\n  - {_yaml_problem(path, exc)}") from None
    finally:
        loader.dispose()
    if problems:
        raise ConfigError("invalid configuration file:\n  - " + "\n  - ".join(problems))
    return data, lines


# --------------------------------------------------------------------------- cases
def _number_text(value: float, min_decimals: int) -> str:
    """``value`` with ``min_decimals`` decimals if that is exact, else its shortest exact form (repr)."""
    text = f"{value:.{min_decimals}f}"
    return text if float(text) == float(value) else repr(float(value))


def case_id(wavelength_over_length: float, wavelength_over_height: float) -> str:
    """Wave case id ``wl{lambda/L}_h{lambda/H}``, e.g. ``wl1.00_h30``.

    lambda/L is written with two decimals, lambda/H as an integer, when that is exact; otherwise
    with the digits that give the value back exactly (``wl1.004_h30``, ``wl1.00_h12.5``), so that
    distinct values never share an id.
    """
    return f"wl{_number_text(wavelength_over_length, 2)}_h{_number_text(wavelength_over_height, 0)}"


def cases(config: dict) -> dict[str, dict]:
    """Every wave case: id -> wavelength_over_length, wavelength_over_height, wavelength_m, height_m.

    Raises
    ------
    ConfigError
        If two cases would share an id (a value repeated in a list of the ``waves`` section).
    """
    length = config["ship"]["length_m"]
    out = {}
    for wl in config["waves"]["wavelength_over_length"]:
        for wh in config["waves"]["wavelength_over_height"]:
            lam = wl * length
            cid = case_id(wl, wh)
            if cid in out:
                raise ConfigError(
                    f"'waves' = {config['waves']!r}: two wave cases with the id {cid}; expected distinct values in "
                    "'waves.wavelength_over_length' and in 'waves.wavelength_over_height'"
                )
            out[cid] = {
                "wavelength_over_length": float(wl),
                "wavelength_over_height": float(wh),
                "wavelength_m": lam,
                "height_m": lam / wh,
            }
    return out


def case_ids(config: dict) -> list[str]:
    """The ids of :func:`cases`, in config order."""
    return list(cases(config))


def sea_states(config: dict) -> dict[str, dict]:
    """Every sea state of ``sea_states`` (validated, defaults filled in): id -> its keys, in config order."""
    return {s["id"]: dict(s) for s in config.get("sea_states", [])}


def realization_id(sea_state: str, k: int) -> str:
    """Id of realization ``k`` (1, 2, ...) of sea state ``sea_state``: ``hs5p8_tp10p6/r1``, its folder
    below ``results/seastates/``."""
    return f"{sea_state}/r{int(k)}"


def realizations(config: dict) -> dict[str, dict]:
    """Every realization of every sea state: id (:func:`realization_id`) -> the sea state's keys with
    ``sea_state`` (its id) and ``realization`` (k, from 1), in config order."""
    out = {}
    for sid, s in sea_states(config).items():
        for k in range(1, int(s["realizations"]) + 1):
            out[realization_id(sid, k)] = {**{key: v for key, v in s.items() if key != "id"}, "sea_state": sid, "realization": k}
    return out


# --------------------------------------------------------------------------- checks
def _key(path) -> str:
    return ".".join(str(p) for p in path) or "(top level)"


def _looks_like_a_number(value) -> bool:
    if not isinstance(value, str):
        return False
    try:
        float(value)
    except ValueError:
        return False
    return True


#: What each JSON Schema keyword expects, in words.
_EXPECTED = {
    "type": "a value of type {}",
    "minimum": "a value >= {}",
    "exclusiveMinimum": "a value > {}",
    "maximum": "a value <= {}",
    "exclusiveMaximum": "a value < {}",
    "enum": "one of {}",
    "minItems": "a list of at least {} item(s)",
    "uniqueItems": "distinct values (each value gives its own wave cases)",
}


def _schema_errors(config: dict, schema: dict, skip: set) -> list[str]:
    """The schema's errors, as messages naming key, value and expectation (paths in ``skip`` left out)."""
    import jsonschema

    validator = jsonschema.Draft202012Validator(schema)
    messages = []
    for err in sorted(validator.iter_errors(config), key=lambda e: list(map(str, e.path))):
        where = _key(err.path)
        if where in skip:
            continue
        if err.validator == "additionalProperties":
            allowed = sorted(err.schema.get("properties", {}))
            extra = sorted(set(err.instance) - set(allowed), key=str)
            for name in extra:
                key = f"{where}.{name}" if err.path else name
                messages.append(f"unknown key '{key}'; expected one of: {', '.join(allowed)}")
            continue
        if err.validator == "required":
            messages.append(f"'{where}': {err.message}")
            continue
        if where == "variants" and err.validator in ("pattern", "not"):  # propertyNames: a variant's name
            messages.append(f"variant name {err.instance!r} (in 'variants'): expected lower-case letters, digits and _, "
                            "starting with a letter, and not 'base' (the name of the top-level config)")
            continue
        expected = _EXPECTED[err.validator].format(err.validator_value) if err.validator in _EXPECTED else err.message
        hint = ""
        if where.startswith("waves.wavelength_over_height") and err.validator == "minimum":
            hint = " (H/lambda must not exceed the breaking limit 1/7)"
        if err.validator == "type" and _looks_like_a_number(err.instance):
            hint = (
                " (YAML reads a number without a decimal point or without a sign in its exponent as text: "
                "write e.g. 2.06e+11, not 2.06e11 or 2e+11)"
                if "e" in err.instance.lower()
                else " (a number given as text: in a YAML file write it without quotes)"
            )
        messages.append(f"'{where}' = {err.instance!r}: expected {expected}{hint}")
    return messages


def _non_finite(node, path=()) -> list[tuple[str, float]]:
    """Every float in a nested config that is nan or infinite, as (key path, value)."""
    if isinstance(node, dict):
        return [item for k, v in node.items() for item in _non_finite(v, path + (k,))]
    if isinstance(node, (list, tuple)):
        return [item for i, v in enumerate(node) for item in _non_finite(v, path + (i,))]
    if isinstance(node, float) and not math.isfinite(node):
        return [(_key(path), node)]
    return []


def _custom_hull_errors(raw_ship) -> list[str]:
    """A hull from ``ship.offsets_csv`` must state its own dimensions (checked before defaults are filled in)."""
    if not isinstance(raw_ship, dict) or raw_ship.get("offsets_csv") is None:
        return []
    missing = [f"'ship.{k}'" for k in CUSTOM_HULL_KEYS if k not in raw_ship]
    if not missing:
        return []
    return [
        f"'ship.offsets_csv' = {raw_ship['offsets_csv']!r}: a hull of your own needs its own dimensions in the "
        f"config; missing: {', '.join(missing)} (the schema's defaults are the S175's, the embedded hull's)"
    ]


def _integral_floats_to_int(config: dict, schema: dict) -> None:
    """Integer keys given as integral floats (``40.0``, which the schema accepts as an integer) made ints."""
    for section, sub in schema.get("properties", {}).items():
        values = config.get(section)
        items = values if isinstance(values, list) else [values]  # a section, or a list of mappings
        spec_of = sub.get("items", {}) if isinstance(values, list) else sub
        for item in items:
            if not isinstance(item, dict):
                continue
            for key, spec in spec_of.get("properties", {}).items():
                value = item.get(key)
                if spec.get("type") == "integer" and isinstance(value, float) and value.is_integer():
                    item[key] = int(value)


def _file_errors(config: dict) -> list[str]:
    """Files named in the config that do not exist."""
    msgs = []
    for section, key in (("ship", "offsets_csv"), ("hull", "mass_csv"), ("hull", "stiffness_csv")):
        path = config.get(section, {}).get(key)
        if path is not None and not Path(path).is_file():
            msgs.append(f"'{section}.{key}' = {path!r}: expected an existing file (relative to the working directory)")
    return msgs


def _order_errors(config: dict) -> list[str]:
    """Pairs of keys whose first must lie below the second."""
    pairs = [
        ("ship", "draught_m", "depth_m", "a draught below"),
        ("hull", "stiffness_parallel_from_x_over_l", "stiffness_parallel_to_x_over_l", "a value below"),
        ("linear", "wavelength_over_length_min", "wavelength_over_length_max", "a value below"),
        ("hydro", "omega_min_rad_s", "omega_max_rad_s", "a value below"),
        ("stiffness_scan", "factor_min", "factor_max", "a value below"),
    ]
    msgs = []
    for section, low, high, what in pairs:
        s = config.get(section, {})
        if s and s[low] >= s[high]:
            msgs.append(f"'{section}.{low}' = {s[low]!r}: expected {what} '{section}.{high}' = {s[high]!r}")
    return msgs


def _frequency_errors(config: dict) -> list[str]:
    """The sectional-coefficient grid must cover the encounter frequencies of the grid and the cases."""
    hydro, lin = config.get("hydro", {}), config.get("linear", {})
    if not (hydro and lin) or hydro["omega_min_rad_s"] >= hydro["omega_max_rad_s"]:
        return []
    msgs = []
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
    return msgs


def _model_errors(config: dict) -> list[str]:
    """Options of the slamming and whipping models that cannot run together or give no correct result."""
    msgs = []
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
    if whip and whip["rigid_modes"] is not True:
        msgs.append(
            f"'whipping.rigid_modes' = {whip['rigid_modes']!r}: expected true. The slam loads act on a free ship: "
            "without its rigid heave and pitch modes (the inertia relief) the slam response is not in equilibrium, "
            "the whipping moment does not vanish at the free ends and the two-step VBM comes out several times "
            "too large"
        )
    return msgs


def _sea_state_errors(config: dict) -> list[str]:
    """Two sea states with one id (the id names their folder)."""
    ids = [s["id"] for s in config.get("sea_states", [])]
    return [
        f"'sea_states' has the id {i!r} {ids.count(i)} times: expected a distinct id for every sea state (its folder "
        f"results/seastates/{i}/)"
        for i in dict.fromkeys(ids)
        if ids.count(i) > 1
    ]


def _cross_errors(config: dict) -> list[str]:
    """The checks of the filled-in config that the schema cannot express."""
    return (_order_errors(config) + _file_errors(config) + _frequency_errors(config) + _model_errors(config)
            + _sea_state_errors(config))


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
    """Read a config.yaml strictly (:func:`read_yaml`), validate it and fill in the schema's defaults
    (:func:`check_config`); messages give the line of each key."""
    config, lines = read_yaml(path)
    sources = {key: f"{path}, line {line}" for key, line in lines.items()}
    return check_config({} if config is None else config, SCHEMA_PATH, sources=sources)


@lru_cache(maxsize=4)
def _schema_cached(path: str, mtime_ns: int) -> dict:
    loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)  # libyaml: 10 times faster than the Python parser
    return yaml.load(Path(path).read_text(), Loader=loader)


def load_schema(schema_path=SCHEMA_PATH) -> dict:
    """The JSON Schema (a fresh copy; the parsed file is cached while it is unchanged)."""
    path = Path(str(schema_path))
    return copy.deepcopy(_schema_cached(str(path), path.stat().st_mtime_ns))


def fill_defaults(instance: dict, schema: dict) -> dict:
    """Fill in, in place, the schema's default of every key missing from ``instance``, section by section."""
    for key, sub in schema.get("properties", {}).items():
        if key not in instance and "default" in sub:
            instance[key] = copy.deepcopy(sub["default"])
        if isinstance(instance.get(key), dict) and "properties" in sub:
            fill_defaults(instance[key], sub)
        if isinstance(instance.get(key), list) and "properties" in sub.get("items", {}):  # a list of mappings
            for item in instance[key]:
                if isinstance(item, dict):
                    fill_defaults(item, sub["items"])
    return instance


def complete_sections(config: dict, schema: dict) -> dict:
    """Give ``config``, in place, every section it leaves out or leaves empty (``ship:`` with nothing
    under it, which YAML reads as null) as an empty mapping, so that a config naming only the keys it
    changes is completed with the schema's defaults (:func:`fill_defaults`) instead of being refused
    for the sections the schema requires of a config that gives no key at all. The ``variants``
    a config leaves out are the default ensemble (``variants: {}`` runs the base alone)."""
    for key, sub in schema.get("properties", {}).items():
        if config.get(key) is None and sub.get("type") == "object":
            # a section of keys is filled key by key; a mapping of names (the variants) is its default
            config[key] = {} if "properties" in sub else copy.deepcopy(sub.get("default", {}))
    return config


def schema_defaults(section: str) -> dict:
    """The schema's default of every key of config section ``section``."""
    schema = load_schema(SCHEMA_PATH)
    return {k: v.get("default") for k, v in schema["properties"][section]["properties"].items()}


def batches(case_ids: list[str], cases_per_batch: int) -> dict[str, list[str]]:
    """Case ids in batches of ``cases_per_batch``, in config order: ``batch1`` -> [ids], ..."""
    n = max(1, int(cases_per_batch))
    return {f"batch{i // n + 1}": case_ids[i : i + n] for i in range(0, len(case_ids), n)}


# --------------------------------------------------------------------------- snakemake --config
#: Texts that --config gives for null, true and false (YAML's spellings).
_NULL_TEXTS = {"", "~", "null", "Null", "NULL"}
_BOOL_TEXTS = {"true": True, "True": True, "TRUE": True, "false": False, "False": False, "FALSE": False}
_INTEGER_TEXT = re.compile(r"[-+]?[0-9]+")

#: What a text of each JSON Schema type must look like, in words, for the messages.
_TYPE_WORDS = {
    "null": "null",
    "boolean": "true or false",
    "integer": "an integer",
    "number": "a number",
    "array": "a list ([a, b])",
    "object": "a mapping ({key: value})",
}


def _types(spec: dict) -> list[str]:
    """The JSON Schema types a key accepts (an ``enum`` of texts is a string)."""
    t = spec.get("type", "string" if "enum" in spec else None)
    return [t] if isinstance(t, str) else list(t or [])


def command_line_value(text: str, spec: dict, key: str):
    """A value that ``snakemake --config`` gave as text, in the type its schema entry expects.

    Snakemake reads ``--config 'whipping={log_decrement: 0.1}'`` with YAML's base loader, which
    keeps every value inside the section as text (``'0.1'``); this gives it the type of the key.

    Parameters
    ----------
    text : str
        The value as Snakemake gives it.
    spec : dict
        The key's entry in the JSON Schema (``type``, ``enum``, ``items``).
    key : str
        The key path, for the message (``whipping.log_decrement``).

    Returns
    -------
    object
        None (``null``, ``~`` or nothing, where null is allowed), True or False (``true``,
        ``false``), an int (``4``, and ``40.0`` for an integer key), a float for a number key
        (``0.1``, ``2.06e11``: any text Python reads as a float), or ``text`` itself where the key
        takes text or the schema gives no type.

    Raises
    ------
    ConfigError
        If the text is none of the types the key accepts, naming the key, the text and the types.
    """
    types = _types(spec)
    if not types or "string" in types and text not in _NULL_TEXTS:
        return text
    if "null" in types and text in _NULL_TEXTS:
        return None
    if "boolean" in types and text in _BOOL_TEXTS:
        return _BOOL_TEXTS[text]
    if ("integer" in types or "number" in types) and _INTEGER_TEXT.fullmatch(text.strip()):
        return int(text)
    if "integer" in types or "number" in types:
        try:
            value = float(text)
        except ValueError:
            value = None
        if value is not None and ("number" in types or value.is_integer()):
            return value if "number" in types else int(value)
    if "string" in types:
        return text
    expected = " or ".join(_TYPE_WORDS.get(t, f"a value of type {t}") for t in types)
    raise ConfigError(f"'{key}' = {text!r} (from snakemake --config): expected {expected}")


def _typed(given, spec: dict, key: str, errors: list[str]):
    """``given`` (a --config value: text, a list or a mapping of them) in the types of ``spec``."""
    if isinstance(given, dict):
        props = spec.get("properties", {})
        return {k: _typed(v, props[k], f"{key}.{k}", errors) if k in props else v for k, v in given.items()}
    if isinstance(given, list) and "items" in spec:
        return [_typed(v, spec["items"], f"{key}.{i}", errors) for i, v in enumerate(given)]
    if isinstance(given, str):
        try:
            return command_line_value(given, spec, key)
        except ConfigError as exc:
            errors.append(str(exc))
    return given


def _leaf_keys(node, path: str) -> list[str]:
    if isinstance(node, dict):
        return [k for name, v in node.items() for k in _leaf_keys(v, f"{path}.{name}" if path else str(name))]
    return [path]


def apply_command_line_types(config: dict, overrides: dict, schema_path=SCHEMA_PATH) -> list[str]:
    """Give the values that ``snakemake --config`` set the schema's types, in place in ``config``.

    Parameters
    ----------
    config : dict
        The configuration as Snakemake merged it (the config files, then ``overrides`` on top).
    overrides : dict
        What ``--config`` gave, as Snakemake parsed it (``workflow.config_settings.config``):
        section -> mapping of texts (``{'whipping': {'log_decrement': '0.1'}}``).
    schema_path : str or Path
        The JSON Schema.

    Returns
    -------
    list of str
        The key paths set by ``--config`` (``whipping.log_decrement``), for the messages.

    Raises
    ------
    ConfigError
        Listing every value given that is not of its key's type (key, text and expected type).
    """
    schema = load_schema(schema_path)
    props, errors = schema.get("properties", {}), []
    for section, given in (overrides or {}).items():
        if section in props and isinstance(given, dict) and isinstance(config.get(section), dict):
            _merge(config[section], _typed(given, props[section], section, errors))
    if errors:
        raise ConfigError("invalid configuration:\n  - " + "\n  - ".join(errors))
    return _leaf_keys(overrides or {}, "")


def _merge(target: dict, typed: dict) -> None:
    """Put the typed values into ``target`` (nested mappings merged, as Snakemake merges --config)."""
    for k, v in typed.items():
        if isinstance(v, dict) and isinstance(target.get(k), dict):
            _merge(target[k], v)
        else:
            target[k] = v


def with_source(message: str, sources) -> str:
    """``message`` with the file and line of the key it names, from ``sources`` (key path -> ``file, line N``)."""
    if not sources:
        return message
    head = message.split("'", 2)
    if len(head) < 3:
        return message
    key = head[1]
    while key and key not in sources:
        key = key.rpartition(".")[0]
    return f"{message} [{sources[key]}]" if key and sources[key] else message


#: The sections a method variant may change: the method and model choices, not the ship, the speed or
#: the waves, which stay the base run's (so that the cases of every variant are the same).
VARIANT_SECTIONS = ("hull", "hydro", "linear", "modes", "slamming", "whipping")

#: The name of the top-level config among the variants.
BASE_VARIANT = "base"


def variant_config(config: dict, name: str) -> dict:
    """The whole config of variant ``name`` of a validated ``config``: a copy of the base with the
    variant's keys set, and no variants of its own. ``name`` ``base`` gives the base itself."""
    merged = {k: copy.deepcopy(v) for k, v in config.items() if k != "variants"}
    for section, values in ({} if name == BASE_VARIANT else config["variants"][name]).items():
        merged[section] = {**merged[section], **copy.deepcopy(values)}
    merged["variants"] = {}
    return merged


def in_variant(message: str, name: str, partial: dict) -> str:
    """A message about the whole config of variant ``name``, the keys the variant sets named by their
    path in the file (``'variants.wagner.slamming.bottom_model'``), or prefixed with the variant."""
    for section, values in partial.items():
        for key in values if isinstance(values, dict) else ():
            message = message.replace(f"'{section}.{key}'", f"'variants.{name}.{section}.{key}'")
    return message if f"'variants.{name}." in message else f"variant {name!r}: {message}"


def _variant_errors(config: dict, schema_path) -> list[str]:
    """Every problem of the variants of a valid base ``config``; a valid variant's values are
    normalised in place as the base's are (integral floats of integer keys made ints)."""
    errors = []
    for name, partial in config.get("variants", {}).items():
        where = f"'variants.{name}'"
        if not partial:
            errors.append(f"{where} = {partial!r}: expected the keys it changes, by section ({', '.join(VARIANT_SECTIONS)})")
            continue
        shape = [f"unknown section '{where[1:-1]}.{s}'; expected one of: {', '.join(VARIANT_SECTIONS)} (the ship, the "
                 "speed and the waves are the base's)" for s in partial if s not in VARIANT_SECTIONS]
        shape += [f"'{where[1:-1]}.{s}' = {v!r}: expected a mapping of its keys to values"
                  for s, v in partial.items() if s in VARIANT_SECTIONS and not isinstance(v, dict)]
        if shape:
            errors += shape
            continue
        merged = variant_config(config, name)
        found = config_errors(merged, schema_path)
        if found:
            errors += [in_variant(e, name, partial) for e in found]
            continue
        for section, values in partial.items():
            values.update({k: merged[section][k] for k in values})
    return errors


def idle_variants(config: dict) -> list[str]:
    """The variants of a validated ``config`` that change no value of the base (they recompute
    nothing and equal the base: the default ensemble's ``vertical_flare`` for a base that already
    extends its hull vertically)."""
    return [
        name for name, partial in config.get("variants", {}).items()
        if all(config[s][k] == v for s, values in partial.items() for k, v in values.items())
    ]


def config_errors(config: dict, schema_path=SCHEMA_PATH) -> list[str]:
    """Every problem of ``config`` (which is validated in place: defaults filled in, integral floats of
    integer keys made ints); empty if it can run."""
    if not isinstance(config, dict):
        return [f"the configuration is a {type(config).__name__}; expected a mapping of sections (ship:, waves:, ...)"]
    schema = load_schema(schema_path)
    if config:  # an empty config is refused (the schema's required sections), as Snakemake refuses an empty file
        complete_sections(config, schema)
    bad = _non_finite(config)
    errors = [f"'{k}' = {v!r}: expected a finite number (.nan and .inf are no value of any key)" for k, v in bad]
    errors += _custom_hull_errors(config.get("ship"))
    errors += _schema_errors(config, schema, skip={k for k, _ in bad})
    if not errors:
        fill_defaults(config, schema)
        _integral_floats_to_int(config, schema)
        errors = _cross_errors(config)
    if not errors:
        errors = _variant_errors(config, schema_path)
    return errors


def check_config(config: dict, schema_path=SCHEMA_PATH, *, sources=None) -> dict:
    """Validate ``config`` in place (defaults filled in); raise :class:`ConfigError` listing every problem.

    Parameters
    ----------
    config : dict
        The configuration as read from YAML, before any default is filled in (the rule that a
        custom hull states its own ``ship`` dimensions looks at the keys given).
    schema_path : str or Path
        The JSON Schema.
    sources : mapping, optional
        Key path -> ``file, line N``: where each key was given, appended to its messages (None:
        the key's value was not the file's, e.g. set by ``--config``).

    Returns
    -------
    dict
        ``config``, its defaults filled in and integer keys given as integral floats (``40.0``)
        made ints; a non-integral float for an integer key is refused.
    """
    errors = config_errors(config, schema_path)
    if errors:
        raise ConfigError("invalid configuration:\n  - " + "\n  - ".join(with_source(e, sources) for e in errors))
    return config
