"""Comparison with Table 3 of the 1999 comparative study (Watanabe & Guedes Soares 1999).

The study tabulates double amplitudes of pitch, relative motions, accelerations and vertical
bending moments of the S175 at Fn 0.25 in regular head waves from six organisations' non-linear
codes (A-E with an elastic hull, F and B* rigid) and a linear strip method (``Linear``). Its
VBM column is printed as kN m, but its magnitudes are about g times smaller than a linear strip
theory gives in kN m: :func:`infer_vbm_unit` decides from our own linear VBM which unit the
printed numbers are in, and every study VBM is converted to kN m with that unit before it is
compared.

References
----------
.. [1] Watanabe, I., Guedes Soares, C., 1999. Comparative study on the time-domain analysis of
   non-linear ship motions and loads. Marine Structures 12(3), 153-170, Table 3.
"""

from __future__ import annotations

import logging

import numpy as np
import pandas as pd

from twostep.quantities import ITEMS as _ITEMS
from twostep.quantities import KN_PER_TF

log = logging.getLogger(__name__)

ITEMS = list(_ITEMS)
ELASTIC = ["A", "B", "C", "D", "E"]
PROGRAMS = ["A", "B", "C", "D", "E", "F", "B*", "Linear"]


def study_table(raw: pd.DataFrame) -> pd.DataFrame:
    """Table 3 (the package's ``data/watanabe1999_table3.csv``, long format) with a numeric
    ``wavelength_over_height`` (``1/30`` -> 30)."""
    df = raw.copy()
    df["wavelength_over_height"] = df["waveheight_over_wavelength"].map(lambda s: float(s.split("/")[1]))
    return df


def infer_vbm_unit(ratios: np.ndarray) -> tuple[str, float, str]:
    """Unit of the study's VBM numbers from the ratios (our linear VBM in kN m) / (study's Linear VBM).

    Returns
    -------
    unit : {"kN m", "tf m"}
        The unit whose factor (1 or 9.80665) is nearer, on a log scale, to the median ratio.
    factor : float
        kN m per printed unit.
    reason : str
        One sentence with the median ratio, for the benchmark output.
    """
    ratios = np.asarray(ratios, float)
    ratios = ratios[np.isfinite(ratios) & (ratios > 0)]
    if ratios.size == 0:
        return "kN m", 1.0, "no linear VBM to compare with: the printed unit kN m is assumed"
    med = float(np.median(ratios))
    tf = abs(np.log(med / KN_PER_TF)) < abs(np.log(med))
    unit, factor = ("tf m", KN_PER_TF) if tf else ("kN m", 1.0)
    reason = (
        f"our linear VBM in kN m is {med:.2f} times the study's Linear VBM (median over "
        f"{ratios.size} values at lambda/L = 1 and 2), nearer to {factor:g} than to "
        f"{KN_PER_TF if not tf else 1:g}: the printed values are in {unit}"
    )
    return unit, factor, reason


def compare(summaries: dict[str, pd.DataFrame], cases: dict[str, dict], study: pd.DataFrame) -> tuple[pd.DataFrame, dict]:
    """Our summaries beside the study's Table 3.

    Parameters
    ----------
    study : DataFrame
        The study's Table 3 (:func:`study_table`).
    summaries : dict
        case id -> summary table (``item, linear, two_step, unit``), VBM in kN m.
    cases : dict
        case id -> case parameters (``wavelength_over_length``, ``wavelength_over_height``).

    Returns
    -------
    table : DataFrame
        One row per case and Table 3 item that the study has: our linear and two-step values,
        the study's programs (VBM converted to kN m), our ratio to the study's Linear value, the
        elastic scatter (min, max of A-E) and where our two-step value falls against it.
    unit : dict
        ``unit``, ``factor`` and ``reason`` of the VBM unit inference.
    """
    ref = study
    rows = []
    for cid, case in cases.items():
        sel = ref[
            np.isclose(ref.wavelength_over_L, case["wavelength_over_length"])
            & np.isclose(ref.wavelength_over_height, case["wavelength_over_height"])
        ]
        if sel.empty:
            continue
        ours = summaries[cid].set_index("item")
        for item in ITEMS:
            study = sel[sel["item"] == item].set_index("program")["double_amplitude"]
            if study.empty or item not in ours.index:
                continue
            rows.append(
                {
                    "case": cid,
                    "wavelength_over_length": case["wavelength_over_length"],
                    "wavelength_over_height": case["wavelength_over_height"],
                    "item": item,
                    "unit": ours.loc[item, "unit"],
                    "ours_linear": float(ours.loc[item, "linear"]),
                    "ours_two_step": float(ours.loc[item, "two_step"]),
                    **{f"study_{p}": float(study.get(p, np.nan)) for p in PROGRAMS},
                }
            )
    table = pd.DataFrame(rows)
    if table.empty:
        return table, {"unit": "kN m", "factor": 1.0, "reason": "no case of the study is configured"}
    vbm = table["item"].str.startswith("VBM")
    main = vbm & table["wavelength_over_length"].isin([1.0, 2.0])
    unit, factor, reason = infer_vbm_unit(table.loc[main, "ours_linear"] / table.loc[main, "study_Linear"])
    log.info("VBM unit of the study: %s", reason)
    for p in PROGRAMS:
        table.loc[vbm, f"study_{p}"] *= factor
    study_cols = [f"study_{p}" for p in ELASTIC]
    table["ratio_linear"] = table["ours_linear"] / table["study_Linear"]
    table["elastic_min"] = table[study_cols].min(axis=1)
    table["elastic_max"] = table[study_cols].max(axis=1)
    table["two_step_vs_elastic"] = np.select(
        [table["ours_two_step"] < table["elastic_min"], table["ours_two_step"] > table["elastic_max"]],
        ["below", "above"],
        default="within",
    )
    table["vbm_unit_of_study"] = np.where(vbm, unit, "")
    return table, {"unit": unit, "factor": factor, "reason": reason}
