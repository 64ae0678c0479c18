"""Two-degree-of-freedom rigid blade with an embedded chordwise absorber (thesis Eq. 4.2).

Coordinates ``q = [zeta, x_c / R]`` (lag angle in rad, chordwise absorber
displacement aft of its static position, by rotor radius); nondimensional time
``psi = Omega t``, so eigenvalues are in 1/rev. The matrices are evaluated by numpy
code generated (:func:`rotorabs.models.generated.rigid_blade_offset.evaluate_chordwise`)
from the sympy derivation :func:`rotorabs.derivations.rigid_blade_offset.derive_chordwise`,
the single source of the model:

    M = [[1 + 3 alpha_m ((r_c - e)^2 + c_a^2), 3 alpha_m (r_c - e)], [r_c - e, 1]]
    C = [[2 zeta_L nu_zeta, -6 alpha_m c_a], [2 c_a, 2 zeta_a alpha_f nu_zeta]]
    K = [[nu_zeta^2, 3 alpha_m e], [e, (alpha_f nu_zeta)^2]]

(``c_a`` positive aft of the feathering axis, like ``x_c``.)
"""

from __future__ import annotations

from rotorabs.models.generated.rigid_blade_offset import evaluate_chordwise

COORDINATES = ("lag", "absorber")
"""Names of the two coordinates, in matrix order."""


def matrices(r_c, c_a, e, zeta_a, alpha_m, alpha_f, nu_zeta, zeta_L=0.0):
    """Nondimensional ``M, C, K`` of shape ``(..., 2, 2)``, parameters broadcast.

    Parameters
    ----------
    r_c : absorber radial station / R.
    c_a : static chordwise position of the absorber aft of the feathering axis / R.
    e : lag hinge offset / R.
    zeta_a : absorber damping ratio (of its isolated rotating mode).
    alpha_m : absorber mass ratio, ``3 alpha_m = m_a R^2 / I_b`` (``m_a / (m R)`` for ``e = 0``).
    alpha_f : absorber rotating natural frequency / rotating lag frequency,
        ``omega_a^2 = k_a / m_a - Omega^2``.
    nu_zeta : rotating lag frequency, /rev (total lag stiffness / ``I_b Omega^2``).
    zeta_L : blade lag structural damping ratio.
    """
    out = evaluate_chordwise(r_c, c_a, e, zeta_a, alpha_m, alpha_f, nu_zeta, zeta_L)
    return out["M"], out["C"], out["K"]


def energy_weights(r_c, c_a, e, zeta_a, alpha_m, alpha_f, nu_zeta, zeta_L=0.0):
    """Kinetic-energy weights of ``[zeta, x_c/R]`` in units of ``I_b Omega^2``, shape ``(..., 2)``."""
    return evaluate_chordwise(r_c, c_a, e, zeta_a, alpha_m, alpha_f, nu_zeta, zeta_L)["energy_weights"][..., 0]
