"""Two-degree-of-freedom rigid blade with a radial fluid-elastic absorber (thesis Eq. 6.2).

Coordinates ``q = [zeta, x_r / R]`` (``x_r`` the primary mass); nondimensional
time ``psi = Omega t``. Evaluated by numpy code generated
(:mod:`rotorabs.models.generated.fluid_elastic`) from
:func:`rotorabs.derivations.fluid_elastic.derive` for each spring convention
(``"retuned"``: ``alpha_f``, ``zeta_a`` describe the device's own rotating mode;
``"chapter2"``: the Chapter-2 spring and damper of the primary mass alone).
"""

from __future__ import annotations

import numpy as np

from rotorabs.models.generated import fluid_elastic as generated
from rotorabs.models.generated.fluid_elastic import SPRING_CONVENTIONS
from rotorabs.models.rigid_blade_radial import COORDINATES

__all__ = ["COORDINATES", "SPRING_CONVENTIONS", "matrices", "energy_weights", "static_offset",
           "coupling_factor", "effective_mass_factor"]


def _evaluate(spring, *args):
    """Generated outputs of the derivation for ``spring`` (one of :data:`SPRING_CONVENTIONS`)."""
    if spring not in SPRING_CONVENTIONS:
        raise ValueError(f"spring must be one of {SPRING_CONVENTIONS}")
    return getattr(generated, f"evaluate_{spring}")(*args)


def matrices(a, zeta_a, alpha_m, alpha_f, nu_zeta, zeta_L, mu_t, G, spring="retuned"):
    """Nondimensional ``M, C, K`` of shape ``(..., 2, 2)``, parameters broadcast.

    ``mu_t`` tuning mass / primary mass, ``G`` tuning-port area ratio; the
    other parameters as in :func:`rotorabs.models.rigid_blade_radial.matrices`
    with ``alpha_m`` the primary mass / blade mass.
    """
    out = _evaluate(spring, a, zeta_a, alpha_m, alpha_f, nu_zeta, zeta_L, mu_t, G)
    return out["M"], out["C"], out["K"]


def energy_weights(a, zeta_a, alpha_m, alpha_f, nu_zeta, zeta_L, mu_t, G, spring="retuned"):
    """Kinetic-energy weights of ``[zeta, x_r/R]`` in units of ``I_b Omega^2``, shape ``(..., 2)``."""
    return _evaluate(spring, a, zeta_a, alpha_m, alpha_f, nu_zeta, zeta_L, mu_t, G)["energy_weights"][..., 0]


def coupling_factor(mu_t, G):
    """``(m_ap - (G - 1) m_at) / m_ap``: the share of the Coriolis coupling that is left."""
    return 1.0 - (np.asarray(G) - 1.0) * np.asarray(mu_t)


def effective_mass_factor(mu_t, G):
    """``(m_ap + (G - 1)^2 m_at) / m_ap``: effective radial inertia of the device."""
    return 1.0 + (np.asarray(G) - 1.0) ** 2 * np.asarray(mu_t)


def static_offset(a, alpha_f, nu_zeta, mu_t, G, spring="retuned"):
    """Static primary-mass offset ``x_s / R`` under the centrifugal load (``K22 x = f2``).

    ``"retuned"``: ``x_s = (m_c / m_e) a / (alpha_f nu_zeta)^2`` -- the
    Chapter-2 offset scaled by coupling over effective mass; ``"chapter2"``:
    ``x_s = m_c a / (m_ap (alpha_f nu_zeta)^2 + m_ap - m_e)`` (negative
    denominator: the device diverges statically). NaN where ``K22 = 0``.
    """
    mc = coupling_factor(mu_t, G)
    me = effective_mass_factor(mu_t, G)
    w2 = (np.asarray(alpha_f) * np.asarray(nu_zeta)) ** 2
    k22 = me * w2 if spring == "retuned" else w2 + 1.0 - me
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(k22 != 0, np.asarray(a) * mc / np.where(k22 != 0, k22, 1.0), np.nan)
