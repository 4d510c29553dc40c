"""Compare two results/ folders table by table: the largest difference of every numeric column,
relative to that column's largest magnitude, and text columns equal. Prints one line per file:

    .venv/bin/python benchmarks/compare_results.py OLD/results NEW/results [--tol 1e-9]

A file is matched by its path with a ``.csv`` or ``.csv.gz`` ending; columns by name (columns only
one side has are listed). Exit status 1 if any difference exceeds ``--tol``.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import pandas as pd


def _tables(root: Path) -> dict[str, Path]:
    out = {}
    for p in sorted(root.rglob("*.csv*")):
        if p.suffix in (".csv", ".gz"):
            out[str(p.relative_to(root)).removesuffix(".gz")] = p
    return out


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
        for c in [c for c in x.columns if c in y.columns]:
            u, v = x[c], y[c]
            if pd.api.types.is_numeric_dtype(u) and pd.api.types.is_numeric_dtype(v):
                uu, vv = u.to_numpy(float), v.to_numpy(float)
                both_nan = np.isnan(uu) & np.isnan(vv)
                scale = np.nanmax(np.abs(uu)) if np.isfinite(uu).any() else 0.0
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
