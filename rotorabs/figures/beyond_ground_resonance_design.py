"""Beyond the thesis (its Section 7.2.4), figure ``beyond-ground-resonance-front``: designing the absorber on the S3
rotor-body model (AFDD rotor) for the ground-resonance margin, against the absorber mass it may use.

Drawn from ``datasets = {"ground_resonance": ...}``: the
:func:`rotorabs.studies.beyond_ground_resonance_design.ground_resonance_design` dataset (the front over the
``alpha_m`` limit, its designs re-run by the plain S3 study, and the Table 3-5 cases). Decay rates in 1/s, the
absorber mass ratio ``alpha_m`` (``3 alpha_m = m_a (R - e)^2 / I_beta``) nondimensional.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from rotorabs.figures.style import figure_spec, layout

FIGURES = {
    "beyond-ground-resonance-front": {
        "title": "Absorber design on the rotor-body model (S3, AFDD rotor): the best configured objective (by default "
                 "the ground-resonance margin, the smallest decay rate over the coalescence window) vs the absorber "
                 "mass limit, re-run by the plain S3 study, and the Table 3-5 cases; for the margin also with any "
                 "one absorber failed (ground-resonance modes below 6 Hz, Floquet)"},
}
"""Figure id -> spec (not thesis figures)."""


def front_figure(ds):
    """The objective vs ``alpha_m``: the front at each limit (line, optimiser's values), the plain study's
    values at the front designs (crosses), the Table 3-5 cases (circles, open where they miss a constraint)."""
    objective = ds.attrs["objective"]
    fig, ax = plt.subplots(figsize=(6.5, 4.8))
    ax.plot(ds["alpha_m_limit"], ds[objective], "o-", color="C0", ms=5, label="front (optimiser)")
    ax.plot(ds["alpha_m_limit"], ds[f"verified_{objective}"], "x", color="C3", ms=9, ls="none",
            label="front designs, plain S3 study")
    if objective == "ground_resonance_margin":  # the same quantity with any one absorber failed (Floquet)
        ax.plot(ds["alpha_m_limit"], ds["verified_failure_margin"], "v--", color="C2", ms=5,
                label="front designs, any one absorber failed")
        ax.scatter(ds["thesis_alpha_m"].values, ds["thesis_failure_margin"].values, s=14, marker="v",
                   facecolors="none", edgecolors="C2", label="Table 3-5, any one absorber failed")
    feasible = ds["thesis_feasible"].values.astype(bool)
    for keep, face, label in ((feasible, "k", "Table 3-5 cases"), (~feasible, "none", "Table 3-5, constraint missed")):
        if keep.any():
            ax.scatter(ds["thesis_alpha_m"].values[keep], ds[f"thesis_{objective}"].values[keep], s=22,
                       facecolors=face, edgecolors="k", label=label)
    gain = ds["gain"].values
    if np.isfinite(gain).any():
        k = int(np.nanargmax(gain))
        at = (float(ds["alpha_m_limit"][k]), float(ds[f"verified_{objective}"][k]))
        ax.annotate(f"+{gain[k]:.3g} {ds[objective].attrs['units']} over Table 3-5", at, textcoords="offset points",
                    xytext=(-14, 6), ha="right", fontsize=7)
    ax.set_xlabel(f"Absorber mass ratio alpha_m (limit for the front); margin over {float(ds['rpm'][0]):g}-"
                  f"{float(ds['rpm'][-1]):g} RPM")
    ax.set_ylabel(f"{objective.replace('_', ' ')} ({ds[objective].attrs['units']})")
    ax.legend(fontsize=7, loc="center", bbox_to_anchor=(0.29, 0.4))  # between the mass columns
    fig.suptitle(f"Not a thesis figure: absorber design (S3, AFDD rotor), {ds.attrs['sense']} {objective}",
                 fontsize=9)
    return layout(fig)


def draw(datasets: dict, number: str):
    """Figure ``number`` of :data:`FIGURES` from ``{"ground_resonance"}``."""
    figure_spec(FIGURES, number, __name__)
    return front_figure(datasets["ground_resonance"])
