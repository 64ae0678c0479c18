"""Rigid blade lagging about a hub-centre hinge with a radial absorber (thesis Ch. 2, Eq. 2.16).

Kinematics (thesis Section 2.2, Fig. 2-1): the rotating frame turns at a
constant ``Omega`` about the shaft; the blade, a uniform rigid rod of mass per
length ``m`` and radius ``R``, lags by ``zeta`` (positive against the rotation)
about a spring-restrained hinge on the shaft axis (no offset). The absorber, a
point mass ``m_a``, slides along the blade at ``a + x_r`` on a spring ``k_a``
and damper ``c_a``.

This is the radial model of :mod:`rotorabs.derivations.rigid_blade_offset`
(Lagrange's equations of the rotating-frame kinetic energy, linearised about
``zeta = x_r = 0``) with the hinge offset ``e = 0``; the ordering scheme of
Table 2-1 keeps terms to second order, which for the linear system means first
order in the motions.

Nondimensionalisation (Eqs. 2.11, 2.15): time ``psi = Omega t``, lengths by
``R``; the lag equation is divided by ``I_b Omega^2`` with ``I_b = m R^3 / 3``,
the absorber equation by ``m_a R Omega^2``, and

* ``nu_zeta^2 = k_zeta / (I_b Omega^2)`` (rotating lag frequency, /rev),
* ``zeta_L = c_zeta / (2 I_b omega_zeta)`` (blade lag damping ratio),
* ``omega_a^2 = k_a / m_a - Omega^2`` (absorber rotating frequency),
* ``alpha_f = omega_a / omega_zeta``, ``alpha_m = m_a / (m R)``,
* ``zeta_a = c_a / (2 m_a omega_a)``.

The result is Eq. 2.16: ``M q** + C q* + K q = f`` with ``q = [zeta, x_r / R]``.
"""

from __future__ import annotations

from functools import cache

from rotorabs.derivations.rigid_blade_offset import RADIAL_PARAMETERS, derive_radial

_E = RADIAL_PARAMETERS[1]
PARAMETERS = tuple(p for p in RADIAL_PARAMETERS if p is not _E)
"""Nondimensional parameters ``a, zeta_a, alpha_m, alpha_f, nu_zeta, zeta_L``, in generated-function order."""


@cache
def derive():
    """Linear nondimensional matrices of the hub-hinge model.

    Returns
    -------
    dict with sympy matrices ``M``, ``C``, ``K`` (2 x 2), the forcing ``f``
    (2 x 1: static centrifugal load on the absorber, lag moment omitted) and
    ``energy_weights`` (the kinetic-energy Hessian diagonal in units of
    ``I_b Omega^2``, used to measure modal participation).
    """
    return {k: v.subs(_E, 0) for k, v in derive_radial().items()}
