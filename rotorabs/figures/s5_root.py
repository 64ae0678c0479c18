"""Thesis Figs 5-24 ... 5-68 (BO-105) and 5-116 ... 5-120 (HART I): blade root loads vs azimuth.

Five loads: drag shear, lag bending moment, vertical shear, flap bending moment, radial shear
(``root_<quantity>`` of ``datasets = {"bo105_sweep", "hart1_sweep"}``, the one the figure needs;
forces in lbf, moments in ft-lbf; see :mod:`rotorabs.figures.s5_response_style`).
"""

from __future__ import annotations

from rotorabs.figures import s5_response_style as rs
from rotorabs.figures.style import figure_spec, finish, subplots

FIGURES = rs.view_figures("root")
"""Thesis figure number -> load (``quantity``), dataset key, (a, zeta_a), title."""


def root_figure(ds, spec):
    """Root load ``spec["quantity"]`` over the azimuth, baseline and one curve per alpha_m."""
    case = rs.case(ds, spec)
    q = spec["quantity"]
    fig, ax = subplots(figsize=(6.5, 4.2))
    psi = case["psi"].values
    for m in case["alpha_m"].values:
        x, y = rs.closed(psi, case[f"root_{q}"].sel(alpha_m=m).values)
        ax.plot(x, y, rs.style(float(m)), color=rs.colour(float(m)), lw=1.4, label=rs.label(float(m)))
    rs.azimuth_axis(ax)
    ax.set_ylabel(f"Blade Root {rs.YLABEL[q]} ({rs.UNITS[q]})")
    return finish(fig, ax, spec["title"])


def draw(datasets: dict, number: str):
    """Thesis figure ``number`` of :data:`FIGURES` from ``{"bo105_sweep", "hart1_sweep"}``."""
    spec = figure_spec(FIGURES, number, __name__)
    return root_figure(datasets[spec["dataset"]], spec)
