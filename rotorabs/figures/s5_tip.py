"""Thesis Figs 5-6 ... 5-14 (BO-105) and 5-114 (HART I): blade tip flap and lag responses (%R) vs azimuth.

Drawn from ``datasets = {"bo105_sweep", "hart1_sweep"}`` (the one the figure needs; see
:mod:`rotorabs.figures.s5_response_style`): ``tip_flap``, ``tip_lag`` (fractions of R, drawn in %R).
"""

from __future__ import annotations

from rotorabs.figures import s5_response_style as rs
from rotorabs.figures.style import figure_spec, layout, subplots

FIGURES = rs.view_figures("tip")
"""Thesis figure number -> dataset key, (a, zeta_a), title."""


def tip_figure(ds, spec):
    """Tip flap (thick) and lag (thin) responses over the azimuth, baseline and one curve per alpha_m."""
    case = rs.case(ds, spec)
    fig, ax = subplots(figsize=(6.5, 4.2))
    psi = case["psi"].values
    for m in case["alpha_m"].values:
        c = case.sel(alpha_m=m)
        for name, lw, tag in (("tip_flap", 1.6, "Flap"), ("tip_lag", 1.0, "Lag")):
            x, y = rs.closed(psi, 100.0 * c[name].values)
            ax.plot(x, y, rs.style(float(m)), color=rs.colour(float(m)), lw=lw,
                    label=f"{tag}, {rs.label(float(m))}")
    rs.azimuth_axis(ax)
    ax.set_ylabel("Blade Tip Flap and Lag Response (%R)")
    ax.legend(ncol=2, fontsize=7, loc="best")
    ax.set_title(spec["title"], fontsize=9)
    layout(fig)
    return fig


def draw(datasets: dict, number: str):
    """Thesis figure ``number`` of :data:`FIGURES` from ``{"bo105_sweep", "hart1_sweep"}``."""
    spec = figure_spec(FIGURES, number, __name__)
    return tip_figure(datasets[spec["dataset"]], spec)
