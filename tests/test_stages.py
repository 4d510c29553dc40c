"""The stage registry: what each rule gets from it (params, code inputs, tables)."""

from __future__ import annotations

from pathlib import Path

from conftest import s175_config
from twostep.stages import PLOTS, STAGES, code_files, stage_params, stage_tables


def test_every_module_a_stage_imports_is_a_code_input():
    """A change in io.py, config.py or the package's __init__.py (GRAVITY_M_S2) reruns every stage;
    a change in a physics module reruns the stages that import it, directly or not."""
    for name in [*STAGES, *PLOTS]:
        files = {Path(f).name for f in code_files(name)}
        assert {"__init__.py", "io.py", "config.py", "tables.py"} <= files, name
    assert {"whipping.py", "strip.py", "strips.py", "superpose.py"} <= {Path(f).name for f in code_files("whipping")}
    assert "slamming.py" not in {Path(f).name for f in code_files("whipping")}
    assert {"mapping.py", "multipole.py", "impact.py"} <= {Path(f).name for f in code_files("hydro")}


def test_params_are_exactly_the_keys_a_stage_reads():
    cfg = s175_config()
    assert "time_step_s" not in stage_params(cfg, "transfer_functions")["linear"]
    assert "whipping" not in stage_params(cfg, "modes")
    assert stage_params(cfg, "whipping")["whipping"] == cfg["whipping"]
    assert stage_params(cfg, "superpose") == {}


def test_optional_tables_follow_the_output_option():
    cfg = s175_config()
    off = stage_tables("linear", cfg, ["wl1.00_h20"], "outputs")
    cfg["output"]["strip_histories"] = True
    on = stage_tables("linear", cfg, ["wl1.00_h20"], "outputs")
    assert set(on) - set(off) == {"results/cases/wl1.00_h20/relative_motion.csv.gz"}
