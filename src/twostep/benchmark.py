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

from twostep.quantities import ITEMS as _ITEMS
from twostep.quantities import KN_PER_TF

log = logging.getLogger(__name__)

ITEMS = list(_ITEMS)
ELASTIC = ["A", "B", "C", "D", "E"]
PROGRAMS = ["A", "B", "C", "D", "E", "F", "B*", "Linear"]


def study_table(rows) -> list[dict]:
    """Table 3 (the package's ``data/watanabe1999_table3.csv``) as rows with a numeric
    ``wavelength_over_height`` (``1/30`` -> 30) and ``double_amplitude``.

    Parameters
    ----------
    rows : iterable of dict
        The file's rows (``csv.DictReader``): wavelength_over_L, waveheight_over_wavelength, item,
        program, double_amplitude.
    """
    out = []
    for r in rows:
        out.append({
            "wavelength_over_length": float(r["wavelength_over_L"]),
            "wavelength_over_height": float(str(r["waveheight_over_wavelength"]).split("/")[1]),
            "item": r["item"],
            "program": r["program"],
            "double_amplitude": float(r["double_amplitude"]),
        })
    return out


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


def compare(summaries: dict[str, dict], cases: dict[str, dict], study: list[dict]) -> tuple[dict, dict]:
    """Our summaries beside the study's Table 3.

    Parameters
    ----------
    summaries : dict
        case id -> summary table (columns ``item, linear, two_step, unit``), VBM in kN m.
    cases : dict
        case id -> case parameters (``wavelength_over_length``, ``wavelength_over_height``).
    study : list of dict
        The study's Table 3 (:func:`study_table`).

    Returns
    -------
    table : dict
        Column -> list, one row per case and Table 3 item that the study has: our linear and
        two-step values, the study's programs (VBM converted to kN m), our ratio to the study's
        Linear value, the elastic scatter (min, max of A-E) and where our two-step value falls
        against it (the columns of the ``table3`` table).
    unit : dict
        ``unit``, ``factor`` and ``reason`` of the VBM unit inference.
    """
    rows = []
    for cid, case in cases.items():
        sel = [r for r in study if np.isclose(r["wavelength_over_length"], case["wavelength_over_length"])
               and np.isclose(r["wavelength_over_height"], case["wavelength_over_height"])]
        ours = {str(i): (float(a), float(b), str(u)) for i, a, b, u in zip(*(summaries[cid][c] for c in ("item", "linear", "two_step", "unit")))}
        for item in ITEMS:
            values = {r["program"]: r["double_amplitude"] for r in sel if r["item"] == item}
            if not values or item not in ours:
                continue
            lin, two, unit = ours[item]
            rows.append({"case": cid, "wavelength_over_length": case["wavelength_over_length"],
                         "wavelength_over_height": case["wavelength_over_height"], "item": item, "unit": unit,
                         "ours_linear": lin, "ours_two_step": two,
                         **{f"study_{p}": float(values.get(p, np.nan)) for p in PROGRAMS}})
    if not rows:
        return {}, {"unit": "kN m", "factor": 1.0, "reason": "no case of the study is configured"}
    vbm = np.array([r["item"].startswith("VBM") for r in rows])
    main = vbm & np.isin([r["wavelength_over_length"] for r in rows], [1.0, 2.0])
    col = {k: np.array([r[k] for r in rows]) for k in rows[0]}
    unit, factor, reason = infer_vbm_unit(col["ours_linear"][main] / col["study_Linear"][main])
    log.info("VBM unit of the study: %s", reason)
    for p in PROGRAMS:
        col[f"study_{p}"] = np.where(vbm, col[f"study_{p}"] * factor, col[f"study_{p}"])
    elastic = np.array([col[f"study_{p}"] for p in ELASTIC])
    col["ratio_linear"] = col["ours_linear"] / col["study_Linear"]
    col["elastic_min"] = np.nanmin(elastic, axis=0)
    col["elastic_max"] = np.nanmax(elastic, axis=0)
    col["two_step_vs_elastic"] = np.select(
        [col["ours_two_step"] < col["elastic_min"], col["ours_two_step"] > col["elastic_max"]], ["below", "above"], default="within"
    ).astype(object)
    col["vbm_unit_of_study"] = np.where(vbm, unit, "").astype(object)
    return col, {"unit": unit, "factor": factor, "reason": reason}
