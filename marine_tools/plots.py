"""Plots of a run as data: a :class:`Figure` is stacked :class:`Panel` s of time series, drawn by one writer.

A vehicle's evaluation says what to draw (quantities with their units, the paper's values beside ours);
:func:`write_figures` draws every figure the same way (matplotlib, Agg backend) into PNG files named
``<stem>_<figure>.png``.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

__all__ = ["Figure", "Panel", "Series", "write_figures"]

#: (label, t in s, values): one curve.
Series = tuple[str, np.ndarray, np.ndarray]


@dataclass
class Panel:
    """One axis: its quantity with unit (``"x_e (m)"``), curves, an optional shaded window and limit lines."""

    ylabel: str
    series: list[Series]
    shade: tuple[float, float] | None = None
    limits: tuple[float, ...] = ()
    xlabel: str = "t (s)"


@dataclass
class Figure:
    """Panels stacked in one PNG (``name`` goes into the file name)."""

    name: str
    title: str
    panels: list[Panel] = field(default_factory=list)


def write_figures(directory: Path, stem: str, figures: Sequence[Figure]) -> list[Path]:
    """Draw ``figures`` into ``directory/<stem>_<name>.png``; the written paths."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    directory.mkdir(parents=True, exist_ok=True)
    written = []
    for figure in figures:
        if not figure.panels:
            continue
        shared = len({panel.xlabel for panel in figure.panels}) == 1   # one time axis, or each its own
        fig, axes = plt.subplots(len(figure.panels), 1, figsize=(10, 2.3 * len(figure.panels) + 0.8),
                                 sharex=shared, squeeze=False)
        for ax, panel in zip(axes[:, 0], figure.panels):
            for label, t, values in panel.series:
                ax.plot(t, values, lw=1, label=label)
            if panel.shade is not None:
                ax.axvspan(panel.shade[0], panel.shade[1], color="0.92", zorder=0)
            for limit in panel.limits:
                ax.axhline(limit, color="k", ls=":", lw=0.8)
            ax.set_ylabel(panel.ylabel)
            if not shared:
                ax.set_xlabel(panel.xlabel)
            ax.grid(True, lw=0.3)
            if len(panel.series) > 1:
                ax.legend(fontsize=7, loc="best")
        if shared:
            axes[-1, 0].set_xlabel(figure.panels[-1].xlabel)
        fig.suptitle(figure.title)
        fig.tight_layout()
        path = directory / f"{stem}_{figure.name}.png"
        fig.savefig(path, dpi=90)
        plt.close(fig)
        written.append(path)
    return written
