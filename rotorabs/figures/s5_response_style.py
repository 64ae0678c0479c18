"""What the Chapter 5 response figure families share: views, numbering, cases, colours, axes.

Per (a, zeta_a) the thesis draws the baseline and one curve per alpha_m (0.01, 0.03, 0.05) over
the blade azimuth 0-360 deg (tip response in %R, root loads in lbf and ft-lbf), the spanwise loads
in four panels at psi = 45, 135, 225, 315 deg, the hub loads as bars of Fx, Fy, Fz, Mx, My, Mz.
Twelve views, each as nine BO-105 figures (Figs 5-6 ... 5-113, (a, zeta_a) with a fastest:
(0.3, 0.3), (0.5, 0.3), (0.7, 0.3), (0.3, 0.5), ...) and then one HART I figure per view (Figs
5-114 ... 5-125), as the thesis list of figures numbers them. The datasets are
:func:`rotorabs.studies.s5_response.bo105_absorber_sweep` and
:func:`~rotorabs.studies.s5_response.hart1_absorber_sweep` (keys ``bo105_sweep``, ``hart1_sweep``);
``alpha_m = 0`` there is the baseline.
"""

from __future__ import annotations

import numpy as np

from rotorabs.figures.style import A_ZETA_CASES

VIEWS = [
    ("tip", None, "Blade tip flap and lag responses"),
    ("absorber", None, "Absorber response"),
    ("root", "drag_shear", "Blade root drag shear"),
    ("root", "lag_moment", "Blade root lag bending moment"),
    ("root", "vertical_shear", "Blade root vertical shear"),
    ("root", "flap_moment", "Blade root flap bending moment"),
    ("root", "radial_shear", "Blade root radial shear"),
    ("spanwise", "drag_shear", "Spanwise drag shear"),
    ("spanwise", "vertical_shear", "Spanwise vertical shear"),
    ("spanwise", "radial_shear", "Spanwise radial shear"),
    ("hub", 0, "Steady hub loads"),
    ("hub", 4, "4/rev vibratory hub loads"),
]
"""The twelve views ``(family, quantity, title)``, in thesis order (quantity: a load, or the hub harmonic)."""

CASES = A_ZETA_CASES
"""(a, zeta_a) of the nine BO-105 figures of each view, in thesis order."""

HART1_CASE = (0.5, 0.3)
"""(a, zeta_a) of the HART I figures."""

SPAN_AZIMUTHS = (45.0, 135.0, 225.0, 315.0)
"""Azimuths (deg) of the four spanwise panels (thesis Figs 5-69 ... 5-95, 5-121 ... 5-123)."""


def _numbered():
    """Every response figure in thesis order: ``(number, family, spec)``."""
    out = []
    n = 6
    for family, quantity, title in VIEWS:
        for a, z in CASES:
            out.append((f"5-{n}", family, {"quantity": quantity, "dataset": "bo105_sweep", "a": a, "zeta_a": z,
                                           "title": f"{title} (a = {a}, zeta_a = {z})"}))
            n += 1
    for family, quantity, title in VIEWS:
        a, z = HART1_CASE
        out.append((f"5-{n}", family, {"quantity": quantity, "dataset": "hart1_sweep", "a": a, "zeta_a": z,
                                       "title": f"{title} (HART I rotor)"}))
        n += 1
    return out


def view_figures(family: str) -> dict:
    """Thesis figure number -> spec (``quantity`` where the view has one, ``dataset``, ``a``, ``zeta_a``,
    ``title``) of the views of ``family`` (``"tip"``, ``"absorber"``, ``"root"``, ``"spanwise"``, ``"hub"``)."""
    figures = {number: {k: v for k, v in spec.items() if v is not None}
               for number, fam, spec in _numbered() if fam == family}
    if not figures:
        raise KeyError(f"no Chapter 5 response view of family {family!r}")
    return figures


_COLOURS = {0.0: "k", 0.01: "tab:blue", 0.03: "tab:green", 0.05: "tab:red"}
_STYLES = {0.0: "-", 0.01: "--", 0.03: "-.", 0.05: ":"}
_EXTRA = ("tab:purple", "tab:orange", "tab:brown", "tab:olive")

UNITS = {"drag_shear": "lbf", "vertical_shear": "lbf", "radial_shear": "lbf", "lag_moment": "ft-lbf",
         "flap_moment": "ft-lbf"}
"""Unit of each load as the thesis plots it."""
YLABEL = {"drag_shear": "Drag Shear", "vertical_shear": "Vertical Shear", "radial_shear": "Radial Shear",
          "lag_moment": "Lag Bending Moment", "flap_moment": "Flap Bending Moment"}
"""Axis name of each load."""


def colour(m):
    """Line colour of absorber mass ratio ``m`` (black baseline, thesis colours for 0.01/0.03/0.05)."""
    return _COLOURS.get(round(m, 6), _EXTRA[int(1e6 * m) % len(_EXTRA)])


def style(m):
    """Line style of absorber mass ratio ``m``."""
    return _STYLES.get(round(m, 6), "-")


def label(m):
    """Legend label of absorber mass ratio ``m`` (``Baseline`` for 0)."""
    return "Baseline" if m == 0 else f"alpha_m = {m:g}"


def case(ds, spec):
    """The ``(a, zeta_a)`` case of ``spec`` in a sweep dataset (nearest grid point)."""
    return ds.sel(a=spec["a"], zeta_a=spec["zeta_a"], method="nearest")


def closed(psi, y):
    """Close the periodic curve at 360 deg: ``psi`` (deg) and ``y`` with their first point appended."""
    return np.append(psi, 360.0), np.append(y, y[..., :1], axis=-1)


def azimuth_axis(ax):
    """Blade azimuth 0-360 deg x axis, ticks every 45 deg."""
    ax.set_xlim(0.0, 360.0)
    ax.set_xticks(np.arange(0, 361, 45))
    ax.set_xlabel("Blade Azimuth, psi (deg)")
    ax.grid(True, alpha=0.3)
