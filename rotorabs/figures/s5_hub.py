"""Thesis Figs 5-96 ... 5-113 (BO-105) and 5-124, 5-125 (HART I): steady and 4/rev hub loads.

Bars of Fx, Fy, Fz (lbf, ``hub_forces``) and Mx, My, Mz (ft-lbf, ``hub_moments``), harmonic 0 (steady) or 4
(4/rev amplitude) of ``datasets = {"bo105_sweep", "hart1_sweep"}`` (the one the figure needs; see
:mod:`rotorabs.figures.s5_response_style`).
"""

from __future__ import annotations

import numpy as np

from rotorabs.datasets import side_by_side
from rotorabs.figures import s5_response_style as rs
from rotorabs.figures.style import figure_spec, finish, subplots

FIGURES = rs.view_figures("hub")
"""Thesis figure number -> harmonic (``quantity``: 0 or 4), dataset key, (a, zeta_a), title."""


def hub_figure(ds, spec):
    """Hub load harmonic ``spec["quantity"]`` per component, one bar per alpha_m (baseline first)."""
    case = rs.case(ds, spec)
    harmonic = spec["quantity"]
    fig, ax = subplots(figsize=(6.5, 4.2))
    loads = side_by_side(case, ["hub_forces", "hub_moments"], "component")  # lbf and ft lbf, as the thesis
    comps = list(loads["component"].values)
    masses = case["alpha_m"].values
    width = 0.8 / len(masses)
    x = np.arange(len(comps))
    for i, m in enumerate(masses):
        y = loads.sel(alpha_m=m, harmonic=harmonic).values
        ax.bar(x + (i - (len(masses) - 1) / 2) * width, y, width, color=rs.colour(float(m)),
               label=rs.label(float(m)))
    ax.set_xticks(x, comps)
    ax.axhline(0.0, color="k", lw=0.6)
    what = "Steady" if harmonic == 0 else "Vibratory (4/rev amplitude)"
    ax.set_ylabel(f"{what} Hub Loads (Forces - lbf, Moments - ft-lbf)", fontsize=8)
    return finish(fig, ax, spec["title"])


def draw(datasets: dict, number: str):
    """Thesis figure ``number`` of :data:`FIGURES` from ``{"bo105_sweep", "hart1_sweep"}``."""
    spec = figure_spec(FIGURES, number, __name__)
    return hub_figure(datasets[spec["dataset"]], spec)
