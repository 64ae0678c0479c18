"""``6-fluid-elastic-map`` (not a thesis figure): lag damping of the radial fluid-elastic absorber (Eq. 6.2).

Drawn from ``datasets["fluid_elastic"]``, the :func:`rotorabs.studies.s6.fluid_elastic` dataset
(nondimensional: damping in % of critical over tuning-mass ratio ``mu_t`` and port area ratio ``G``,
static offset in R). The thesis has no figure of it: Section 6.1 quotes one number.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from rotorabs.figures.style import figure_spec

FIGURES = {"6-fluid-elastic-map": {"spring": "retuned", "static_limit": 0.017}}
"""Figure id -> spring convention drawn and the static-offset limit (R) outlined."""


def fluid_map_figure(ds, spring="retuned", static_limit=0.017):
    """Not a thesis figure: fluid-elastic lag damping over (mu_t, G), one panel per ``a``."""
    case = ds.sel(spring=spring)
    extra = [d for d in case["damping_ratio"].dims if d not in ("a", "mu_t", "G", "mode")]
    case = case.isel({d: 0 for d in extra})
    a_values = np.atleast_1d(case["a"].values)
    fig, axes = plt.subplots(1, a_values.size, figsize=(4.0 * a_values.size + 1.0, 4.0), squeeze=False,
                             sharey=True)
    lag = 100 * case["damping_ratio"].sel(mode="lag")
    levels = np.linspace(0, max(1.0, float(lag.max())), 15)
    for ax, a in zip(axes[0], a_values, strict=True):
        sel = lag.sel(a=a) if "a" in lag.dims else lag
        off = case["static_offset"].sel(a=a) if "a" in case["static_offset"].dims else case["static_offset"]
        mu, G = case["mu_t"].values, case["G"].values
        cs = ax.contourf(G, mu, sel.transpose("mu_t", "G").values, levels=levels, cmap="viridis")
        ax.contour(G, mu, np.abs(off.transpose("mu_t", "G").values), levels=[static_limit], colors="w",
                   linewidths=1.2)
        cf = case["coupling_factor"].sel(a=a) if "a" in case["coupling_factor"].dims else case["coupling_factor"]
        ax.contour(G, mu, cf.transpose("mu_t", "G").values, levels=[0.0], colors="r",
                   linewidths=0.8, linestyles="--")
        ax.set_yscale("log")
        ax.set_xlabel("Tuning-port area ratio G")
        ax.set_title(f"a = {float(a):g}")
    axes[0, 0].set_ylabel(r"Tuning-mass ratio $\mu_t = m_{at}/m_{ap}$")
    fig.colorbar(cs, ax=axes[0].tolist(), label="Lag-mode damping (%)")
    fig.suptitle(f"Not a thesis figure: radial fluid-elastic absorber ({spring} spring), lag damping; "
                 f"white: |x_s| = {static_limit:g} R, red dashed: coupling cancelled", fontsize=9)
    return fig


def draw(datasets: dict, number: str):
    """Figure ``number`` (6-fluid-elastic-map) from ``{"fluid_elastic": dataset}``."""
    spec = figure_spec(FIGURES, number, __name__)
    return fluid_map_figure(datasets["fluid_elastic"], **spec)
