"""Time histories of every case: relative motion at the FP and the midship VBM, wave-frequency,
whipping and total, t = 0 at the bow-up zero crossing of pitch (as the study's Figs. 7-13)."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from twostep import io  # noqa: E402
from twostep.stages import PLOTS, Paths, main  # noqa: E402


def figure_time_history(linear: dict, total: dict, case_id: str, path) -> None:
    """Relative motion at the FP and VBM at SS5 against time for one case (Figs. 7-13 of the study)."""
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    t = linear["t_s"]
    a1.plot(t, linear["relative_motion_fp_m"], "k-", lw=1)
    a1.set_ylabel("relative motion at FP [m]\n(hull up relative to water)")
    a1.grid(alpha=0.3)
    a2.plot(total["t_s"], total["vbm_ss5_linear_knm"] / 1e3, "k:", lw=1, label="wave-frequency")
    a2.plot(total["t_s"], total["vbm_ss5_total_knm"] / 1e3, "r-", lw=0.8, label="total (two-step)")
    a2.plot(total["t_s"], total["vbm_ss5_whipping_knm"] / 1e3, "b-", lw=0.6, alpha=0.6, label="whipping")
    a2.set_ylabel("VBM at SS5 [MN m] (hogging +)")
    a2.set_xlabel("time [s] (t = 0: pitch crosses zero bow-up)")
    a2.grid(alpha=0.3)
    a2.legend(fontsize=8)
    fig.suptitle(f"{case_id}: time histories (cf. the study's Figs. 7-13)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def run(params: dict, paths: Paths, cases: dict) -> None:
    """One time-history figure per case of ``cases``."""
    (template,) = PLOTS["plot_cases"].figures
    for cid in cases:
        out = paths.root / template.format(case=cid)
        out.parent.mkdir(parents=True, exist_ok=True)
        figure_time_history(io.read_table(paths.input("linear", cid), "linear"), io.read_table(paths.input("total", cid), "total"), cid, out)


if __name__ == "__main__":
    raise SystemExit(main("plot_cases"))
