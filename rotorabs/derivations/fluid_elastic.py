"""Rigid blade with a radial fluid-elastic absorber (thesis Section 6.1, Eqs. 6.1, 6.2).

Kinematics as in :mod:`rotorabs.derivations.rigid_blade_offset` with the hinge
at the hub (``e = 0``): the blade, a uniform rigid rod of line density ``m``
and radius ``R``, lags by ``zeta`` about a spring-restrained hub hinge;
``b1 = (cos zeta, -sin zeta)`` points along the blade in the rotating frame.

The fluid-elastic absorber (Fig. 6-2, after Kang / Smith et al. [43-45]) is a
primary mass ``m_ap`` on the elastomer spring ``k_a`` and damper ``c_a``,
sliding radially at ``a + x_r``, and a tuning (fluid) mass ``m_at`` at the same
station, linked to it through the tuning port (area ratio ``G = b/a``) by the
kinematic constraint of Eq. 6.1,

    x_t = -(G - 1) x_r ,

so the device keeps one degree of freedom. Lagrange's equations of the
rotating-frame kinetic energy of the rod and both point masses, linearised
about ``zeta = x_r = 0``, give Eq. 6.2: the effective radial inertia is
``m_ap + (G - 1)^2 m_at``, the lag inertia gains ``(m_ap + m_at) a^2``, while the
Coriolis couplings and the static centrifugal load carry
``m_ap - (G - 1) m_at``: a tuning mass moving against the primary mass cancels
part of the coupling.

Nondimensionalisation as Chapter 2 (``psi = Omega t``, lengths by ``R``, lag
row by ``I_b Omega^2`` with ``I_b = m R^3 / 3``, absorber row by
``m_ap R Omega^2``), with

* ``alpha_m = m_ap / (m R)`` (primary mass ratio, the Chapter-2 absorber mass),
* ``mu_t = m_at / m_ap`` (tuning-mass ratio),
* ``nu_zeta^2 = k_zeta / (I_b Omega^2)``, ``zeta_L = c_zeta / (2 I_b omega_zeta)``.

The thesis does not say how ``k_a`` and ``c_a`` follow ``alpha_f`` and
``zeta_a`` once the tuning mass is added, so two conventions are derived:

* ``"retuned"`` -- ``alpha_f`` and ``zeta_a`` describe the device's own
  rotating mode: ``k_a = m_e (omega_a^2 + Omega^2)``,
  ``c_a = 2 zeta_a m_e omega_a`` with ``m_e = m_ap + (G - 1)^2 m_at``;
* ``"chapter2"`` -- the spring and damper of the Chapter-2 absorber of mass
  ``m_ap``: ``k_a = m_ap (omega_a^2 + Omega^2)``, ``c_a = 2 zeta_a m_ap omega_a``
  (the added effective inertia then detunes the absorber).

Both reduce to the Chapter-2 matrices for ``mu_t = 0`` (any ``G``); for
``G = 1`` the fluid does not move and is a point mass fixed to the blade at
``a`` (Chapter 2 with ``M11 = 1 + 3 alpha_m (1 + mu_t) a^2``).
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from rotorabs.derivations import lagrange

PARAMETERS = sp.symbols("a zeta_a alpha_m alpha_f nu_zeta zeta_L mu_t G", real=True)
"""Nondimensional parameters, in the order the generated functions take them."""

SPRING_CONVENTIONS = ("retuned", "chapter2")


@cache
def derive(spring: str = "retuned"):
    """Linear nondimensional matrices of Eq. 6.2 for a spring convention (see module doc).

    ``q = [zeta, x_r / R]``. Returns a dict of sympy matrices ``M``, ``C``,
    ``K`` (2 x 2), ``f`` (2 x 1: static centrifugal load on the device, lag
    moment omitted) and ``energy_weights`` (2 x 1, units of ``I_b Omega^2``),
    in :data:`PARAMETERS`; plus the dimensional ``dimensional`` tuple
    ``(M, C, K, f)`` in the symbols ``m R Omega m_ap m_at G k_a c_damp a_dim``.
    """
    if spring not in SPRING_CONVENTIONS:
        raise ValueError(f"spring must be one of {SPRING_CONVENTIONS}")
    a, zeta_a, alpha_m, alpha_f, nu_zeta, zeta_L, mu_t, G = PARAMETERS
    t = sp.Symbol("t", real=True)
    s = sp.Symbol("s", positive=True)
    m, R, Omega, m_ap, m_at = sp.symbols("m R Omega m_ap m_at", positive=True)
    k_zeta, c_zeta, k_a, c_damp = sp.symbols("k_zeta c_zeta k_a c_damp", positive=True)
    a_d = sp.Symbol("a_dim", positive=True)
    zeta = sp.Function("zeta")(t)
    x = sp.Function("x")(t)
    b1 = sp.Matrix([sp.cos(zeta), -sp.sin(zeta)])
    x_t = -(G - 1) * x  # Eq. 6.1
    T = lagrange.kinetic_energy(m, s * b1, Omega, t, span=(s, 0, R))
    T += lagrange.kinetic_energy(m_ap, (a_d + x) * b1, Omega, t)
    T += lagrange.kinetic_energy(m_at, (a_d + x_t) * b1, Omega, t)
    half = sp.Rational(1, 2)
    V = half * k_zeta * zeta**2 + half * k_a * x**2
    D = half * c_zeta * zeta.diff(t) ** 2 + half * c_damp * x.diff(t) ** 2
    coordinates = [zeta, x]
    dimensional = lagrange.linearise(lagrange.lagrange_equations(T, V, D, coordinates, t), coordinates, t)

    I_b = m * R**3 / 3
    omega_z = nu_zeta * Omega
    omega_a = alpha_f * omega_z
    m_ref = m_ap * (1 + (G - 1) ** 2 * mu_t) if spring == "retuned" else m_ap
    subs = {
        k_zeta: nu_zeta**2 * I_b * Omega**2,
        c_zeta: 2 * zeta_L * I_b * omega_z,
        k_a: m_ref * (omega_a**2 + Omega**2),
        c_damp: 2 * zeta_a * m_ref * omega_a,
    }
    steps = (subs, {m_at: mu_t * m_ap}, {a_d: a * R}, {m_ap: alpha_m * m * R})
    row_scales = [I_b * Omega**2, m_ap * R * Omega**2]
    coordinate_scales = [1, R]
    M, C, K, f = lagrange.nondimensionalise(dimensional, steps, row_scales, coordinate_scales, Omega)
    weights = lagrange.energy_weights(T, coordinates, t, steps, coordinate_scales, I_b)
    return {"M": M, "C": C, "K": K, "f": f, "energy_weights": weights, "dimensional": dimensional}
