"""Named stations, the items of the 1999 study's Table 3 and their units, defined once.

Every stage, table and figure takes these names from here: the square stations of the bending
moments (SS2, SS5, SS7.5) with the key used in column names (``vbm_ss5_knm``), the Table 3
items of Watanabe & Guedes Soares (1999) with their units, and the factor between the tonne-force
metre the study printed its moments in and the kilonewton metre of twostep's tables.
"""

from __future__ import annotations

#: Square stations of the Table 3 bending moments: name -> x/L from the AP.
STATIONS = {"SS2": 0.2, "SS5": 0.5, "SS7.5": 0.75}

#: Station name -> the key in CSV column names (``vbm_ss75_knm``).
STATION_KEYS = {"SS2": "ss2", "SS5": "ss5", "SS7.5": "ss75"}

#: The items of Table 3 of Watanabe & Guedes Soares (1999), in the study's order, with their units.
ITEMS = {
    "PITCH": "deg",
    "RwFP": "m",
    "RwAP": "m",
    "VaFP": "m/s^2",
    "VaAP": "m/s^2",
    "VBM7.5": "kN m",
    "VBM5": "kN m",
    "VBM2": "kN m",
}

#: Bending-moment item -> its station (``VBM5`` -> ``SS5``).
VBM_STATIONS = {"VBM7.5": "SS7.5", "VBM5": "SS5", "VBM2": "SS2"}

#: Standard gravity: kilonewton metres per tonne-force metre [kN m / (tf m)].
KN_PER_TF = 9.80665


def station_x_m(length_m: float) -> dict[str, float]:
    """Positions of the named stations from the AP [m] for a ship of length ``length_m``."""
    return {name: f * length_m for name, f in STATIONS.items()}
