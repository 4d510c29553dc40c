"""Compare two results/ folders table by table: the largest difference of every numeric column,
relative to that column's largest magnitude, and text columns equal. Prints one line per file:

    .venv/bin/python benchmarks/compare_results.py OLD/results NEW/results [--tol 1e-9]

A file is matched by its path with a ``.csv`` or ``.csv.gz`` ending; columns by name (columns only
one side has are listed). A ``phase_deg`` column beside an ``amplitude`` column (the transfer
functions) is compared as the complex amplitude A exp(i phase), relative to the largest amplitude of
the same ``quantity``: the phase of a vanishing amplitude (the shear at the free ends) is roundoff,
and a phase near 180 deg may come out as -180. A column whose largest magnitude is below
:data:`ROUNDOFF_FRACTION` of the table's largest number is zero up to roundoff (the sample mean of a
zero-mean record): it is compared against the table's largest number, not against itself. Exit
status 1 if any difference exceeds ``--tol``.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import pandas as pd

#: Below this fraction of a table's largest number, a column's values are taken for roundoff of
#: sums of the table's numbers (double precision leaves 1e-16 of them; 1e-12 allows sums of 10^4
#: terms): a column of physical values is not that much smaller than the rest of its table [-].
ROUNDOFF_FRACTION = 1e-12


def _tables(root: Path) -> dict[str, Path]:
    out = {}
    for p in sorted(root.rglob("*.csv*")):
        if p.suffix in (".csv", ".gz"):
            out[str(p.relative_to(root)).removesuffix(".gz")] = p
    return out


def _phasor_difference(x: pd.DataFrame, y: pd.DataFrame) -> float:
    """Largest |A1 exp(i phi1) - A2 exp(i phi2)| over the largest A1 of the row's quantity."""
    z1 = x["amplitude"].to_numpy(float) * np.exp(1j * np.radians(x["phase_deg"].to_numpy(float)))
    z2 = y["amplitude"].to_numpy(float) * np.exp(1j * np.radians(y["phase_deg"].to_numpy(float)))
    groups = x["quantity"].astype(str).to_numpy() if "quantity" in x.columns else np.zeros(len(x), dtype=int)
    scale = pd.Series(np.abs(z1)).groupby(groups).transform("max").to_numpy()
    d = np.abs(z1 - z2)
    d = np.where(scale > 0, d / np.where(scale > 0, scale, 1.0), d)
    return float(np.nanmax(d)) if len(d) else 0.0


def compare(old: Path, new: Path, tol: float) -> int:
    a, b = _tables(old), _tables(new)
    bad = 0
    for name in sorted(set(a) | set(b)):
        if name not in a or name not in b:
            print(f"{name}: only in {'old' if name in a else 'new'}")
            continue
        x, y = pd.read_csv(a[name]), pd.read_csv(b[name])
        notes, worst = [], 0.0
        if len(x) != len(y):
            print(f"{name}: {len(x)} rows against {len(y)}")
            bad += 1
            continue
        for c in sorted(set(x.columns) ^ set(y.columns)):
            notes.append(f"column {c} only in {'old' if c in x.columns else 'new'}")
        numeric = [c for c in x.columns if pd.api.types.is_numeric_dtype(x[c])]
        table_scale = float(np.nanmax(np.abs(x[numeric].to_numpy(float)), initial=0.0)) if numeric else 0.0
        for c in [c for c in x.columns if c in y.columns]:
            u, v = x[c], y[c]
            if c == "phase_deg" and "amplitude" in x.columns and "amplitude" in y.columns:
                rel = _phasor_difference(x, y)
                worst = max(worst, rel)
                if rel > tol:
                    notes.append(f"{c} (as amplitude exp(i phase)) {rel:.2e}")
            elif pd.api.types.is_numeric_dtype(u) and pd.api.types.is_numeric_dtype(v):
                uu, vv = u.to_numpy(float), v.to_numpy(float)
                both_nan = np.isnan(uu) & np.isnan(vv)
                scale = np.nanmax(np.abs(uu)) if np.isfinite(uu).any() else 0.0
                if scale < ROUNDOFF_FRACTION * table_scale:  # zero up to roundoff
                    scale = table_scale
                d = np.where(both_nan, 0.0, np.abs(uu - vv))
                rel = float(np.nanmax(d) / scale) if scale > 0 else float(np.nanmax(d))
                if rel > worst:
                    worst = rel
                if rel > tol:
                    notes.append(f"{c} {rel:.2e}")
            elif not ((u.isna() & v.isna()) | (u.astype(str) == v.astype(str))).all():
                notes.append(f"{c} text differs")
        bad += bool(notes and any("only in" not in n for n in notes))
        print(f"{name}: max rel {worst:.2e}" + ("; " + "; ".join(notes) if notes else ""))
    return 1 if bad else 0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("old", type=Path)
    ap.add_argument("new", type=Path)
    ap.add_argument("--tol", type=float, default=1e-9)
    a = ap.parse_args()
    sys.exit(compare(a.old, a.new, a.tol))


if __name__ == "__main__":
    main()
