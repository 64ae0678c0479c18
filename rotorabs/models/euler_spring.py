"""Euler (post-buckled) spring for the radial absorber (thesis Section 6.2.2-6.2.3, Eq. 6.6, Fig. 6-7).

A slender column of bending stiffness ``EI`` and length ``L`` carries the
absorber's centrifugal load in compression. Below the critical load (Eq. 6.6)

    P_cr = pi^2 EI / L^2          (pinned-pinned; 4 x for clamped-clamped)

it is stiff (axial stiffness ``k_pre``); past it the column buckles and its
force grows only slowly with the end shortening ``Delta``. The exact
pinned-pinned elastica (Timoshenko & Gere, *Theory of Elastic Stability*,
2nd ed., 1961, Sec. 2.7) in the modulus ``k = sin(alpha/2)`` (``alpha`` the
end slope) gives

    P / P_cr = (2 K(k) / pi)^2,     Delta / L = 2 (1 - E(k) / K(k)),

with ``K``, ``E`` the complete elliptic integrals; to first order
``P = P_cr (1 + Delta / (2 L))``, an almost linear post-buckled branch of
slope ``k_post = P_cr / (2 L)`` (Fig. 6-6). The absorber displacement ``x``
shortens the column (the spring sits outboard of the mass, Fig. 6-8).

Design used here (assumption, the thesis gives none): at each rotor speed
the critical load is ``margin`` times the centrifugal load at the
equilibrium, so the absorber sits on the post-buckled branch, and at full
speed the post-buckled slope is the tuned stiffness of Eq. 6.5. Both
conditions fix ``L0 = P_cr0 / (2 k_tuned)`` and ``EI = P_cr0 L0^2 / pi^2``.
Off design the column length is either fixed (``"fixed_length"``) or
shortened with speed so that ``P_cr`` follows ``margin`` times the load
(``"variable_length"``, the concept of Fig. 6-8: ``L = L0 sqrt(P_cr0 / P_cr)``).
"""

from __future__ import annotations

import numpy as np

__all__ = ["critical_load", "elastica", "post_buckled_stiffness", "force", "tangent_stiffness"]


def critical_load(EI, L, ends="pinned"):
    """Eq. 6.6: ``pi^2 EI / L^2`` for pinned ends, four times that for clamped ends."""
    factor = {"pinned": 1.0, "clamped": 4.0}[ends]
    return factor * np.pi**2 * np.asarray(EI) / np.asarray(L) ** 2


def elastica(modulus):
    """Exact pinned-pinned post-buckling: ``(P / P_cr, Delta / L)`` for elliptic modulus ``k`` (< 1)."""
    from scipy.special import ellipe, ellipk  # here: only the Euler-spring job needs scipy.special

    m = np.asarray(modulus, dtype=float) ** 2  # scipy takes the parameter m = k^2
    K, E = ellipk(m), ellipe(m)
    return (2.0 * K / np.pi) ** 2, 2.0 * (1.0 - E / K)


def post_buckled_stiffness(P_cr, L):
    """First-order post-buckled slope ``dP / dDelta = P_cr / (2 L)``."""
    return np.asarray(P_cr) / (2.0 * np.asarray(L))


def force(x, P_cr, L, k_pre, exact=True, n=2001):
    """Spring force at shortening ``x`` (>= 0): ``k_pre x`` up to ``P_cr``, then the post-buckled branch.

    ``exact`` uses the elastica (interpolated on ``n`` moduli up to 0.7, a
    end slope of about 89 deg); otherwise the first-order line. ``P_cr``,
    ``L``, ``k_pre`` are scalars.
    """
    x = np.asarray(x, dtype=float)
    x_cr = P_cr / k_pre
    delta = np.maximum(x - x_cr, 0.0)
    if exact:
        p, d = elastica(np.linspace(0.0, 0.7, n))
        post = P_cr * np.interp(delta / L, d, p)
    else:
        post = P_cr * (1.0 + delta / (2.0 * L))
    return np.where(x <= x_cr, k_pre * x, post)


def tangent_stiffness(x, P_cr, L, k_pre):
    """Local slope: ``k_pre`` before buckling, ``P_cr / (2 L)`` on the (first-order) post-buckled branch."""
    x = np.asarray(x, dtype=float)
    return np.where(x < np.asarray(P_cr) / k_pre, k_pre, post_buckled_stiffness(P_cr, L))
