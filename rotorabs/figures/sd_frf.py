"""Thesis Figs D-1, D-2: tip lag and flap frequency response magnitudes with and without the absorber.

Drawn from ``datasets["waterbed"]``, the :func:`rotorabs.studies.s5_response.waterbed_frf` dataset
(frequency in /rev, ``frf_magnitude`` tip deflection per unit tip force, log scale). D-1 spans
0-25 /rev; D-2 zooms to 0-2 /rev and marks the baseline's first lag and flap frequencies.
"""

from __future__ import annotations

import matplotlib.pyplot as plt

from rotorabs.figures.style import figure_spec, finish

FIGURES = {
    "D-1": {"fmax": 25.0, "title": "Frequency response function with and without absorber"},
    "D-2": {"fmax": 2.0, "marks": True,
            "title": "Frequency response function with and without absorber -\nfundamental lag and flap "
                     "frequencies shown"},
}
"""Thesis figure number -> upper frequency (/rev), whether the natural frequencies are marked, title."""


def frf_figure(ds, spec):
    """Tip lag / tip lag force and tip flap / tip flap force magnitudes up to ``spec["fmax"]`` /rev."""
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    f = ds["frequency"].values
    keep = f <= spec["fmax"]
    for m, label, colour in zip(ds["alpha_m"].values, ("Baseline", "With Absorber"), ("k", "tab:red")):
        for d, ls, lw in (("lag", "-", 1.3), ("flap", "--", 0.9)):
            y = ds["frf_magnitude"].sel(alpha_m=m, output=d, input=d).values
            ax.semilogy(f[keep], y[keep], ls, color=colour, lw=lw, label=f"{label}, tip {d} / tip {d} force")
    if spec.get("marks"):
        nat = ds["natural_frequency"].sel(alpha_m=0.0)
        for mode, text in (("lag1", "1st lag"), ("flap1", "1st flap")):
            w = float(nat.sel(mode=mode))
            ax.axvline(w, color="0.5", lw=0.8, ls=":")
            ax.text(w, ax.get_ylim()[1], f" {text} {w:.2f}/rev", rotation=90, va="top", fontsize=7)
    ax.set_xlim(0.0, spec["fmax"])
    ax.set_xlabel("Frequency (/rev)")
    ax.set_ylabel("Frequency Response Magnitude (log)")
    ax.grid(True, which="both", alpha=0.3)
    return finish(fig, ax, spec["title"])


def draw(datasets: dict, number: str):
    """Thesis figure ``number`` (D-1, D-2) from ``{"waterbed": dataset}``."""
    spec = figure_spec(FIGURES, number, __name__)
    return frf_figure(datasets["waterbed"], spec)
