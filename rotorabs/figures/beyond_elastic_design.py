"""Beyond the thesis (issue #15), figure ``beyond-elastic-design``: designing the absorber on the elastic
BO-105-type blade of Chapter 5 for its lag damping, against the absorber mass it may use.

Drawn from ``datasets = {"elastic_design": ...}``: the
:func:`rotorabs.studies.beyond_elastic_design.elastic_design` dataset (the front over the ``alpha_m`` limit, its
designs re-run by the plain S5 study, and the Table 5-3 elastic cases with their plain-study values). Damping
ratios are fractions of critical; the design variables (``a`` = station / R, ``zeta_a``, ``alpha_m`` = absorber
mass / blade mass, ``alpha_f`` = absorber frequency / baseline first lag frequency) are nondimensional.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from rotorabs.figures.style import figure_spec, layout, panel_label

FIGURES = {
    "beyond-elastic-design": {
        "title": "Absorber design on the elastic BO-105-type blade (Chapter 5): (a) the best configured objective (by "
                 "default the lag-mode damping ratio) vs the absorber mass limit, re-run by the plain S5 study, and "
                 "the Table 5-3 elastic cases; (b) the optimum's station, damping ratio and tuning"},
}
"""Figure id -> spec (not thesis figures)."""

_DESIGN = (("a", "a (station / R)", "C0", "o"), ("zeta_a", "zeta_a (absorber damping ratio)", "C1", "s"),
           ("alpha_f", "alpha_f (tuning / nu_L1)", "C2", "^"))


def _front_panel(ax, ds):
    objective = ds.attrs["objective"]
    ax.plot(ds["alpha_m_limit"], ds[objective], "o-", color="C0", ms=5, label="front (optimiser)")
    ax.plot(ds["alpha_m_limit"], ds[f"verified_{objective}"], "x", color="C3", ms=9, ls="none",
            label="front designs, plain S5 study")
    feasible = ds["thesis_feasible"].values.astype(bool)
    for keep, face, label in ((feasible, "k", "Table 5-3 elastic cases (alpha_f = 1)"),
                              (~feasible, "none", "Table 5-3, constraint missed")):
        if keep.any():
            ax.scatter(ds["thesis_alpha_m"].values[keep], ds[f"thesis_{objective}"].values[keep], s=18,
                       facecolors=face, edgecolors="k", label=label)
    gain = ds["gain"].values
    last = ds.sizes["alpha_m_limit"] - 1
    for k in np.flatnonzero(np.isfinite(gain)):  # the gain over the best thesis case of no more mass
        x, side = float(ds["alpha_m_limit"][k]), (-1 if k == last and last > 0 else 1)
        ax.annotate("", (x, float(ds[f"verified_{objective}"][k])), xytext=(x, float(ds["thesis_best_objective"][k])),
                    arrowprops={"arrowstyle": "->", "color": "C3", "lw": 0.8})
        ax.annotate(f"+{gain[k]:.3g}", (x, float(ds["thesis_best_objective"][k]) + 0.5 * gain[k]),
                    textcoords="offset points", xytext=(4 * side, 0), ha="left" if side > 0 else "right",
                    va="center", fontsize=7, color="C3")
    ax.set_xlabel("absorber mass ratio alpha_m (limit for the front)")
    ax.set_ylabel(f"{objective.replace('_', ' ')} ({ds[objective].attrs['units']})")
    ax.set_ylim(bottom=0.0)
    ax.legend(fontsize=7, loc="upper left")
    ax.text(0.73, 0.55, "arrows: gain over the best\nTable 5-3 case of no more mass", transform=ax.transAxes,
            ha="center", va="center", fontsize=7, color="C3")
    panel_label(ax, "(a)")


def _design_panel(ax, ds):
    for name, label, colour, marker in _DESIGN:
        ax.plot(ds["alpha_m_limit"], ds[name], marker=marker, color=colour, ms=5, label=label)
    ax.plot(ds["alpha_m_limit"], ds["alpha_m"] / ds["alpha_m_limit"], "d--", color="C7", ms=4,
            label="alpha_m / limit")
    ax.axhline(1.0, color="k", lw=0.6, ls=":")
    ax.set_xlabel("absorber mass limit alpha_m")
    ax.set_ylabel("optimum design variable (nondimensional)")
    ax.set_ylim(0.0, 1.08)
    ax.legend(fontsize=7, loc="lower right")
    panel_label(ax, "(b)")


def design_figure(ds):
    """(a) The objective vs ``alpha_m``: the front at each limit (line, optimiser's values), the plain study's
    values at the front designs (crosses), the Table 5-3 cases (circles, open where they miss a constraint);
    (b) the front designs' ``a``, ``zeta_a``, ``alpha_f`` and the share of the mass limit used."""
    fig, (left, right) = plt.subplots(1, 2, figsize=(9.5, 4.4))
    _front_panel(left, ds)
    _design_panel(right, ds)
    fig.suptitle(f"Not a thesis figure: absorber design on the elastic blade ({ds.attrs.get('rotor', '')}, "
                 f"{int(ds['n_elements'])} elements), {ds.attrs['sense']} {ds.attrs['objective']}", fontsize=9)
    return layout(fig)


def draw(datasets: dict, number: str):
    """Figure ``number`` of :data:`FIGURES` from ``{"elastic_design"}``."""
    figure_spec(FIGURES, number, __name__)
    return design_figure(datasets["elastic_design"])
