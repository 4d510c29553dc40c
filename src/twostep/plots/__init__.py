"""Figures of the workflow, one module per stage, and what they share.

Every figure is a :class:`matplotlib.figure.Figure` on an Agg canvas (:func:`new_figure`), never a
pyplot figure: pyplot's global state (its figure manager, the backend it picks, figures kept until
closed) costs start-up time and nothing here needs it. Margins are fixed (``subplots_adjust`` or a
grid's own spacing) rather than ``tight_layout``, which draws the figure once more to measure its
text. :func:`save` draws the figure once, with unhinted text, and writes it as a PNG. Text is most of the drawing time (matplotlib 3.11 lays it out and renders it
glyph by glyph, about 0.1 ms a glyph and 0.5 ms a text): the figures say what they must in few
words, with few tick labels.

:func:`last_periods` picks the steady cycle of a case's time histories: the samples of the last
encounter periods of the record, the part the tables summarise (the summary and envelope take the
last period, see :func:`twostep.superpose.last_period`).
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
from matplotlib.backends.backend_agg import FigureCanvasAgg  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

__all__ = ["new_figure", "save", "last_periods", "STEADY_PERIODS", "PNG_COMPRESS_LEVEL", "TEXT_HINTING"]

#: Encounter periods of the steady cycle shown in the time-history and slamming figures [-].
STEADY_PERIODS = 2

#: zlib level of the PNG files: the default 6 takes three times as long for about 15 % fewer bytes.
PNG_COMPRESS_LEVEL = 1

#: FreeType hinting of the text while a figure is drawn. matplotlib 3.11 renders text glyph by
#: glyph, and text is most of the drawing time of these figures; unhinted glyphs render in about
#: half the time of hinted ones and look the same at 100 dpi.
TEXT_HINTING = "no_hinting"


def new_figure(figsize: tuple[float, float], **kwargs) -> Figure:
    """A figure of ``figsize`` [in] on its own Agg canvas (``kwargs`` go to :class:`~matplotlib.figure.Figure`)."""
    fig = Figure(figsize=figsize, **kwargs)
    FigureCanvasAgg(fig)
    return fig


def save(fig: Figure, path, *, dpi: float = 100) -> Path:
    """Draw ``fig`` at ``dpi`` [1/in] with the text unhinted (:data:`TEXT_HINTING`) and write it to
    ``path`` as a PNG (Pillow, zlib level :data:`PNG_COMPRESS_LEVEL`); returns the path.

    The folder is made if missing.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with matplotlib.rc_context({"text.hinting": TEXT_HINTING}):
        fig.savefig(path, dpi=dpi, pil_kwargs={"compress_level": PNG_COMPRESS_LEVEL})
    return path


def last_periods(t_s, period_s: float, n_periods: float = STEADY_PERIODS) -> slice:
    """The samples of the last ``n_periods`` encounter periods of a time axis, as a slice.

    Parameters
    ----------
    t_s : array_like, shape (nt,)
        Increasing times of the record [s].
    period_s : float
        Encounter period T_e [s] (``encounter_period_s`` of the case's ``case.csv``).
    n_periods : float
        Periods to keep [-].

    Returns
    -------
    slice
        The samples with t > t_end - n T_e (to 1e-9 T_e), as :func:`twostep.superpose.last_period`
        takes one period: with N samples per period, n N samples, each phase of the cycle once per
        period. The whole record if it is shorter.
    """
    t = np.asarray(t_s, dtype=float)
    if t.size == 0:
        return slice(0, 0)
    if not period_s > 0:
        raise ValueError(f"period_s = {period_s!r}: expected a positive encounter period")
    start = int(np.searchsorted(t, t[-1] - n_periods * period_s * (1 - 1e-9), side="left"))
    return slice(start, t.size)
