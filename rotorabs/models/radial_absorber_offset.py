"""Two-degree-of-freedom rigid blade with a radial absorber and a lag hinge offset (Eq. 4.1).

Coordinates ``q = [zeta, x_r / R]``; nondimensional time ``psi = Omega t``.
Evaluated by numpy code generated from
:func:`rotorabs.derivations.rigid_blade_offset.derive_radial`
(:func:`rotorabs.models.generated.rigid_blade_offset.evaluate_radial`):
the Chapter 2 matrices (:mod:`rotorabs.models.rigid_blade_radial`) with ``a``
replaced by ``a - e``.
"""

from __future__ import annotations

from rotorabs.models.chordwise_absorber import COORDINATES
from rotorabs.models.generated.rigid_blade_offset import evaluate_radial

__all__ = ["COORDINATES", "matrices", "energy_weights"]


def matrices(a, e, zeta_a, alpha_m, alpha_f, nu_zeta, zeta_L=0.0):
    """Nondimensional ``M, C, K`` of shape ``(..., 2, 2)``, parameters broadcast.

    ``a`` absorber radial position / R, ``e`` lag hinge offset / R; the other
    parameters as in :func:`rotorabs.models.chordwise_absorber.matrices`.
    """
    out = evaluate_radial(a, e, zeta_a, alpha_m, alpha_f, nu_zeta, zeta_L)
    return out["M"], out["C"], out["K"]


def energy_weights(a, e, zeta_a, alpha_m, alpha_f, nu_zeta, zeta_L=0.0):
    """Kinetic-energy weights of ``[zeta, x_r/R]`` in units of ``I_b Omega^2``, shape ``(..., 2)``."""
    return evaluate_radial(a, e, zeta_a, alpha_m, alpha_f, nu_zeta, zeta_L)["energy_weights"][..., 0]
