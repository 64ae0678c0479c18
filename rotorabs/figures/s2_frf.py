"""Thesis Figs 2-13, 2-14, 2-15: frequency responses of the rigid blade with the radial absorber.

Drawn from ``datasets["frf"]``, the :func:`rotorabs.studies.s2.frequency_response` dataset (frequency
in /rev; lag amplitude per unit lag forcing, absorber amplitude in %R per degree of lag).
"""

from __future__ import annotations

from rotorabs.figures.style import case_title, figure_spec, layout, subplots

FIGURES = {
    "2-13": {"kind": "frf_lag"},
    "2-14": {"kind": "frf_amplitudes"},
    "2-15": {"kind": "frf_ratio"},
}
"""Thesis figure number -> what it shows."""


def _absorber_mass(frf):
    """The (first) nonzero absorber mass ratio of an FRF dataset."""
    return [v for v in frf["alpha_m"].values if v > 0][0]


def _frf_title(frf):
    params = {k: float(frf[k]) for k in ("a", "zeta_a", "alpha_f")}
    return case_title(a=params["a"], zeta_a=params["zeta_a"], alpha_m=_absorber_mass(frf), alpha_f=params["alpha_f"])


def _finish_frf(fig, ax, xlim, ylabel, title, frf):
    ax.set_xlim(*xlim)
    ax.set_ylim(bottom=0)
    ax.set_xlabel("Frequency (/rev)")
    ax.set_ylabel(ylabel)
    ax.legend()
    ax.set_title(title + "\n" + _frf_title(frf))
    layout(fig)
    return fig


def frf_lag_figure(frf, ymax=10.0):
    """Fig 2-13: lag FRF magnitude with and without the absorber (``alpha_m = 0``)."""
    fig, ax = subplots(figsize=(6.0, 4.0))
    f = frf["frequency"].values
    for am in frf["alpha_m"].values:
        label = "Undamped case (no absorber)" if am == 0 else rf"With absorber ($\alpha_m$ = {am:g})"
        ax.plot(f, frf["lag_amplitude"].sel(alpha_m=am), label=label)
    ax.set_ylim(0, ymax)
    ax.set_xlim(f[0], f[-1])
    ax.set_xlabel("Frequency (/rev)")
    ax.set_ylabel(r"Frequency response magnitude, $\zeta_0/F_0$")
    ax.legend()
    ax.set_title("FRF of the blade lag amplitude\n" + _frf_title(frf))
    layout(fig)
    return fig


def frf_amplitudes_figure(frf, frequency_range=(0.0, 1.5)):
    """Fig 2-14: absorber and lag FRF magnitudes with the absorber (0-1.5 /rev as in the thesis)."""
    case = frf.sel(alpha_m=_absorber_mass(frf))
    fig, ax = subplots(figsize=(6.0, 4.0))
    f = frf["frequency"].values
    ax.plot(f, case["absorber_amplitude"], label=r"absorber, $x_0/F_0$")
    ax.plot(f, case["lag_amplitude"], label=r"blade lag, $\zeta_0/F_0$")
    return _finish_frf(fig, ax, frequency_range, "Frequency response magnitude",
                       "Frequency response: absorber and blade lag amplitude", frf)


def frf_ratio_figure(frf, frequency_range=(0.5, 1.5)):
    """Fig 2-15: absorber amplitude in %R per degree of lag vs frequency, 1/rev marked."""
    case = frf.sel(alpha_m=_absorber_mass(frf)).sel(frequency=slice(*frequency_range))
    fig, ax = subplots(figsize=(6.0, 4.0))
    ratio = case["absorber_per_lag"]
    ax.plot(case["frequency"].values, ratio, label=r"$x_0/\zeta_0$")
    at_1rev = float(ratio.interp(frequency=1.0))
    ax.plot([1.0], [at_1rev], "o", color="C3", label=f"Response at 1/rev: {at_1rev:.2f} %R/deg")
    return _finish_frf(fig, ax, frequency_range, "Absorber amplitude per degree of lag (%R/deg)",
                       "Absorber amplitude in %R per degree of lag motion", frf)


_DRAW = {"frf_lag": frf_lag_figure, "frf_amplitudes": frf_amplitudes_figure, "frf_ratio": frf_ratio_figure}


def draw(datasets: dict, number: str):
    """Thesis figure ``number`` (2-13, 2-14, 2-15) from ``{"frf": dataset}``."""
    return _DRAW[figure_spec(FIGURES, number, __name__)["kind"]](datasets["frf"])
