"""Thesis Figs 3-3 ... 3-21: ground resonance, modal frequencies (Hz) and decay rates (1/s) vs RPM.

Drawn from ``datasets = {"sweep": ..., "baseline": ...}``, the :func:`rotorabs.studies.s3.rpm_sweep`
datasets of the absorber cases and of the rotor without absorber (dimensional: rotor speed in
RPM). Fig 3-3 is the baseline alone; Figs 3-4 ... 3-21 one absorber case each against the
baseline (black, as in the thesis).
"""

from __future__ import annotations

from rotorabs.figures.style import case_title, figure_spec, layout, panel_label, subplots

_CASES = [(a, z, m) for z in (0.3, 0.5) for a in (0.3, 0.5, 0.7) for m in (0.01, 0.03, 0.05)]
FIGURES = {"3-3": {"kind": "baseline"},
           **{f"3-{4 + k}": {"kind": "case", "a": a, "zeta_a": z, "alpha_m": m} for k, (a, z, m) in enumerate(_CASES)}}
"""Thesis figure number -> kind and parameters (thesis order: zeta_a, then a, then alpha_m)."""

_SHOWN = {"regressing_lag": ("C0", "Regressing lag mode"), "body_roll": ("C3", "Roll mode"),
          "body_pitch": ("C2", "Pitch mode"), "regressing_absorber": ("C1", "Regressing absorber mode")}
_BASELINE_STYLE = {"regressing_lag": "--", "body_roll": ":", "body_pitch": "-."}
"""Line style of each baseline mode (all black, as in the thesis)."""
BASELINE_RANGES = {"rpm": (200.0, 900.0), "frequency": (0.0, 7.0), "decay": (-0.5, 5.0)}
"""Axis ranges of the thesis' Fig 3-3 (the only part of its curves that survives)."""
CASE_RANGES = {"rpm": (500.0, 1000.0), "frequency": (0.0, 15.0), "decay": (-0.5, 4.0)}
"""Figs 3-4 ... 3-21: the thesis' 500-900 RPM, extended to show the absorber's static divergence."""


def _panels(title):
    fig, (ax_f, ax_d) = subplots(2, 1, figsize=(6.5, 8.0), sharex=True)
    fig.suptitle(title)
    return fig, ax_f, ax_d


def _decorate(ax_f, ax_d, ranges, divergence_rpm=None):
    ax_f.set_ylabel("Frequency (Hz)")
    ax_f.set_ylim(*ranges["frequency"])
    panel_label(ax_f, "(a) Modal frequencies")
    ax_d.axhspan(-1.0, 0.0, color="0.9", zorder=0)
    ax_d.text(ranges["rpm"][0] + 10, -0.35, "Unstable", fontsize=8, color="0.3")
    ax_d.axhline(0.0, color="k", lw=0.6)
    ax_d.set_ylim(*ranges["decay"])
    ax_d.set_ylabel("Decay rate (1/s)")
    ax_d.set_xlabel("Rotor speed (RPM)")
    ax_d.set_xlim(*ranges["rpm"])
    panel_label(ax_d, "(b) Modal decay rates")
    if divergence_rpm is not None:
        for ax in (ax_f, ax_d):
            ax.axvline(divergence_rpm, color="0.4", ls=":", lw=1.0)
        ax_d.annotate("absorber static\ndivergence", (divergence_rpm, 0.85 * ranges["decay"][1]), xytext=(-70, 0),
                      textcoords="offset points", fontsize=7, color="0.3")
    ax_f.legend(fontsize=7, loc="upper left")


def _plot_modes(ax_f, ax_d, ds, modes, baseline):
    rpm = ds["rpm"].values
    for mode in modes:
        colour, label = _SHOWN[mode]
        sel = ds.sel(mode=mode)
        style = dict(color="k", lw=1.0, ls=_BASELINE_STYLE[mode]) if baseline else dict(color=colour, lw=1.6)
        name = f"{label}, baseline" if baseline else label
        ax_f.plot(rpm, sel["frequency"], label=name, **style)
        ax_d.plot(rpm, sel["decay_rate"], **style)


def baseline_figure(baseline):
    """Fig 3-3: baseline modal frequencies and decay rates vs RPM.

    The thesis compares with Bousman's AFDD theory and experiment; no public table of
    those curves exists (only the thesis' axis ranges survive), so only the present
    analysis is drawn and the figure says so.
    """
    fig, ax_f, ax_d = _panels("Baseline (no absorber): modal frequencies and decay rates vs RPM")
    modes = ("regressing_lag", "body_roll", "body_pitch")
    rpm = baseline["rpm"].values
    for mode in modes:
        colour, label = _SHOWN[mode]
        sel = baseline.sel(mode=mode)
        ax_f.plot(rpm, sel["frequency"], color=colour, label=f"{label} (current analysis)")
        ax_d.plot(rpm, sel["decay_rate"], color=colour)
    _decorate(ax_f, ax_d, BASELINE_RANGES)
    ax_d.text(0.98, 0.95, "AFDD theory and experiment (Bousman) not drawn:\n"
              "no public table of the measured curves was found", transform=ax_d.transAxes,
              ha="right", va="top", fontsize=7, color="0.3")
    layout(fig)
    return fig


def case_figure(sweep, baseline, a, zeta_a, alpha_m):
    """Figs 3-4 ... 3-21: one absorber case (colour) against the baseline (black)."""
    case = sweep.sel(a=a, zeta_a=zeta_a, alpha_m=alpha_m)
    fig, ax_f, ax_d = _panels("Modal frequencies and decay rates vs RPM\n"
                              + case_title(a=a, zeta_a=zeta_a, alpha_m=alpha_m))
    _plot_modes(ax_f, ax_d, case, tuple(_SHOWN), baseline=False)
    _plot_modes(ax_f, ax_d, baseline, ("regressing_lag", "body_roll", "body_pitch"), baseline=True)
    _decorate(ax_f, ax_d, CASE_RANGES, float(sweep["divergence_rpm"]))
    layout(fig)
    return fig


def draw(datasets: dict, number: str):
    """Thesis figure ``number`` (3-3 ... 3-21) from ``{"sweep", "baseline"}`` (3-3 needs only the baseline)."""
    spec = figure_spec(FIGURES, number, __name__)
    if spec.pop("kind") == "baseline":
        return baseline_figure(datasets["baseline"])
    return case_figure(datasets["sweep"], datasets["baseline"], **spec)
