"""Thesis Figs 5-69 ... 5-95 (BO-105) and 5-121 ... 5-123 (HART I): spanwise load distributions.

Three loads: drag, vertical and radial shear (lbf) vs ``r/R``, four panels at psi = 45, 135, 225,
315 deg, from ``datasets = {"bo105_sweep", "hart1_sweep"}`` (the one the figure needs; see
:mod:`rotorabs.figures.s5_response_style`).
"""

from __future__ import annotations

from rotorabs.figures import s5_response_style as rs
from rotorabs.figures.style import figure_spec, layout, subplots

FIGURES = rs.view_figures("spanwise")
"""Thesis figure number -> load (``quantity``), dataset key, (a, zeta_a), title."""


def spanwise_figure(ds, spec):
    """Spanwise load ``spec["quantity"]`` at the four azimuths, baseline and one curve per alpha_m."""
    case = rs.case(ds, spec)
    q = spec["quantity"]
    fig, axes = subplots(2, 2, figsize=(8.0, 6.0), sharex=True)
    r = case["r"].values
    for ax, az in zip(axes.ravel(), rs.SPAN_AZIMUTHS):
        c = case.sel(psi=az, method="nearest")
        for m in case["alpha_m"].values:
            ax.plot(r, c[q].sel(alpha_m=m).values, rs.style(float(m)), color=rs.colour(float(m)), lw=1.3,
                    label=rs.label(float(m)))
        ax.set_title(f"psi = {float(c['psi']):g} deg", fontsize=9)
        ax.set_xlim(0.0, 1.0)
        ax.grid(True, alpha=0.3)
        ax.set_ylabel(f"Spanwise {rs.YLABEL[q]} ({rs.UNITS[q]})", fontsize=8)
    for ax in axes[-1]:
        ax.set_xlabel("Spanwise Position (r/R)")
    axes[0, 0].legend(fontsize=7)
    fig.suptitle(spec["title"], fontsize=10)
    layout(fig)
    return fig


def draw(datasets: dict, number: str):
    """Thesis figure ``number`` of :data:`FIGURES` from ``{"bo105_sweep", "hart1_sweep"}``."""
    spec = figure_spec(FIGURES, number, __name__)
    return spanwise_figure(datasets[spec["dataset"]], spec)
