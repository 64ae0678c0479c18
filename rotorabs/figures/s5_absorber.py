"""Thesis Figs 5-15 ... 5-23 (BO-105) and 5-115 (HART I): absorber response (%R) vs azimuth.

Drawn from ``datasets = {"bo105_sweep", "hart1_sweep"}`` (the one the figure needs; see
:mod:`rotorabs.figures.s5_response_style`): ``absorber_static_offset + absorber_displacement``
(fractions of R, drawn in %R), one curve per alpha_m (no baseline: it has no absorber).
"""

from __future__ import annotations

from rotorabs.figures import s5_response_style as rs
from rotorabs.figures.style import figure_spec, finish, subplots

FIGURES = rs.view_figures("absorber")
"""Thesis figure number -> dataset key, (a, zeta_a), title."""


def absorber_figure(ds, spec):
    """Absorber position (static offset + dynamic) over the azimuth, one curve per nonzero alpha_m."""
    case = rs.case(ds, spec)
    fig, ax = subplots(figsize=(6.5, 4.2))
    psi = case["psi"].values
    for m in case["alpha_m"].values[1:]:
        c = case.sel(alpha_m=m)
        y = 100.0 * (c["absorber_displacement"].values + float(c["absorber_static_offset"]))
        x, y = rs.closed(psi, y)
        ax.plot(x, y, rs.style(float(m)), color=rs.colour(float(m)), lw=1.4, label=rs.label(float(m)))
    rs.azimuth_axis(ax)
    ax.set_ylabel("Absorber Response (%R), static offset + dynamic")
    return finish(fig, ax, spec["title"])


def draw(datasets: dict, number: str):
    """Thesis figure ``number`` of :data:`FIGURES` from ``{"bo105_sweep", "hart1_sweep"}``."""
    spec = figure_spec(FIGURES, number, __name__)
    return absorber_figure(datasets[spec["dataset"]], spec)
