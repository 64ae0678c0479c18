"""Thesis Figs 4-15 ... 4-26: 1/rev absorber amplitude per degree of lag vs ``alpha_f``, both absorbers.

Drawn from ``datasets["comparison"]``, the :func:`rotorabs.studies.s4.comparison` dataset
(``absorber_per_lag`` in %R per degree of lag, ``chordwise_per_lag_chord`` in % of the notional
chord per degree), one figure per ``(a, zeta_a)``.
"""

from __future__ import annotations

from rotorabs.figures.s4_style import COLOURS, series
from rotorabs.figures.style import case_title, figure_spec, layout, panel_label, subplots

FIGURES = series(15)
"""Thesis figure number -> ``{"a", "zeta_a"}`` of the case drawn."""


def amplitude_figure(ds, a, zeta_a):
    """1/rev absorber amplitude per degree of lag vs ``alpha_f`` for one ``(a, zeta_a)``.

    (a) both absorbers in %R per degree; (b) radial in %R per degree (left
    axis), chordwise in % of the notional chord per degree (right axis). The
    stroke per degree of lag does not depend on ``alpha_m`` (neither
    absorber equation contains it), so the largest ``alpha_m`` is drawn.
    """
    case = ds.sel(a=a, zeta_a=zeta_a).isel(alpha_m=-1)
    x = case["alpha_f"].values
    radial = case["absorber_per_lag"].sel(absorber="radial")
    chordwise = case["absorber_per_lag"].sel(absorber="chordwise")
    fig, (ax_a, ax_b) = subplots(2, 1, figsize=(6.5, 8.0), sharex=True)
    c_r, c_c = COLOURS["radial"](0.8), COLOURS["chordwise"](0.8)
    ax_a.plot(x, radial, color=c_r, label="Radial")
    ax_a.plot(x, chordwise, "--", color=c_c, label="Chordwise")
    ax_a.set_ylabel("Absorber Response (%R per degree of lag motion)")
    ax_a.set_ylim(bottom=0)
    ax_a.legend()
    panel_label(ax_a, "(a) %R per degree for both systems")
    ax_b.plot(x, radial, color=c_r, label="Radial (left axis, %R)")
    ax_b.set_ylabel("Radial Absorber Response (%R per degree of lag motion)", color=c_r)
    twin = ax_b.twinx()
    twin.plot(x, case["chordwise_per_lag_chord"], "--", color=c_c,
              label=f"Chordwise (right axis, %c, c = {float(ds['chord']):g} R)")
    twin.set_ylabel("Chordwise Damper Response (%c per degree of lag motion)", color=c_c)
    twin.grid(False)
    handles = ax_b.get_legend_handles_labels()[0] + twin.get_legend_handles_labels()[0]
    ax_b.legend(handles, [h.get_label() for h in handles], loc="lower right")
    ax_b.set_xlabel(r"Frequency Ratio, $\alpha_f$")
    ax_b.set_xlim(x[0], x[-1])
    panel_label(ax_b, "(b) %R per degree for radial absorber, %c per degree for chordwise absorber")
    fig.suptitle("1/rev absorber amplitude per degree of lag motion\n" + case_title(a=a, zeta_a=zeta_a))
    layout(fig)
    return fig


def draw(datasets: dict, number: str):
    """Thesis figure ``number`` (4-15 ... 4-26) from ``{"comparison": dataset}``."""
    spec = figure_spec(FIGURES, number, __name__)
    return amplitude_figure(datasets["comparison"], **spec)
