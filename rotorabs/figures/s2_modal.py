"""Thesis Figs 2-4 ... 2-12: modal damping ratios and frequencies vs ``alpha_f`` (rigid blade, radial absorber).

Drawn from ``datasets["modal"]``, the :func:`rotorabs.studies.s2.modal_sweep` dataset (damping ratio
as a fraction of critical, frequency in /rev, all nondimensional), one figure per ``(a, zeta_a)``.
"""

from __future__ import annotations

from rotorabs.figures.style import (
    A_ZETA_CASES,
    broken_at,
    case_title,
    figure_spec,
    label_swaps,
    layout,
    panel_label,
    series_colours,
    subplots,
)

FIGURES = {f"2-{4 + k}": {"a": a, "zeta_a": z} for k, (a, z) in enumerate(A_ZETA_CASES)}
"""Thesis figure number -> ``{"a", "zeta_a"}`` of the case drawn."""


def modal_figure(modal, a, zeta_a):
    """(a) modal damping ratios, (b) modal frequencies vs ``alpha_f``.

    One curve per ``alpha_m`` for the lag mode (solid) and the absorber mode (dashed).
    """
    ds = modal.sel(a=a, zeta_a=zeta_a)
    fig, (ax_d, ax_f) = subplots(2, 1, figsize=(6.0, 7.5), sharex=True)
    colours = series_colours(ds.sizes["alpha_m"])
    x = ds["alpha_f"].values
    for colour, am in zip(colours, ds["alpha_m"].values):
        case = ds.sel(alpha_m=am)
        for mode, style in (("lag", "-"), ("absorber", "--")):
            sel = case.sel(mode=mode)
            # a label that moves to the other branch (exchange of character) is not joined up
            swap = label_swaps(sel["frequency"].values)
            xs = broken_at(x, swap)
            ax_d.plot(xs, broken_at(sel["damping_ratio"].values, swap), style, color=colour)
            ax_f.plot(xs, broken_at(sel["frequency"].values, swap), style, color=colour)
    for colour, am in zip(colours, ds["alpha_m"].values):
        ax_d.plot([], [], color=colour, label=rf"$\alpha_m$ = {am:g}")
    ax_d.plot([], [], "k-", label="lag mode")
    ax_d.plot([], [], "k--", label="absorber mode")
    ax_d.axhline(zeta_a / 2, color="grey", lw=0.8, ls=":")
    ax_d.annotate(r"$\zeta_a/2$", (x[0], zeta_a / 2), textcoords="offset points", xytext=(2, 3),
                  color="grey")
    ax_d.set_ylabel("Modal damping ratio")
    ax_d.set_ylim(0, max(1.0, float(ds["damping_ratio"].max()) * 1.05))
    panel_label(ax_d, "(a) Modal damping ratios")
    ax_f.set_ylabel("Modal frequency (/rev)")
    ax_f.set_xlabel(r"Frequency ratio, $\alpha_f$")
    ax_f.set_ylim(0.2, 1.2)
    ax_f.set_xlim(x[0], x[-1])
    panel_label(ax_f, "(b) Modal frequencies")
    ax_d.legend(ncol=2, loc="upper right", fontsize=7)
    fig.suptitle("Modal damping ratios and frequencies vs frequency ratio\n" + case_title(a=a, zeta_a=zeta_a))
    layout(fig)
    return fig


def draw(datasets: dict, number: str):
    """Thesis figure ``number`` (2-4 ... 2-12) from ``{"modal": dataset}``."""
    spec = figure_spec(FIGURES, number, __name__)
    return modal_figure(datasets["modal"], **spec)
