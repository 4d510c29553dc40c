"""The stage layer: what every stage reads and writes, and how it runs with or without Snakemake.

A stage is one module of this package (``twostep.stages.slamming``) that reads its input tables,
calls the pure physics functions of ``twostep`` and writes its output tables. :data:`STAGES` states
for each stage its input and output tables (keys of :data:`twostep.tables.TABLES`), the config keys
it reads, the input files named in the config and the physics modules it runs on. The Snakemake
rules, the tests and the command line take their paths and parameters from here, so that a rule's
``params:`` are exactly the keys its stage reads (and nothing reruns for a key it never reads) and
its code inputs are exactly the modules it imports.

Every stage runs without Snakemake::

    python -m twostep.stages.slamming --config config.yaml --cases wl1.00_h20
    python -m twostep.stages.hull --config config.yaml

or from Python with :func:`run_stage`. This module imports nothing heavy: the Snakefile imports it
when it is parsed.
"""

from __future__ import annotations

import functools
import importlib
import json
import logging
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping

from twostep.tables import TABLES


@dataclass(frozen=True)
class Stage:
    """One stage of the workflow.

    Attributes
    ----------
    name : str
        Stage (and module) name.
    inputs, outputs : tuple of str
        Table keys read and written. A table whose path holds ``{case}`` is read or written for
        every case of the job: the cases of its batch for a per-case stage, all cases otherwise;
        one whose path holds ``{realization}`` or ``{sea_state}`` for every realization or sea
        state of the job likewise (:data:`PLACEHOLDERS`).
    keys : tuple of str
        Config keys read, ``section.key``, or ``section`` for every key of a section.
    per_case : bool
        Whether the stage runs per wave case (in batches of ``jobs.cases_per_batch`` cases), or per
        realization of a sea state with ``unit`` ``realization`` (batches of
        ``jobs.realizations_per_batch``).
    files : tuple of str
        Config keys naming input files the stage reads (``ship.offsets_csv``); null keys name none.
    data : tuple of str
        Files of the package's ``data`` folder the stage reads (the study's Table 3).
    variant_inputs : tuple of str
        Tables read for the base and for every method variant (the ensemble): their paths, by
        variant, come in the stage's params (``params[name]["variants"]``, :func:`stage_params`).
    """

    name: str
    inputs: tuple[str, ...]
    outputs: tuple[str, ...]
    keys: tuple[str, ...]
    per_case: bool = False
    files: tuple[str, ...] = ()
    data: tuple[str, ...] = ()
    variant_inputs: tuple[str, ...] = ()
    unit: str = "case"

    @property
    def module(self) -> str:
        return f"twostep.stages.{self.name}"


#: What a table's path may be per: a regular-wave case (``wl1.00_h20``), a realization of a sea
#: state (``hs5p8_tp10p6/r1``) or a sea state (``hs5p8_tp10p6``); at most one of them in a path.
PLACEHOLDERS = ("case", "realization", "sea_state")



#: The config keys that decide whether a run compares with the 1999 study
#: (:func:`twostep.benchmark.comparability`): read by the benchmark stage and the figures that
#: draw the study's points.
STUDY_COMPARISON_KEYS = (
    "ship.offsets_csv",
    "ship.length_m",
    "ship.breadth_m",
    "ship.draught_m",
    "ship.kg_m",
    "ship.pitch_gyradius_over_length",
    "ship.water_density_kg_m3",
    "speed.froude_number",
    "hull.mass_csv",
)


STAGES: dict[str, Stage] = {
    s.name: s
    for s in [
        Stage(
            "hull",
            inputs=(),
            outputs=("sections", "contours", "hydrostatics", "mass"),
            # every ship key but the name (titles only: a new name must not rerun the workflow);
            # the stiffness keys are the stiffness stage's (a new EI reruns no hydrodynamics)
            keys=(
                "ship.offsets_csv", "ship.length_m", "ship.breadth_m", "ship.draught_m", "ship.depth_m", "ship.kg_m",
                "ship.pitch_gyradius_over_length", "ship.water_density_kg_m3",
                "hull.n_strips", "hull.flare_extension", "hull.mass_csv",
            ),
            files=("ship.offsets_csv", "hull.mass_csv"),
        ),
        Stage(
            "stiffness",
            inputs=("sections",),
            outputs=("stiffness",),
            keys=(
                "hull.stiffness_csv",
                "hull.youngs_modulus_pa",
                "hull.shear_modulus_pa",
                "hull.midship_inertia_m4",
                "hull.midship_shear_area_m2",
                "hull.stiffness_end_fraction",
                "hull.stiffness_parallel_from_x_over_l",
                "hull.stiffness_parallel_to_x_over_l",
                "hull.stiffness_factor",
                "ship.length_m",
            ),
            files=("hull.stiffness_csv",),
        ),
        Stage(
            "hydro",
            inputs=("sections", "contours"),
            outputs=("sectional_coefficients", "impact_added_mass"),
            keys=("hydro", "ship.draught_m", "ship.depth_m", "ship.water_density_kg_m3"),
        ),
        Stage(
            "transfer_functions",
            inputs=("sections", "mass", "hydrostatics", "sectional_coefficients"),
            outputs=("transfer_functions",),
            keys=(
                "linear.formulation",
                "linear.smith_correction",
                "linear.wavelength_over_length_min",
                "linear.wavelength_over_length_max",
                "linear.n_wavelengths",
                "ship.length_m",
                "ship.water_density_kg_m3",
                "ship.pitch_gyradius_over_length",
                "speed.froude_number",
                "waves.wavelength_over_length",
            ),
        ),
        Stage(
            "modes",
            inputs=("sections", "mass", "stiffness", "impact_added_mass"),
            outputs=("mode_frequencies", "mode_shapes", "wet_mass"),
            keys=("modes", "ship.depth_m"),
        ),
        Stage(
            "linear",
            inputs=("transfer_functions", "sections"),
            outputs=("linear", "summary_linear", "case", "response", "relative_motion"),
            keys=("linear.time_step_s", "linear.n_periods", "ship.length_m", "speed.froude_number", "output.strip_histories"),
            per_case=True,
        ),
        Stage(
            "slamming",
            inputs=("case", "response", "sections", "contours", "impact_added_mass"),
            outputs=("slam_events", "slam_loads"),
            keys=("slamming", "ship.length_m", "ship.water_density_kg_m3"),
            per_case=True,
        ),
        Stage(
            "whipping",
            inputs=("case", "slam_loads", "slam_events", "sections", "mode_frequencies", "mode_shapes", "wet_mass"),
            outputs=("whipping", "whipping_sections", "whipping_modes"),
            keys=("whipping", "ship.length_m", "output.strip_histories"),
            per_case=True,
        ),
        Stage(
            "validity",
            inputs=("case", "linear", "whipping", "slam_events", "hydrostatics", "sections", "contours"),
            outputs=("validity",),
            keys=(
                "ship.length_m",
                "ship.breadth_m",
                "slamming.min_deadrise_deg",
                "slamming.bottom_model",
            ),
            per_case=True,
        ),
        Stage(
            "superpose",
            inputs=("case", "response", "linear", "summary_linear", "whipping", "whipping_sections", "validity"),
            outputs=("total", "summary", "envelope"),
            keys=(),
            per_case=True,
        ),
        Stage(
            "stiffness_scan",
            inputs=("case", "slam_loads", "slam_events", "sections", "mode_frequencies", "mode_shapes", "wet_mass", "linear"),
            outputs=("stiffness_scan",),
            keys=(
                "stiffness_scan",
                "whipping.log_decrement",
                "whipping.n_elastic_modes",
                "whipping.initial_state",
                "whipping.rigid_modes",
                "ship.length_m",
            ),
            per_case=True,
        ),
        Stage(
            "benchmark",
            # mass, sections, hydrostatics: a hull.mass_csv is compared with the study's trapezoid
            inputs=("summary", "mass", "sections", "hydrostatics"),
            outputs=("table3", "vbm_unit"),
            keys=STUDY_COMPARISON_KEYS,
            files=("ship.offsets_csv",),
            data=("watanabe1999_table3.csv", "s175_offsets.csv"),
        ),
        Stage(
            "summary",
            inputs=("case", "summary", "slam_events", "validity", "table3", "sea_statistics", "sea_slam_rates"),
            outputs=("summary_all", "validity_all", "summary_md", "summary_html"),
            keys=("sea_states",),
        ),
        Stage(
            "ensemble",
            # params["ensemble"]["variants"]: every variant's summary and envelope templates, base first
            inputs=("table3", "summary", "envelope"),
            outputs=("ensemble_variants", "ensemble_spread", "ensemble_envelopes"),
            keys=(),
            variant_inputs=("summary", "envelope"),
        ),
        Stage(
            "sea_realization",
            # one realization of a sea state: the linear records from the transfer functions, then
            # the slamming, whipping and superposition of the wave cases on the long record
            inputs=("transfer_functions", "sections", "contours", "impact_added_mass", "mode_frequencies",
                    "mode_shapes", "wet_mass"),
            outputs=("sea_slam_events", "sea_responses", "sea_cycle_peaks", "sea_history"),
            keys=(
                "slamming",
                "whipping.log_decrement",
                "whipping.n_elastic_modes",
                "whipping.rigid_modes",
                "linear.time_step_s",
                "ship.length_m",
                "ship.water_density_kg_m3",
                "speed.froude_number",
            ),
            per_case=True,
            unit="realization",
        ),
        Stage(
            "sea_statistics",
            inputs=("transfer_functions", "sections", "sea_slam_events", "sea_responses", "sea_cycle_peaks"),
            outputs=("sea_state", "sea_statistics", "sea_slam_rates", "sea_peaks"),
            keys=(
                "sea_states",
                "slamming.forebody_from_x_over_l",
                "slamming.threshold_velocity_coefficient",
                "slamming.swell_up_factor",
                "linear.time_step_s",
                "ship.length_m",
                "speed.froude_number",
            ),
        ),
    ]
}


@dataclass(frozen=True)
class Plot:
    """One figure job: a module of :mod:`twostep.plots` drawing ``figures`` from ``inputs``.

    ``figures`` are paths below the working directory (``{case}`` for one figure per case); the
    module's ``run(params, paths, cases)`` draws them all for the cases given (one matplotlib
    start-up per job). ``per_case`` plots run in the batches of the per-case stages.
    """

    name: str
    module: str
    inputs: tuple[str, ...]
    figures: tuple[str, ...]
    keys: tuple[str, ...] = ()
    per_case: bool = False
    files: tuple[str, ...] = ()
    data: tuple[str, ...] = ()


PLOTS: dict[str, Plot] = {
    p.name: p
    for p in [
        Plot(
            "plot_hydro",
            "twostep.plots.hydro",
            inputs=("sectional_coefficients", "impact_added_mass", "sections"),
            figures=("results/figures/hydro_coefficients.png", "results/figures/impact_added_mass.png"),
            keys=("ship.length_m", "ship.water_density_kg_m3", "ship.name", "ship.offsets_csv"),
        ),
        Plot(
            "plot_linear",
            "twostep.plots.linear",
            # the study's points only where the benchmark compares: its keys, tables and files
            inputs=("transfer_functions", "mass", "sections", "hydrostatics"),
            figures=("results/figures/transfer_functions.png",),
            keys=("ship.name", *STUDY_COMPARISON_KEYS),
            files=("ship.offsets_csv",),
            data=("watanabe1999_table3.csv", "s175_offsets.csv"),
        ),
        Plot(
            "plot_modes",
            "twostep.plots.modes",
            inputs=("mode_frequencies", "mode_shapes"),
            figures=("results/figures/mode_shapes.png",),
        ),
        Plot(
            "plot_slamming",
            "twostep.plots.slamming",
            inputs=("case", "response", "sections", "impact_added_mass", "slam_events", "slam_loads"),
            figures=("results/figures/slamming_{case}.png",),
            per_case=True,
        ),
        Plot(
            "plot_cases",
            "twostep.plots.cases",
            inputs=("case", "linear", "total", "validity"),
            figures=("results/figures/time_history_{case}.png",),
            per_case=True,
        ),
        Plot(
            "plot_benchmark",
            "twostep.plots.benchmark",
            inputs=("table3", "summary", "envelope", "transfer_functions", "validity"),
            figures=(
                "results/figures/relative_motion_vs_wavelength.png",
                "results/figures/relative_motion_and_vbm_vs_height.png",
                "results/figures/vbm_envelopes.png",
            ),
            keys=("ship.length_m", "ship.name", "ship.offsets_csv"),
        ),
        Plot(
            "plot_stiffness_scan",
            "twostep.plots.stiffness_scan",
            inputs=("stiffness_scan",),
            figures=("results/figures/stiffness_scan.png",),
        ),
        Plot(
            "plot_ensemble",
            "twostep.plots.ensemble",
            inputs=("ensemble_spread", "ensemble_envelopes", "validity"),
            figures=("results/figures/ensemble_vs_height.png", "results/figures/ensemble_envelopes.png"),
            keys=("ship.length_m", "ship.name", "ship.offsets_csv"),
        ),
        Plot(
            "plot_seastates",
            "twostep.plots.seastates",
            inputs=("sea_state", "sea_statistics", "sea_slam_rates", "sea_peaks", "sea_history", "sea_slam_events"),
            figures=(
                "results/figures/seastate_{sea_state}_exceedance.png",
                "results/figures/seastate_{sea_state}_slam_rates.png",
                "results/figures/seastate_{sea_state}_largest_slam.png",
            ),
            keys=("sea_states", "ship.name", "ship.length_m"),
        ),
    ]
}


# --------------------------------------------------------------------------- parameters
def _get(config: Mapping, key: str):
    node = config
    for part in key.split("."):
        node = node[part]
    return node


def _job(name: str) -> Stage | Plot:
    return STAGES[name] if name in STAGES else PLOTS[name]


def stage_params(config: Mapping, name: str) -> dict:
    """The config keys stage (or plot) ``name`` reads, as a nested dict ``{section: {key: value}}``.

    Only these reach the stage, so a stage can neither read nor rerun for any other key.
    """
    out: dict = {}
    for key in _job(name).keys:
        section, _, leaf = key.partition(".")
        if leaf:
            out.setdefault(section, {})[leaf] = _get(config, key)
        elif isinstance(config[section], dict):
            out[section] = dict(config[section])
        else:  # a list (the sea states)
            out[section] = [dict(v) if isinstance(v, dict) else v for v in config[section]]
    if getattr(_job(name), "variant_inputs", ()):
        out.setdefault(name, {})["variants"] = variant_sources(config, _job(name).variant_inputs)
    return out


def params_json(config: Mapping, name: str) -> str:
    """:func:`stage_params` as canonical JSON (sorted keys): the rule's params, compared for reruns."""
    return json.dumps(stage_params(config, name), sort_keys=True)


def input_files(config: Mapping, name: str) -> list[str]:
    """The files named in the config that stage ``name`` reads (the embedded S175 offsets if none),
    and the package data files it reads."""
    from twostep.config import offsets_file

    out = []
    for key in _job(name).files:
        path = offsets_file(config) if key == "ship.offsets_csv" else _get(config, key)
        if path is not None:
            out.append(str(path))
    package = Path(__file__).resolve().parents[1]
    return out + [str(package / "data" / f) for f in _job(name).data]


def code_files(name: str) -> list[str]:
    """Source files of stage or plot ``name``: its module and every twostep module it imports.

    The imports are found by reading the sources (:func:`twostep_imports`), not by importing them,
    so that the Snakefile stays cheap to parse; a change in any of these files reruns the stage.
    """
    return sorted(str(p) for p in twostep_imports(_job(name).module).values())


def chain_code_files(names) -> list[str]:
    """The source files a chain of stages runs on (``python -m twostep.stages``, a variant's job)."""
    files = {p for n in names for p in code_files(n)}
    files.update(str(p) for p in twostep_imports("twostep.stages.__main__").values())
    return sorted(files)


@functools.lru_cache(maxsize=None)
def _source(module: str) -> Path | None:
    """The source file of a twostep module from its dotted name, found on disk (nothing imported)."""
    root = Path(__file__).resolve().parents[1]  # the twostep package
    parts = module.split(".")[1:]
    base = root.joinpath(*parts)
    for candidate in (base.with_suffix(".py"), base / "__init__.py"):
        if candidate.is_file():
            return candidate
    return None


def twostep_imports(module: str, _seen: dict | None = None) -> dict[str, Path]:
    """``module`` and every ``twostep`` module it imports, directly or through others (with the
    ``__init__`` of every package on the way), as name -> source file, read with :mod:`ast`."""
    seen = {} if _seen is None else _seen
    path = _source(module)
    if module in seen or path is None:
        return seen
    seen[module] = path
    parts = module.split(".")
    for i in range(1, len(parts)):  # importing a.b.c runs a and a.b first
        twostep_imports(".".join(parts[:i]), seen)
    for n in _imported_names(path):
        twostep_imports(n, seen)
    return seen


_IMPORT = re.compile(r"^\s*(?:from\s+(twostep[\w.]*)\s+import\s+(\([^)]*\)|[^\n]*)|import\s+(twostep[\w.]*))", re.M)


@functools.lru_cache(maxsize=None)
def _imported_names(path: Path) -> tuple[str, ...]:
    """The ``twostep`` names a source file imports (``from a import b, c`` gives a, a.b, a.c),
    found by a regular expression over its lines (twenty times faster than parsing it)."""
    names = []
    for module, what, plain in _IMPORT.findall(path.read_text()):
        if plain:
            names.append(plain)
            continue
        names.append(module)
        for item in what.strip("() \n").replace("\n", " ").split(","):
            item = item.split("#")[0].strip().split(" as ")[0].strip()
            if item:
                names.append(f"{module}.{item}")
    return tuple(names)


def table_enabled(key: str, config: Mapping) -> bool:
    """Whether table ``key`` is written under ``config`` (tables with an ``option`` need ``output.<option>``)."""
    option = TABLES[key].option
    return option is None or bool(config.get("output", {}).get(option, False))


# --------------------------------------------------------------------------- paths
@dataclass(frozen=True)
class Paths:
    """Where a stage finds its input tables and puts its output tables.

    Every table lies at ``root / TABLES[key].path`` (``{case}`` filled in), a method variant's
    under ``root / results/variants/<variant>/`` (:func:`table_path`) but for the ``reused``
    tables, read from the base run; ``inputs`` maps a table key to another root to read it from.
    """

    root: Path = Path(".")
    inputs: Mapping[str, Path] = field(default_factory=dict)
    variant: str | None = None
    reused: frozenset = frozenset()

    def output(self, key: str, case: str | None = None) -> Path:
        return Path(self.root) / table_path(key, case, self.variant)

    def input(self, key: str, case: str | None = None) -> Path:
        return Path(self.inputs.get(key, self.root)) / table_path(key, case, None if key in self.reused else self.variant)


def placeholder(template: str) -> str | None:
    """The :data:`PLACEHOLDERS` name in a path template (``case`` for ``results/cases/{case}/...``), or None."""
    return next((p for p in PLACEHOLDERS if "{" + p + "}" in template), None)


def _relative(key: str, case: str | None) -> str:
    path = TABLES[key].path
    name = placeholder(path)
    if name is not None:
        if case is None:
            raise ValueError(f"table {key!r} is per {name}: a {name} id is needed")
        return path.replace("{" + name + "}", case)
    return path


def expand_cases(template: str, cases, ids: Mapping | None = None) -> list[str]:
    """``template`` for every id of its placeholder: the case ids ``cases`` for ``{case}``, the ids of
    ``ids[name]`` for another placeholder ``{name}`` (:data:`PLACEHOLDERS`); ``template`` alone if it
    holds none."""
    name = placeholder(template)
    if name is None:
        return [template]
    values = cases if name == "case" else (ids or {}).get(name, [])
    return [template.replace("{" + name + "}", v) for v in values]


def unit_ids(config: Mapping, name: str, ids) -> dict[str, list[str]]:
    """The ids every placeholder of stage or plot ``name``'s tables takes in a job on ``ids``: a
    per-realization stage's realization ids are ``ids`` and its sea states theirs; otherwise ``ids``
    are case ids and the realizations and sea states those of the config."""
    from twostep.config import realizations, sea_states

    job = _job(name)
    if job.per_case and getattr(job, "unit", "case") == "realization":
        every = realizations(config)
        return {"case": [], "realization": list(ids), "sea_state": list(dict.fromkeys(every[r]["sea_state"] for r in ids))}
    return {"case": list(ids), "realization": list(realizations(config)), "sea_state": list(sea_states(config))}


def job_cases(config: Mapping, name: str) -> dict[str, dict]:
    """Every id stage or plot ``name`` runs on, with its parameters: the realizations of a
    per-realization stage (:func:`twostep.config.realizations`), else the wave cases."""
    from twostep.config import cases, realizations

    job = _job(name)
    return realizations(config) if job.per_case and getattr(job, "unit", "case") == "realization" else cases(config)


def job_ids(config: Mapping, name: str) -> list[str]:
    """The ids of :func:`job_cases`, in config order."""
    return list(job_cases(config, name))


def stage_tables(name: str, config: Mapping, cases, which: str, *, variant: str | None = None,
                 reused: frozenset = frozenset()) -> list[str]:
    """Relative paths of the ``inputs`` or ``outputs`` of stage ``name`` for the case ids ``cases``:
    the base run's, or method variant ``variant``'s (its inputs in ``reused`` the base's)."""
    keys = [k for k in getattr(_job(name), which) if table_enabled(k, config)]
    ids = unit_ids(config, name, cases)
    out = [p for k in keys for p in expand_cases(table_path(k, None, None if k in reused else variant), ids["case"], ids)]
    if which == "inputs" and getattr(_job(name), "variant_inputs", ()):  # the base's and every variant's
        for templates in stage_params(config, name)[name]["variants"].values():
            out += [p for t in templates.values() for p in expand_cases(t, cases)]
    return list(dict.fromkeys(out))


# --------------------------------------------------------------------------- method variants
#: Stages run for the base alone, never for a method variant: the comparison with the study, the
#: run's summary, the stiffness scan (a sensitivity of its own), the ensemble and the sea states.
BASE_ONLY = ("benchmark", "summary", "stiffness_scan", "ensemble", "sea_realization", "sea_statistics")


def table_path(key: str, case: str | None = None, variant: str | None = None) -> str:
    """Path of table ``key`` below the root: ``results/...`` for the base, ``results/variants/<variant>/...``
    for a method variant (``{case}`` left in if ``case`` is None)."""
    path = TABLES[key].path if case is None else _relative(key, case)
    return path if variant is None else f"results/variants/{variant}/{path.removeprefix('results/')}"


def variant_layout(config: Mapping, name: str) -> tuple[tuple[str, ...], frozenset]:
    """What method variant ``name`` of ``config`` recomputes: the stages whose parameters or files
    differ from the base's, or that read a table of such a stage (in registry order), and the
    table keys it reads from the base run instead (the outputs of every other stage)."""
    from twostep.config import variant_config

    own: list[str] = []
    made_by: dict[str, str] = {}
    vcfg = variant_config(config, name)
    for s, stage in STAGES.items():
        if s in BASE_ONLY:
            continue
        upstream = any(made_by.get(k) in own for k in stage.inputs)
        if upstream or stage_params(vcfg, s) != stage_params(config, s) or input_files(vcfg, s) != input_files(config, s):
            own.append(s)
        made_by.update({k: s for k in stage.outputs})
    reused = frozenset(k for k, s in made_by.items() if s not in own)
    return tuple(own), reused


def variant_sources(config: Mapping, keys) -> dict[str, dict[str, str]]:
    """For the base (``base``, first) and every variant: table key -> its path template (``{case}``
    left in) for the tables ``keys``, where that variant's run has them."""
    from twostep.config import BASE_VARIANT

    out = {BASE_VARIANT: {k: table_path(k) for k in keys}}
    for v in config.get("variants", {}):
        _, reused = variant_layout(config, v)
        out[v] = {k: table_path(k, None, None if k in reused else v) for k in keys}
    return out


def case_values(case: Mapping) -> dict[str, float]:
    """The ``case`` table (quantity, value, unit columns) as quantity -> value."""
    return {str(q): float(v) for q, v in zip(case["quantity"], case["value"])}


def case_scalars(paths: Paths, case_id: str) -> dict[str, float]:
    """The ``case.csv`` of a case (written by the linear stage) as quantity -> value."""
    from twostep import io

    return case_values(io.read_table(paths.input("case", case_id), "case"))


def case_histories(paths: Paths, case_id: str):
    """The case's scalars and its ``linear`` and ``whipping`` histories, checked to hold the
    samples of ``case.csv``: ``(scalars, linear, whipping)``."""
    from twostep import io

    sc = case_scalars(paths, case_id)
    linear = io.read_table(paths.input("linear", case_id), "linear")
    whip = io.read_table(paths.input("whipping", case_id), "whipping")
    n = int(sc["n_samples"])
    if linear.n_rows != n or whip.n_rows != n:
        raise ValueError(f"case {case_id}: linear.csv has {linear.n_rows} and whipping.csv {whip.n_rows} samples; case.csv {n}")
    return sc, linear, whip


# --------------------------------------------------------------------------- running
def run_stage(
    name: str,
    params: Mapping,
    paths: Paths,
    cases: Mapping[str, Mapping] | None = None,
    *,
    log_dir: str | Path | None = None,
) -> None:
    """Run stage ``name`` with ``params`` (:func:`stage_params`) on ``cases`` (id -> case parameters).

    A per-case stage runs ``run_case`` for every case, logging each to ``log_dir/<case>.log``; the
    other stages run ``run`` once, logging to ``log_dir/<name>.log``.
    """
    from twostep.log import setup_logging

    module = importlib.import_module(_job(name).module)
    logs = Path(log_dir) if log_dir is not None else None
    if logs is not None:
        logs.mkdir(parents=True, exist_ok=True)
    if name in STAGES and STAGES[name].per_case:
        for case_id, case in (cases or {}).items():
            if logs is not None:  # a realization's log lies in a folder of its sea state
                (logs / f"{case_id}.log").parent.mkdir(parents=True, exist_ok=True)
            setup_logging(logs / f"{case_id}.log" if logs else None)
            logging.getLogger(STAGES[name].module).info("stage %s, case %s", name, case_id)
            module.run_case(params, paths, case_id, case)
    else:
        setup_logging(logs / f"{name}.log" if logs else None)
        module.run(params, paths, dict(cases or {}))


def figure_paths(name: str, cases, config: Mapping | None = None) -> list[str]:
    """The figures plot ``name`` draws for the case ids ``cases`` (and the sea states of ``config``)."""
    ids = unit_ids(config, name, cases) if config is not None else None
    return [p for f in PLOTS[name].figures for p in expand_cases(f, cases, ids)]


def main(name: str, argv: list[str] | None = None) -> int:
    """Command line of stage or plot ``name`` (``python -m twostep.stages.<name>``, ``python -m twostep.plots.<name>``)."""
    import argparse

    ap = argparse.ArgumentParser(prog=f"python -m {_job(name).module}", description=f"Run {name} of twostep.")
    src = ap.add_mutually_exclusive_group(required=True)
    src.add_argument("--config", help="config.yaml of the run (validated, defaults filled in)")
    src.add_argument("--params", help="the stage's parameters as JSON (what the Snakemake rule passes)")
    ap.add_argument("--cases", nargs="*", default=None, help="case ids (default: every case of the config)")
    ap.add_argument("--cases-json", default=None, help="case id -> case parameters, as JSON")
    ap.add_argument("--root", default=".", help="working directory holding results/ (default: .)")
    ap.add_argument("--log-dir", default=None, help="folder of the log files (default: the console only)")
    ap.add_argument("--variant", default=None, help="method variant: write under results/variants/<variant>/")
    ap.add_argument("--reused", default="", help="with --variant: the table keys read from the base run, comma-separated")
    args = ap.parse_args(argv)
    if args.config:
        from twostep.config import load_config

        config = load_config(args.config)
        params = stage_params(config, name)
        all_cases = job_cases(config, name)
    else:
        params = json.loads(args.params)
        all_cases = json.loads(args.cases_json) if args.cases_json else {}
    if args.cases is not None:
        unknown = [c for c in args.cases if c not in all_cases]
        if unknown:
            ap.error(f"--cases: unknown case(s) {unknown}; expected some of {list(all_cases)}")
        all_cases = {c: all_cases[c] for c in args.cases}
    reused = frozenset(k for k in args.reused.split(",") if k)
    run_stage(name, params, Paths(Path(args.root), variant=args.variant, reused=reused), all_cases, log_dir=args.log_dir)
    return 0
