"""Rigid blade lagging about an offset hinge with a radial or a chordwise absorber (thesis Ch. 4).

Kinematics (thesis Section 4.1, Figs 4-1, 4-2; chordwise model after Kang):
the rotating frame turns at a constant ``Omega`` about the shaft ``z``; ``x``
points along the undeflected blade, ``y`` in the direction of rotation (towards
the leading edge). The blade, a uniform rigid rod of line density ``m``,
lags by ``zeta`` (positive against the rotation, as in Chapter 2) about a
spring-restrained hinge at ``(e, 0)``; it spans from the hinge to the tip
``R``. Blade-fixed unit vectors: ``b1 = (cos zeta, -sin zeta)`` along the
blade, ``b2 = (-sin zeta, -cos zeta)`` along the chord towards the trailing
edge (the lag direction). A blade element is at ``(e, 0) + s b1``.

* Radial absorber (Eq. 4.1): point mass ``m_a`` at ``(e, 0) + (a - e + x_r) b1``.
* Chordwise absorber (Eq. 4.2): point mass ``m_a`` at radius ``r_c`` and
  chordwise position ``c_a + x_c`` aft of the feathering axis,
  ``(e, 0) + (r_c - e) b1 + (c_a + x_c) b2``; it slides along the chord, in
  the plane of rotation (zero pitch).

Both absorbers have a spring ``k_a`` and damper ``c_a``; the lag hinge a spring
``k_zeta`` and damper ``c_zeta``. Lagrange's equations with the rotating-frame
kinetic energy (:mod:`rotorabs.derivations.lagrange`), linearised about
``zeta = x = 0``; the constant loads (static centrifugal load on the absorber,
and for ``c_a != 0`` a static lag moment) are dropped from the dynamics.

Nondimensionalisation: ``psi = Omega t``; lengths by ``R``
(``e``, ``a``, ``r_c``, ``c_a``, ``x_r``, ``x_c``); the lag equation divided by
``I_b Omega^2`` and the absorber equation by ``m_a R Omega^2``, where

* ``I_b = m (R - e)^3 / 3`` is the blade's lag inertia about its hinge
  (``m R^3 / 3`` for the hub hinge of Chapter 2);
* ``alpha_m`` is defined by ``3 alpha_m = m_a R^2 / I_b``, i.e.
  ``alpha_m = m_a / (m R)`` for ``e = 0`` as in Chapter 2; this is the
  definition under which the thesis' Eqs. 4.1 and 4.2 keep ``1`` for the blade's
  own lag inertia at any ``e``;
* ``nu_zeta^2 Omega^2 I_b`` is the *total* lag stiffness about the hinge:
  ``k_zeta`` plus the centrifugal stiffening ``Omega^2 e (S_b + m_a (r - e))``
  of the blade (first moment ``S_b = m (R - e)^2 / 2``) and of the absorber at
  its station ``r`` (``a`` or ``r_c``); so ``K11 = nu_zeta^2`` as in the thesis;
* ``omega_a^2 = k_a / m_a - Omega^2`` for *both* absorbers: the centrifugal
  field ``Omega^2 (x, y)`` has the component ``Omega^2 y`` along the chord, so a
  mass sliding chordwise in the plane of rotation is softened by
  ``m_a Omega^2`` exactly as a radial one (the derivation checks it: ``K22 =
  (alpha_f nu_zeta)^2`` in both models);
* ``alpha_f = omega_a / omega_zeta``, ``zeta_a = c_a / (2 m_a omega_a)``,
  ``zeta_L = c_zeta / (2 I_b omega_zeta)``.
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from rotorabs.derivations import lagrange

CHORDWISE_PARAMETERS = sp.symbols("r_c c_a e zeta_a alpha_m alpha_f nu_zeta zeta_L", real=True)
"""Parameters of the chordwise model, in the order the generated functions take them."""

RADIAL_PARAMETERS = sp.symbols("a e zeta_a alpha_m alpha_f nu_zeta zeta_L", real=True)
"""Parameters of the radial model with hinge offset, in the order the generated functions take them."""

_DIM = dict(zip(("m", "R", "Omega", "m_a", "k_zeta", "c_zeta", "k_a", "c_damp"),
                sp.symbols("m R Omega m_a k_zeta c_zeta k_a c_damp", positive=True), strict=True))


def _derive(kind):
    t = sp.Symbol("t", real=True)
    s = sp.Symbol("s", positive=True)
    d = _DIM
    m, R, Omega, m_a = d["m"], d["R"], d["Omega"], d["m_a"]
    zeta = sp.Function("zeta")(t)
    x = sp.Function("x")(t)
    if kind == "chordwise":
        r_c, c_a, e, zeta_a, alpha_m, alpha_f, nu_zeta, zeta_L = CHORDWISE_PARAMETERS
        station = r_c
    else:
        a, e, zeta_a, alpha_m, alpha_f, nu_zeta, zeta_L = RADIAL_PARAMETERS
        station = a
    # dimensional geometry (symbols for the dimensional lengths)
    e_d, r_d, c_d = sp.symbols("e_dim r_dim c_dim", real=True)
    hinge = sp.Matrix([e_d, 0])
    b1 = sp.Matrix([sp.cos(zeta), -sp.sin(zeta)])
    b2 = sp.Matrix([-sp.sin(zeta), -sp.cos(zeta)])
    if kind == "chordwise":
        absorber = hinge + (r_d - e_d) * b1 + (c_d + x) * b2
    else:
        absorber = hinge + (r_d - e_d + x) * b1
    T = lagrange.kinetic_energy(m, hinge + s * b1, Omega, t, span=(s, 0, R - e_d))
    T += lagrange.kinetic_energy(m_a, absorber, Omega, t)
    half = sp.Rational(1, 2)
    V = half * d["k_zeta"] * zeta**2 + half * d["k_a"] * x**2
    D = half * d["c_zeta"] * zeta.diff(t) ** 2 + half * d["c_damp"] * x.diff(t) ** 2
    coordinates = [zeta, x]
    dimensional = lagrange.linearise(lagrange.lagrange_equations(T, V, D, coordinates, t),
                                     coordinates, t)

    I_b = m * (R - e_d) ** 3 / 3
    S_b = m * (R - e_d) ** 2 / 2
    omega_z = nu_zeta * Omega
    omega_a = alpha_f * omega_z
    centrifugal_lag = Omega**2 * e_d * (S_b + m_a * (r_d - e_d))
    subs = {
        d["k_zeta"]: nu_zeta**2 * I_b * Omega**2 - centrifugal_lag,
        d["c_zeta"]: 2 * zeta_L * I_b * omega_z,
        d["k_a"]: m_a * (omega_a**2 + Omega**2),
        d["c_damp"]: 2 * zeta_a * m_a * omega_a,
    }
    lengths = {e_d: e * R, r_d: station * R}
    if kind == "chordwise":
        lengths[c_d] = c_a * R
    # the mass ratio last: 3 alpha_m = m_a R^2 / I_b
    mass = {m_a: 3 * alpha_m * I_b.subs(lengths) / R**2}

    steps = (subs, lengths, mass)
    row_scales = [I_b * Omega**2, m_a * R * Omega**2]
    coordinate_scales = [1, R]
    M, C, K, f = lagrange.nondimensionalise(dimensional, steps, row_scales, coordinate_scales, Omega)
    weights = lagrange.energy_weights(T, coordinates, t, steps, coordinate_scales, I_b)
    return {"M": M, "C": C, "K": K, "f": f, "energy_weights": weights}


@cache
def derive_chordwise():
    """Linear nondimensional matrices of the chordwise absorber model (Eq. 4.2).

    ``q = [zeta, x_c / R]``. Returns a dict of sympy matrices ``M``, ``C``,
    ``K`` (2 x 2), ``f`` (2 x 1 constant loads: static lag moment and
    chordwise centrifugal load, dropped from the dynamics) and
    ``energy_weights`` (2 x 1, kinetic-energy Hessian diagonal in units of
    ``I_b Omega^2``), all in :data:`CHORDWISE_PARAMETERS`.
    """
    return _derive("chordwise")


@cache
def derive_radial():
    """Linear nondimensional matrices of the radial absorber with hinge offset (Eq. 4.1).

    ``q = [zeta, x_r / R]``; same outputs as :func:`derive_chordwise`, in
    :data:`RADIAL_PARAMETERS`. With ``e = 0`` these are the Chapter 2
    matrices of :mod:`rotorabs.derivations.rigid_blade_radial`.
    """
    return _derive("radial")
