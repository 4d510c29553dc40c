"""The strip model of the hull: one type, read from ``results/hull/sections.csv``, for every stage.

The hull between the aft and forward ends of its offsets is cut into equal strips; each carries
the section interpolated at its centre. Every longitudinal integral of every stage is the sum over
strips of value x width, so the hydrostatics, the mass, the strip theory, the hull-girder modes
and the whipping force summation share one quadrature. The stages attach their own data (mass,
sectional coefficients, impact tables) as arrays over :attr:`Strips.strip`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping

import numpy as np

#: The columns of the sections table that :meth:`Strips.from_columns` reads.
COLUMNS = ("strip", "x_m", "x_aft_m", "x_fore_m", "keel_z_m", "breadth_m", "draught_m", "area_m2", "deck_breadth_m")


@dataclass(frozen=True)
class Strips:
    """Strips of the hull, aft to fore, each with its section at the design draught.

    Attributes
    ----------
    strip : ndarray of int
        Strip numbers, 0 at the aft end.
    x_m, x_aft_m, x_fore_m : ndarray
        Centre and boundaries of each strip from the AP, positive forward [m]; contiguous.
    keel_z_m : ndarray
        Height of the section's lowest point above the baseline [m].
    breadth_m : ndarray
        Waterline breadth at the design draught [m].
    draught_m : ndarray
        Local draught: design draught minus keel height, 0 if the keel is above the water [m].
    area_m2 : ndarray
        Submerged section area at the design draught [m^2].
    deck_breadth_m : ndarray
        Breadth at the deck [m].
    """

    strip: np.ndarray
    x_m: np.ndarray
    x_aft_m: np.ndarray
    x_fore_m: np.ndarray
    keel_z_m: np.ndarray
    breadth_m: np.ndarray
    draught_m: np.ndarray
    area_m2: np.ndarray
    deck_breadth_m: np.ndarray

    @classmethod
    def from_columns(cls, columns: Mapping[str, np.ndarray]) -> "Strips":
        """The strips of a sections table (a mapping of column name to array), sorted by strip.

        Raises
        ------
        ValueError
            If a strip is not wider than zero or two neighbours are not contiguous.
        """
        order = np.argsort(np.asarray(columns["strip"]), kind="stable")
        values = {c: np.asarray(columns[c])[order] for c in COLUMNS}
        values["strip"] = values["strip"].astype(int)
        for c in COLUMNS[1:]:
            values[c] = values[c].astype(float)
        out = cls(**values)
        out.check()
        return out

    def check(self) -> None:
        """Raise ValueError unless the strips are contiguous, each wider than zero."""
        aft, fore = self.x_aft_m, self.x_fore_m
        if np.any(fore <= aft):
            j = int(np.argmax(fore <= aft))
            raise ValueError(f"sections: strip {self.strip[j]} has x_fore_m {fore[j]} <= x_aft_m {aft[j]}")
        gap = np.abs(fore[:-1] - aft[1:])
        if gap.size and np.any(gap > 1e-6 * (fore[-1] - aft[0])):
            j = int(np.argmax(gap))
            raise ValueError(
                f"sections: strips {self.strip[j]} and {self.strip[j + 1]} are not contiguous "
                f"(x_fore_m {fore[j]} != x_aft_m {aft[j + 1]}); expected contiguous strips"
            )

    @property
    def width_m(self) -> np.ndarray:
        """Strip widths [m]."""
        return self.x_fore_m - self.x_aft_m

    @property
    def edges_m(self) -> np.ndarray:
        """Strip boundaries, aft end first, (n + 1,) [m]."""
        return np.concatenate([self.x_aft_m[:1], self.x_fore_m])

    def __len__(self) -> int:
        return int(self.strip.size)

    def index(self, strips) -> np.ndarray:
        """Positions in this model of the strip numbers ``strips``; ValueError for an unknown strip."""
        wanted = np.atleast_1d(np.asarray(strips)).astype(int)
        pos = np.clip(np.searchsorted(self.strip, wanted), 0, len(self.strip) - 1)
        bad = self.strip[pos] != wanted
        if bad.any():
            raise ValueError(f"strip {wanted[bad][0]} is not a strip of the hull (strips {self.strip[0]}..{self.strip[-1]})")
        return pos

    def select(self, mask) -> "Strips":
        """The strips where ``mask`` is true (or at the given positions)."""
        return Strips(**{c: getattr(self, c)[mask] for c in COLUMNS})
