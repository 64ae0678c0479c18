"""Two-degree-of-freedom rigid blade with a radial absorber (thesis Eq. 2.16).

Coordinates ``q = [zeta, x_r / R]`` (lag angle in rad, absorber displacement
by rotor radius); nondimensional time ``psi = Omega t``, so eigenvalues are in
1/rev. The matrices are evaluated by :mod:`rotorabs.models.generated.rigid_blade_radial`,
numpy code generated from the sympy derivation
:mod:`rotorabs.derivations.rigid_blade_radial`, the single source of the model.
"""

from __future__ import annotations

import numpy as np

from rotorabs.models.generated import rigid_blade_radial as generated

COORDINATES = ("lag", "absorber")
"""Names of the two coordinates, in matrix order."""


def matrices(a, zeta_a, alpha_m, alpha_f, nu_zeta, zeta_L=0.0):
    """Nondimensional ``M, C, K`` of shape ``(..., 2, 2)``, parameters broadcast.

    Parameters
    ----------
    a : absorber radial position / R.
    zeta_a : absorber damping ratio (of its isolated rotating mode).
    alpha_m : absorber mass / blade mass.
    alpha_f : absorber rotating natural frequency / rotating lag frequency.
    nu_zeta : rotating lag frequency, /rev.
    zeta_L : blade lag structural damping ratio.
    """
    out = generated.evaluate(a, zeta_a, alpha_m, alpha_f, nu_zeta, zeta_L)
    return out["M"], out["C"], out["K"]


def energy_weights(a, zeta_a, alpha_m, alpha_f, nu_zeta, zeta_L=0.0):
    """Kinetic-energy weights of ``[zeta, x_r/R]`` in units of ``I_b Omega^2``, shape ``(..., 2)``."""
    return generated.evaluate(a, zeta_a, alpha_m, alpha_f, nu_zeta, zeta_L)["energy_weights"][..., 0]


def static_offset(a, alpha_f, nu_zeta):
    """Static absorber offset ``x_s / R`` under the centrifugal load with the tuned spring.

    From the absorber row at rest: ``(alpha_f nu_zeta)^2 x = a`` (Eq. 2.16
    right-hand side), i.e. ``x = a / (alpha_f nu_zeta)^2``.
    """
    return np.asarray(a) / (np.asarray(alpha_f) * np.asarray(nu_zeta)) ** 2
