"""Stage ``linear`` (per case): the linear response of one regular-wave case.

Reads the transfer functions and the strips, takes the case's complex amplitudes from the table
(:func:`twostep.response.case_response`) and writes

- ``linear``: the time histories of the Table 3 quantities over ``linear.n_periods`` encounter
  periods, t = 0 where pitch crosses zero bow-up;
- ``summary_linear``: their double amplitudes (:func:`twostep.response.double_amplitudes`);
- ``case``: the wave, the encounter frequency, the phase origin and the time axis;
- ``response``: the complex amplitudes step 2 needs (relative motion and velocity of the forebody
  strips, the bending moment at every cut), from which :func:`twostep.response.harmonic_history`
  rebuilds any history of this case bit for bit;
- ``relative_motion``: those strip histories themselves, only with ``output.strip_histories``.

No pandas: this runs once per case.
"""

from __future__ import annotations

import logging
from typing import Mapping

import numpy as np

from twostep import config as _config
from twostep import io
from twostep.quantities import ITEMS, STATION_KEYS
from twostep.response import (
    CaseResponse,
    case_response,
    double_amplitudes,
    harmonic_history,
    phase_origin,
    sample_count,
    tabulated_positions,
    time_axis,
    transfer_function,
)
from twostep.stages import Paths, main, table_enabled

log = logging.getLogger(__name__)

#: Units of the amplitudes of the response table.
RESPONSE_UNITS = {"relative_motion": "m/m", "relative_velocity": "m/s/m", "bending_moment": "N m/m"}


def case_table(resp: CaseResponse, *, time_step_s: float, n_samples: int) -> io.Columns:
    """The ``case`` table: the wave, its encounter frequency, the phase origin and the time axis."""
    rows = [
        ("wavelength_m", resp.wavelength_m, "m"),
        ("wave_height_m", resp.height_m, "m"),
        ("wave_amplitude_m", resp.wave_amplitude_m, "m"),
        ("wave_number_rad_m", resp.wave_number_rad_m, "rad/m"),
        ("omega_rad_s", resp.omega_rad_s, "rad/s"),
        ("encounter_omega_rad_s", resp.omega_e_rad_s, "rad/s"),
        ("encounter_period_s", 2 * np.pi / resp.omega_e_rad_s, "s"),
        ("phase_origin_rad", phase_origin(resp.pitch), "rad"),
        ("time_step_s", float(time_step_s), "s"),
        ("n_samples", float(n_samples), "-"),
    ]
    return io.Columns(
        quantity=np.array([r[0] for r in rows], dtype=object),
        value=np.array([r[1] for r in rows], dtype=float),
        unit=np.array([r[2] for r in rows], dtype=object),
    )


def bow_strips(strip_ids, strip_x_m, length_m: float) -> tuple[np.ndarray, np.ndarray]:
    """Strip numbers and centres [m] of the strips with x_m >= 0.5 L (the forebody range of step 2)."""
    xs = np.asarray(strip_x_m, float)
    ids = np.asarray(strip_ids)
    bow = xs >= 0.5 * length_m - 1e-9
    return ids[bow], xs[bow]


def response_table(resp: CaseResponse, bow_ids, bow_x_m, cuts_m, moment) -> io.Columns:
    """The ``response`` table: relative motion and velocity at the bow strips, bending moment at the cuts."""
    blocks = [
        ("relative_motion", np.asarray(bow_ids, int), bow_x_m, resp.relative_motion(bow_x_m)),
        ("relative_velocity", np.asarray(bow_ids, int), bow_x_m, resp.relative_velocity(bow_x_m)),
        ("bending_moment", np.full(len(cuts_m), -1), cuts_m, np.asarray(moment, complex)),
    ]
    return io.Columns(
        quantity=np.concatenate([np.full(len(b[2]), b[0], dtype=object) for b in blocks]),
        strip=np.concatenate([b[1] for b in blocks]),
        x_m=np.concatenate([np.asarray(b[2], float) for b in blocks]),
        real=np.concatenate([b[3].real for b in blocks]),
        imag=np.concatenate([b[3].imag for b in blocks]),
        unit=np.concatenate([np.full(len(b[2]), RESPONSE_UNITS[b[0]], dtype=object) for b in blocks]),
    )


def linear_table(resp: CaseResponse, t_s: np.ndarray) -> io.Columns:
    """The ``linear`` table: the time histories of the wave, the motions and the bending moments."""
    L = resp.length_m
    A, we, th0 = resp.wave_amplitude_m, resp.omega_e_rad_s, phase_origin(resp.pitch)

    def hist(c):
        return harmonic_history(c, A, we, th0, t_s)

    x_fp, x_mid, x_ap = L, 0.5 * L, 0.0
    cols = io.Columns(
        t_s=t_s,
        wave_fp_m=hist(resp.wave(x_fp)),
        wave_ss5_m=hist(resp.wave(x_mid)),
        wave_ap_m=hist(resp.wave(x_ap)),
        heave_m=hist(resp.heave),
        pitch_deg=np.degrees(hist(resp.pitch)),
        relative_motion_fp_m=hist(resp.relative_motion(x_fp)),
        relative_motion_ap_m=hist(resp.relative_motion(x_ap)),
        acceleration_fp_m_s2=hist(resp.acceleration(x_fp)),
        acceleration_ss5_m_s2=hist(resp.acceleration(x_mid)),
        acceleration_ap_m_s2=hist(resp.acceleration(x_ap)),
    )
    for name, key in STATION_KEYS.items():
        cols[f"vbm_{key}_knm"] = hist(resp.vbm[name]) / 1e3
    return cols


def strip_histories(resp: CaseResponse, bow_ids, bow_x_m, t_s: np.ndarray) -> io.Columns:
    """The ``relative_motion`` table: relative motion and velocity histories of the bow strips (long)."""
    A, we, th0 = resp.wave_amplitude_m, resp.omega_e_rad_s, phase_origin(resp.pitch)
    r = harmonic_history(resp.relative_motion(bow_x_m), A, we, th0, t_s)  # (n_bow, n_t)
    v = harmonic_history(resp.relative_velocity(bow_x_m), A, we, th0, t_s)
    return io.Columns(
        t_s=np.tile(t_s, len(bow_x_m)),
        strip=np.repeat(bow_ids, t_s.size),
        x_m=np.repeat(bow_x_m, t_s.size),
        relative_motion_m=r.ravel(),
        relative_velocity_m_s=v.ravel(),
    )


def summary_table(resp: CaseResponse) -> io.Columns:
    """The ``summary_linear`` table: the Table 3 double amplitudes."""
    da = double_amplitudes(resp)
    return io.Columns(
        item=np.array(list(da), dtype=object),
        linear=np.array(list(da.values()), dtype=float),
        unit=np.array([ITEMS[i] for i in da], dtype=object),
    )


def run_case(params: Mapping, paths: Paths, case_id: str, case: Mapping) -> None:
    """The linear stage of one wave case (module docstring).

    Parameters
    ----------
    params : mapping
        ``linear.time_step_s`` [s], ``linear.n_periods``, ``ship.length_m`` [m],
        ``speed.froude_number`` and ``output.strip_histories``.
    paths : Paths
        Inputs ``transfer_functions`` and ``sections``; outputs ``linear``, ``summary_linear``,
        ``case``, ``response`` and (with ``output.strip_histories``) ``relative_motion``.
    case_id : str
        The case id (``wl1.00_h30``).
    case : mapping
        The case of :func:`twostep.config.cases`: wavelength_over_length, height_m, ...
    """
    for key in ("wavelength_over_length", "height_m"):
        if key not in case:
            raise ValueError(f"case parameters: missing {key!r}; expected those of twostep.config.cases")
    L = float(params["ship"]["length_m"])
    ratio = float(case["wavelength_over_length"])
    tf = io.read_table(paths.input("transfer_functions"), "transfer_functions")
    sections = io.read_table(paths.input("sections"), "sections")
    resp = case_response(tf, wavelength_over_length=ratio, height_m=float(case["height_m"]), length_m=L,
                         speed_m_s=_config.ship_speed(params))
    dt = float(params["linear"]["time_step_s"])
    n = sample_count(resp.omega_e_rad_s, int(params["linear"]["n_periods"]), dt)
    t = time_axis(n, dt)
    ids, xs = bow_strips(sections["strip"], sections["x_m"], L)
    cuts = tabulated_positions(tf, ratio, "bending_moment")
    tables = {
        "linear": (linear_table(resp, t), paths.output("linear", case_id)),
        "summary_linear": (summary_table(resp), paths.output("summary_linear", case_id)),
        "case": (case_table(resp, time_step_s=dt, n_samples=n), paths.output("case", case_id)),
        "response": (response_table(resp, ids, xs, cuts, transfer_function(tf, ratio, "bending_moment", cuts)),
                     paths.output("response", case_id)),
    }
    if table_enabled("relative_motion", params):
        tables["relative_motion"] = (strip_histories(resp, ids, xs, t), paths.output("relative_motion", case_id))
    summary = tables["summary_linear"][0]
    log.info(
        "case %s, lambda/L %.3f, H %.4f m: omega_e %.4f rad/s, T_e %.4f s, %d time steps; double amplitudes: %s",
        case_id, ratio, case["height_m"], resp.omega_e_rad_s, 2 * np.pi / resp.omega_e_rad_s, n,
        ", ".join(f"{i} {v:.4g} {u}" for i, v, u in zip(summary["item"], summary["linear"], summary["unit"])),
    )
    io.write_tables(tables)


if __name__ == "__main__":
    raise SystemExit(main("linear"))
