"""Thesis Figs 4-3 ... 4-14: modal damping ratios vs ``alpha_f``, radial and chordwise absorber.

Drawn from ``datasets["comparison"]``, the :func:`rotorabs.studies.s4.comparison` dataset (damping
ratio as a fraction of critical, frequency in /rev; nondimensional), one figure per ``(a, zeta_a)``.
"""

from __future__ import annotations

import numpy as np

from rotorabs.figures.s4_style import COLOURS, series
from rotorabs.figures.style import broken_at, case_title, figure_spec, label_swaps, layout, subplots

FIGURES = series(3)
"""Thesis figure number -> ``{"a", "zeta_a"}`` of the case drawn."""

_MODE_STYLE = {"lag": "-", "absorber": "--"}


def damping_figure(ds, a, zeta_a):
    """Modal damping ratios vs ``alpha_f`` of both absorbers for one ``(a, zeta_a)``.

    Colour family = absorber (blue radial, red chordwise), shade = ``alpha_m``
    (darker = heavier), solid = lag mode, dashed = absorber mode. A labelled
    curve is broken where its label moves to the other branch.
    """
    case = ds.sel(a=a, zeta_a=zeta_a)
    x = case["alpha_f"].values
    masses = case["alpha_m"].values
    shades = np.linspace(0.45, 1.0, masses.size)
    fig, ax = subplots(figsize=(6.5, 4.8))
    for absorber in case["absorber"].values:
        for shade, am in zip(shades, masses, strict=True):
            colour = COLOURS[absorber](shade)
            for mode, style in _MODE_STYLE.items():
                sel = case.sel(absorber=absorber, alpha_m=am, mode=mode)
                swaps = label_swaps(sel["frequency"].values)
                ax.plot(broken_at(x, swaps), broken_at(sel["damping_ratio"].values, swaps), style,
                        color=colour, lw=1.1)
    for absorber in case["absorber"].values:
        ax.plot([], [], color=COLOURS[absorber](0.8), label=absorber.capitalize())
    for mode, style in _MODE_STYLE.items():
        ax.plot([], [], "k" + style, label=f"{mode.capitalize()} Mode")
    ax.plot([], [], " ", label=rf"shade: $\alpha_m$ = {masses.min():g} (light) ... {masses.max():g} (dark)")
    ax.axhline(zeta_a / 2, color="grey", lw=0.8, ls=":")
    ax.set_xlim(x[0], x[-1])
    ax.set_ylim(0, max(zeta_a * 1.15, float(case["damping_ratio"].max()) * 1.05))
    ax.set_xlabel(r"Frequency Ratio, $\alpha_f$")
    ax.set_ylabel("Modal Damping Ratios (fraction of critical)")
    ax.legend(loc="upper right", fontsize=7, ncol=2)
    ax.set_title("Modal damping ratios vs frequency ratio\n" + case_title(a=a, zeta_a=zeta_a))
    layout(fig)
    return fig


def draw(datasets: dict, number: str):
    """Thesis figure ``number`` (4-3 ... 4-14) from ``{"comparison": dataset}``."""
    spec = figure_spec(FIGURES, number, __name__)
    return damping_figure(datasets["comparison"], **spec)
