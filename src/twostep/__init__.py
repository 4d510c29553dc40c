"""twostep: vertical motions and loads of a ship in regular head waves, with slamming and whipping.

Two steps, as the IST2 method of Ramos & Guedes Soares (1998): linear strip theory for the
rigid-body motions and the wave-frequency bending moment, then slam loads from the bow relative
motion driving a modal model of the flexible hull girder (whipping), superposed on the first.
"""

#: The package version (the one source of it: pyproject.toml reads it from here).
__version__ = "0.3.0"

#: Acceleration of gravity [m/s^2].
GRAVITY_M_S2 = 9.81
