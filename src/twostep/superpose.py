"""Superposition of the wave-frequency and whipping responses, double amplitudes and envelopes.

The two-step total is the linear (wave-frequency) response of step 1 plus the whipping
response of step 2 on the same time axis. Double amplitudes and the hogging and sagging peaks
are taken over the last encounter period of the record (the steady cycle: with the periodic
whipping state every cycle is the same; from rest, the last is the most developed).

Motions (pitch, relative motions) are those of step 1: the two-step method does not feed the
slam forces back into the rigid-body motions. Accelerations at the FP and AP add the
acceleration of the whipping modes (elastic vibration and the rigid inertia relief).
"""

from __future__ import annotations

import numpy as np

from twostep.quantities import ITEMS, STATION_KEYS, VBM_STATIONS


def last_period(t_s: np.ndarray, period_s: float) -> np.ndarray:
    """Boolean mask of the samples in the last encounter period of the record."""
    return t_s >= t_s[-1] - period_s * (1 - 1e-9)


def double_amplitude(values: np.ndarray) -> float:
    """Maximum minus minimum."""
    return float(np.max(values) - np.min(values))


def summary_rows(linear_items: dict, linear: dict, total: dict, acc_two_step: dict, mask: np.ndarray) -> list[tuple]:
    """Rows (item, linear, two_step, unit) of the ``summary`` table.

    Parameters
    ----------
    linear_items : dict
        Item -> double amplitude of the linear response (the ``summary_linear`` table).
    linear : dict
        Columns of the ``linear`` time histories (``acceleration_fp_m_s2``, ``acceleration_ap_m_s2``).
    total : dict
        Columns of the ``total`` table (``vbm_ss5_linear_knm``, ``vbm_ss5_total_knm``, ...).
    acc_two_step : dict
        ``VaFP``, ``VaAP`` -> acceleration of the whipping modes at the FP and AP [m/s^2].
    mask : ndarray of bool
        Samples of the steady cycle (:func:`last_period`).

    Returns
    -------
    list of tuple
        Table 3 items, linear and two-step, and the hogging and sagging peaks of the moments.
    """
    rows = []
    for item in ("PITCH", "RwFP", "RwAP"):
        rows.append((item, linear_items[item], linear_items[item], ITEMS[item]))
    for item, col in (("VaFP", "acceleration_fp_m_s2"), ("VaAP", "acceleration_ap_m_s2")):
        two = double_amplitude((linear[col] + acc_two_step[item])[mask])
        rows.append((item, linear_items[item], two, ITEMS[item]))
    for item, station in VBM_STATIONS.items():
        key = STATION_KEYS[station]
        tot = total[f"vbm_{key}_total_knm"][mask]
        lin_v = total[f"vbm_{key}_linear_knm"][mask]
        rows.append((item, linear_items[item], double_amplitude(tot), ITEMS[item]))
        rows.append((f"{item}_hogging", max(lin_v.max(), 0.0), max(tot.max(), 0.0), ITEMS[item]))
        rows.append((f"{item}_sagging", max(-lin_v.min(), 0.0), max(-tot.min(), 0.0), ITEMS[item]))
    return rows


def envelope(linear_cut_knm: np.ndarray, whipping_cut_knm: np.ndarray) -> dict[str, np.ndarray]:
    """Largest hogging and sagging moment at every cut over the steady cycle, linear and total.

    Parameters
    ----------
    linear_cut_knm, whipping_cut_knm : ndarray, shape (n_cut, n_t)
        Wave-frequency and whipping moment at the cuts over the steady cycle [kN m].

    Returns
    -------
    dict
        ``hogging_linear_knm``, ``sagging_linear_knm``, ``hogging_total_knm``,
        ``sagging_total_knm`` (n_cut,), positive magnitudes [kN m].
    """
    tot = linear_cut_knm + whipping_cut_knm
    return {
        "hogging_linear_knm": np.maximum(linear_cut_knm.max(axis=1), 0.0),
        "sagging_linear_knm": np.maximum(-linear_cut_knm.min(axis=1), 0.0),
        "hogging_total_knm": np.maximum(tot.max(axis=1), 0.0),
        "sagging_total_knm": np.maximum(-tot.min(axis=1), 0.0),
    }
