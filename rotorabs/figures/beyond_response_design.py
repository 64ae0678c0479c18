"""Beyond the thesis (its Sections 7.2.2 and 7.2.4), figure ``beyond-response-design``: the absorber designed on the S5
aeroelastic response in forward flight (the 4/rev hub loads, the absorber's stroke and the lag damping).

Drawn from ``datasets = {"response_design", "response_front"}``: the
:func:`rotorabs.studies.beyond_response_design.response_design` dataset (the BO-105-type blade at its baseline
trim, mu = 0.35) and the :func:`rotorabs.studies.beyond_response_design.response_front` front of lag damping
against the hub loads: hub load index in lbf, absorber stroke ``max |x| / R`` drawn in percent of R, lag damping
ratio as a fraction drawn in percent of critical.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from rotorabs.figures.style import figure_spec, layout, panel_label

FIGURES = {
    "beyond-response-design": {
        "title": "Absorber design on the S5 aeroelastic response (BO-105-type blade at its trim, mu = 0.35): the 4/rev "
                 "hub load index against the lag damping and against the absorber stroke, the Table 5-3 cases, the "
                 "optimum under the limits, the front of the most lag damping within each hub load limit (every "
                 "variable free) and the blade without absorber"},
}
"""Figure id -> spec (not thesis figures)."""


def _limit(ds, name):
    """``(lower, upper)`` of constraint ``name`` from the dataset's ``constraints`` attribute (NaN: none)."""
    for item in ds.attrs["constraints"].split("; "):
        key, _, interval = item.partition(" in ")
        if key == name:
            low, high = (float(v) for v in interval.strip("[]").split(", "))
            return low, high
    return np.nan, np.nan


def design_figure(ds, front):
    """(a) hub load index (lbf) vs lag damping (% critical), (b) vs absorber stroke (% R): Table 5-3 cases (filled:
    within the limits), the optimum (plain study, star), the front's designs (plain study, line; in (a) the front,
    in (b) their strokes), the blade without absorber (dashed), the limits (dotted)."""
    fig, (ax_d, ax_s) = plt.subplots(1, 2, figsize=(8.0, 4.4), sharey=True)
    feasible_front = front["feasible"].values.astype(bool)
    for ax, name in ((ax_d, "elastic_lag_damping_ratio"), (ax_s, "absorber_stroke")):
        ax.plot(100 * front[f"verified_{name}"].values[feasible_front],
                front["verified_hub_load_index"].values[feasible_front], "s-", color="C2", ms=4, lw=1.2,
                label="front: most lag damping per hub load limit")
    feasible = ds["thesis_feasible"].values.astype(bool)
    load = ds["thesis_hub_load_index"].values
    for ax, x, opt, name, scale in ((ax_d, ds["thesis_elastic_lag_damping_ratio"].values,
                                     ds["verified_elastic_lag_damping_ratio"], "elastic_lag_damping_ratio", 100.0),
                                    (ax_s, ds["thesis_absorber_stroke"].values, ds["verified_absorber_stroke"],
                                     "absorber_stroke", 100.0)):
        for keep, face, label in ((feasible, "C0", "Table 5-3 cases within the limits"),
                                  (~feasible, "none", "Table 5-3 cases outside them")):
            if keep.any():
                ax.scatter(scale * x[keep], load[keep], s=22, facecolors=face, edgecolors="C0", label=label)
        ax.plot(scale * float(opt), float(ds["verified_hub_load_index"]), "*", color="C3", ms=13,
                label="optimum (plain study)")
        ax.axhline(float(ds["baseline_hub_load_index"]), color="k", ls="--", lw=1, label="no absorber")
        limits = [v for v in _limit(ds, name) if np.isfinite(v)]
        for k, limit in enumerate(limits):  # one legend entry for a two-sided limit
            ax.axvline(scale * limit, color="0.4", ls=":", lw=1.2, label="_limit" if k else "limit")
    ax_d.set_xlabel("Lag-mode damping, in vacuo (% critical)")
    ax_s.set_xlabel("Absorber stroke max |x| at the flight condition (% R)")
    ax_d.set_ylabel("4/rev hub load index (lbf)")
    ax_d.legend(fontsize=7, loc="upper right", bbox_to_anchor=(1.0, 0.9))  # the empty band below the 220 lbf cases
    panel_label(ax_d, "(a) Hub loads vs lag damping")
    panel_label(ax_s, "(b) Hub loads vs absorber stroke")
    text = ", ".join(f"{v} = {float(ds[v]):.3f}" for v in ("a", "zeta_a", "alpha_m", "alpha_f"))
    fig.suptitle(f"Not a thesis figure: absorber design on the aeroelastic response, {ds.attrs['sense']} "
                 f"{ds.attrs['objective']}\noptimum {text}", fontsize=9)
    return layout(fig)


def draw(datasets: dict, number: str):
    """Figure ``number`` of :data:`FIGURES` from ``{"response_design", "response_front"}``."""
    figure_spec(FIGURES, number, __name__)
    return design_figure(datasets["response_design"], datasets["response_front"])
