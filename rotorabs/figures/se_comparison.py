"""Thesis Fig E-3: tip and absorber responses (in) of the rigid (Eq. 2.16) and the stiffened elastic blade.

Drawn from ``datasets["comparison"]``, the :func:`rotorabs.studies.se.comparison` dataset
(``tip_response``, ``absorber_response`` in in vs azimuth ``psi`` in deg, per ``model``).
"""

from __future__ import annotations

import matplotlib.pyplot as plt

from rotorabs.figures import se_style
from rotorabs.figures.style import figure_spec

FIGURES = {"E-3": {"title": "Blade tip response comparison - rigid and elastic blade analyses"}}
"""Thesis figure number -> title (thesis list of figures)."""


def comparison_figure(ds, title):
    """Rigid blade as lines, elastic blade as markers, tip (C0) and absorber (C3) responses."""
    fig, ax = plt.subplots(figsize=(6.0, 4.0))
    psi = ds["psi"].values
    styles = {("rigid", "tip_response"): ("Rigid blade tip response", "-", "C0", None),
              ("rigid", "absorber_response"): ("Rigid blade absorber response", "-", "C3", None),
              ("elastic", "tip_response"): ("Elastic blade tip response", "none", "C0", "o"),
              ("elastic", "absorber_response"): ("Elastic blade absorber response", "none", "C3", "s")}
    for (model, var), (label, ls, color, marker) in styles.items():
        y = ds[var].sel(model=model).values
        every = 4 if marker else None
        ax.plot(psi, y, ls=ls, color=color, marker=marker, markevery=every, mfc="none", lw=1.4, label=label)
    se_style.azimuth_axis(ax)
    ax.set_ylabel("Response (in)")
    return se_style.finish(fig, ax, title)


def draw(datasets: dict, number: str):
    """Thesis figure ``number`` (E-3) from ``{"comparison": dataset}``."""
    spec = figure_spec(FIGURES, number, __name__)
    return comparison_figure(datasets["comparison"], se_style.title(number, spec))
