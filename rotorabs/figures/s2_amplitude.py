"""Thesis Figs 2-16 ... 2-24: 1/rev absorber amplitude per degree of lag vs ``alpha_f`` (rigid blade).

Drawn from ``datasets["amplitude"]``, the :func:`rotorabs.studies.s2.absorber_amplitude_1rev`
dataset (``absorber_per_lag`` in %R per degree of lag), one figure per ``(a, zeta_a)``.
"""

from __future__ import annotations

from rotorabs.figures.style import A_ZETA_CASES, case_title, figure_spec, layout, series_colours, subplots

FIGURES = {f"2-{16 + k}": {"a": a, "zeta_a": z} for k, (a, z) in enumerate(A_ZETA_CASES)}
"""Thesis figure number -> ``{"a", "zeta_a"}`` of the case drawn."""


def amplitude_figure(amplitude, zeta_a, a):
    """1/rev absorber amplitude per degree of lag vs ``alpha_f`` for one ``(a, zeta_a)``.

    The ratio does not depend on ``alpha_m`` (the absorber row of Eq. 2.16
    alone fixes it), so one curve is drawn when the dataset's ``alpha_m``
    curves coincide, as in the thesis; otherwise one curve per ``alpha_m``.
    """
    ds = amplitude.sel(a=a, zeta_a=zeta_a)
    fig, ax = subplots(figsize=(6.0, 4.0))
    x = ds["alpha_f"].values
    ratio = ds["absorber_per_lag"]
    spread = float((ratio.max("alpha_m") - ratio.min("alpha_m")).max()) if "alpha_m" in ratio.dims else 0.0
    if spread < 1e-9:
        curve = ratio.isel(alpha_m=0) if "alpha_m" in ratio.dims else ratio
        ax.plot(x, curve, color="C0", label=r"$x_0/\zeta_0$ (the same for every $\alpha_m$)")
    else:
        for colour, am in zip(series_colours(ds.sizes["alpha_m"]), ds["alpha_m"].values):
            ax.plot(x, ratio.sel(alpha_m=am), color=colour, label=rf"$\alpha_m$ = {am:g}")
    ax.set_xlim(x[0], x[-1])
    ax.set_ylim(0, 4.5)
    ax.set_xlabel(r"Frequency ratio, $\alpha_f$")
    ax.set_ylabel(r"1/rev absorber amplitude, $x_0/\zeta_0$ (%R/deg)")
    ax.legend()
    ax.set_title("1/rev absorber amplitude per degree of lag motion\n" + case_title(zeta_a=zeta_a, a=a))
    layout(fig)
    return fig


def draw(datasets: dict, number: str):
    """Thesis figure ``number`` (2-16 ... 2-24) from ``{"amplitude": dataset}``."""
    spec = figure_spec(FIGURES, number, __name__)
    return amplitude_figure(datasets["amplitude"], **spec)
