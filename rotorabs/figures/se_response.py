"""Thesis Figs E-4 ... E-14: lag-only HART I blade with the radial absorber under a tip force.

Drawn from ``datasets["response"]``, the :func:`rotorabs.studies.se.response` dataset: lag mode
shapes (E-4), tip and absorber responses in cm (E-5, E-6), root and absorber-station loads over the
azimuth (E-7 ... E-9, E-13, E-14) and radial load distributions (E-10 ... E-12), with and without
the absorber; loads nondimensional (see :mod:`rotorabs.figures.se_style`).
"""

from __future__ import annotations

from rotorabs.figures import se_style
from rotorabs.figures.style import figure_spec, subplots

FIGURES = {
    "E-4": {"kind": "mode_shapes", "title": "First three lag mode shapes"},
    "E-5": {"kind": "tip", "title": "Blade tip response - with and without absorber"},
    "E-6": {"kind": "tip_absorber", "title": "Blade tip and absorber responses"},
    "E-7": {"kind": "root", "variable": "root_drag_shear",
            "ylabel": "Blade root in-plane shear", "title": "Blade root drag shear force - with and without absorber"},
    "E-8": {"kind": "root", "variable": "root_lag_moment",
            "ylabel": "Blade root lag bending moment", "title": "Blade root lag moment - with and without absorber"},
    "E-9": {"kind": "azimuth", "variable": "root_axial_force",
            "ylabel": "Blade root axial force", "title": "Blade root axial force - with and without absorber"},
    "E-10": {"kind": "radial", "variable": "axial_force", "ylabel": "Axial force",
             "title": "Radial distribution of axial force - with and without absorber"},
    "E-11": {"kind": "radial", "variable": "drag_shear", "ylabel": "In-plane shear",
             "title": "Radial distribution of drag shear force - with and without absorber"},
    "E-12": {"kind": "radial", "variable": "lag_moment", "ylabel": "Lag bending moment",
             "title": "Radial distribution of lag bending moment - with and without absorber"},
    "E-13": {"kind": "azimuth", "variable": "absorber_station_drag_shear",
             "ylabel": "In-plane shear force at absorber location",
             "title": "Drag shear force at absorber location - with and without absorber"},
    "E-14": {"kind": "azimuth", "variable": "absorber_station_axial_force",
             "ylabel": "Axial force at absorber location",
             "title": "Axial force at absorber location - with and without absorber"},
}
"""Thesis figure number -> kind, variable, axis label and title (thesis list of figures)."""

_CONFIG = {"without_absorber": ("Without absorber", "-", "C0"), "with_absorber": ("With absorber", "--", "C3")}
_METHOD = {"force_summation": ("force summation", None), "reaction_force": ("reaction force", "o"),
           "constraint": ("FE constraint", "x")}


def mode_shape_figure(ds, title):
    """Fig E-4: first three lag mode shapes (unit tip deflection), without and with the absorber."""
    fig, ax = subplots(figsize=(6.0, 4.0))
    r = ds["r"].values
    for c, (label, ls, _) in _CONFIG.items():
        for i, mode in enumerate(ds["mode"].values):
            f = float(ds["mode_frequency"].sel(configuration=c, mode=mode))
            ax.plot(r, ds["mode_shape"].sel(configuration=c, mode=mode), ls=ls, color=f"C{i}", lw=1.4,
                    label=f"{label}, {mode} ({f:.2f} Hz)")
    ax.set_xlim(0.0, 1.0)
    ax.set_xlabel("Spanwise position (r/R)")
    ax.set_ylabel("Lag deflection / tip deflection")
    return se_style.finish(fig, ax, title)


def tip_figure(ds, title):
    """Fig E-5: tip lag response (cm) with and without the absorber."""
    fig, ax = subplots(figsize=(6.0, 4.0))
    psi = ds["psi"].values
    for c, (label, ls, color) in _CONFIG.items():
        ax.plot(psi, 100.0 * ds["tip_response"].sel(configuration=c), ls=ls, color=color, lw=1.6, label=label)
    se_style.azimuth_axis(ax)
    ax.set_ylabel("Blade tip response (cm)")
    return se_style.finish(fig, ax, title)


def tip_absorber_figure(ds, title):
    """Fig E-6: tip response and absorber position ``x_s + x`` (cm), with the absorber."""
    fig, ax = subplots(figsize=(6.0, 4.0))
    psi = ds["psi"].values
    w = ds.sel(configuration="with_absorber")
    ax.plot(psi, 100.0 * w["tip_response"], "-", color="C0", lw=1.6, label="Blade tip response")
    ax.plot(psi, 100.0 * w["absorber_response"], "--", color="C3", lw=1.6,
            label="Absorber response (from its station, incl. static offset)")
    se_style.azimuth_axis(ax)
    ax.set_ylabel("Response (cm)")
    return se_style.finish(fig, ax, title)


def root_figure(ds, variable, ylabel, title):
    """Figs E-7, E-8: a root load by the three methods, with and without the absorber."""
    fig, ax = subplots(figsize=(6.0, 4.0))
    psi = ds["psi"].values
    for c, (label, ls, color) in _CONFIG.items():
        for m, (mlabel, marker) in _METHOD.items():
            y = ds[variable].sel(configuration=c, load_method=m).values
            if marker is None:
                ax.plot(psi, y, ls=ls, color=color, lw=1.6, label=f"{label}, {mlabel}")
            else:
                ax.plot(psi, y, ls="none", color=color, marker=marker, mfc="none", markevery=6,
                        label=f"{label}, {mlabel}")
    se_style.azimuth_axis(ax)
    ax.set_ylabel(ylabel)
    return se_style.finish(fig, ax, title)


def azimuth_figure(ds, variable, ylabel, title):
    """Figs E-9, E-13, E-14: a load over the azimuth with and without the absorber."""
    fig, ax = subplots(figsize=(6.0, 4.0))
    psi = ds["psi"].values
    for c, (label, ls, color) in _CONFIG.items():
        ax.plot(psi, ds[variable].sel(configuration=c), ls=ls, color=color, lw=1.6, label=label)
    se_style.azimuth_axis(ax)
    ax.set_ylabel(ylabel)
    return se_style.finish(fig, ax, title)


def radial_figure(ds, variable, ylabel, title):
    """Figs E-10 ... E-12: radial distributions at psi = 0 and 180 deg, with and without the absorber."""
    fig, ax = subplots(figsize=(6.0, 4.0))
    r = ds["r"].values
    markers = {0.0: None, 180.0: "o"}
    for c, (label, ls, color) in _CONFIG.items():
        for cut in ds["psi_cut"].values:
            marker = markers.get(float(cut), "s")
            ax.plot(r, ds[variable].sel(configuration=c, psi_cut=cut), ls=ls, color=color, lw=1.4,
                    marker=marker, markevery=5, mfc="none", label=f"{label}, psi = {cut:.0f} deg")
    ax.set_xlim(0.0, 1.0)
    ax.set_xlabel("Spanwise position (r/R)")
    ax.set_ylabel(ylabel)
    return se_style.finish(fig, ax, title)


_DRAW = {"mode_shapes": mode_shape_figure, "tip": tip_figure, "tip_absorber": tip_absorber_figure,
         "root": root_figure, "azimuth": azimuth_figure, "radial": radial_figure}


def draw(datasets: dict, number: str):
    """Thesis figure ``number`` (E-4 ... E-14) from ``{"response": dataset}``."""
    spec = figure_spec(FIGURES, number, __name__)
    kind = spec.pop("kind")
    spec["title"] = se_style.title(number, spec)
    return _DRAW[kind](datasets["response"], **spec)
