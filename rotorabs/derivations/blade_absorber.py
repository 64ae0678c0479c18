"""Radial absorber embedded in an elastic flap-lag blade (thesis Section 5.4, Eqs. 5.15-5.30).

Kinematics (thesis Eqs. 5.19-5.22, Fig. 5-1): the rotating frame turns at a
constant ``Omega`` about the shaft; the blade axis is coned up by the precone
``beta_p``. The absorber, a point mass ``m_a``, sits on the blade at the
radial station ``a`` (its static position is ``a + x_s``), slides radially by
``x`` on a spring ``k_a`` and damper ``c_a``, and follows the blade's lag
``v`` and flap ``w`` deflection at its station together with the blade's
foreshortening ``u = -1/2 int_0^a (v'^2 + w'^2) dx`` (Eq. 5.20). In the
precone frame ``(x_b, j, z_b)`` the position is

    r_a = (a + x_s + x + u) x_b + v j + w z_b,

and the velocity is ``r_a' + Omega k_H x r_a`` with
``k_H = sin(beta_p) x_b + cos(beta_p) z_b``.

Lagrange's equations with ``T_a = m_a |v_a|^2 / 2`` (Eq. 5.17),
``U_a = k_a x^2 / 2`` (Eq. 5.15) and the Rayleigh function ``c_a x'^2 / 2``
(Eq. 5.24) are linearised in ``v, w, x, u`` about the undeformed blade with
the absorber at its static position (the ordering of Table 5-1 keeps the
terms of second order in the energies, i.e. first order in the equations);
``beta_p`` is of order epsilon and kept to first order.
The foreshortening ``u`` enters the Lagrangian only through the product
``P u`` whose coefficient ``P = dL/du`` is the absorber's centrifugal force:
since ``u`` is quadratic in the slopes, ``-P u`` is the strain-energy-like term
``P/2 int_0^a (v'^2 + w'^2) dx``, i.e. the absorber adds the constant tension
``P`` to every blade section inboard of it (Eqs. 5.23, 5.27).

Nondimensionalisation (UMARC style, thesis Section 5.3): time
``psi = Omega t``; lengths by ``R``; masses by ``m0 R`` (``m0`` the reference
mass per unit length). Every equation is then in units of ``m0 Omega^2 R^2``
per unit of the (nondimensional) coordinate, the same as the beam element of
:mod:`rotorabs.models.blade.beam`, so the absorber simply adds entries to the
blade matrices. Symbols (all nondimensional):

* ``m_a`` absorber mass / (m0 R),
* ``a`` absorber station / R, ``x_s`` its static offset / R,
* ``k_a`` = k_a / (m0 R Omega^2), ``c_a`` = c_a / (m0 R Omega),
* ``beta_p`` precone (rad).
"""

from __future__ import annotations

from functools import cache

import sympy as sp

PARAMETERS = sp.symbols("m_a a x_s k_a c_a beta_p", real=True)
"""Nondimensional absorber parameters, in the order the generated functions take them."""

COORDINATES = ("v", "w", "x")
"""Local coordinates: lag and flap deflection of the blade at the absorber station, absorber slide."""


@cache
def derive():
    """Derive the absorber's contributions to the blade-absorber equations.

    Returns
    -------
    dict with sympy matrices in the local coordinates ``[v, w, x]``:

    ``M``, ``C``, ``K`` (3 x 3)
        Mass, damping (Coriolis, precone-Coriolis and absorber damper) and
        stiffness (centrifugal softening, spring) contributions. The ``v, w``
        rows and columns are to be spread onto the blade's nodal degrees of
        freedom with the shape functions at the absorber station.
    ``f`` (3 x 1)
        Constant loads (centrifugal load on the absorber, precone component
        on the flap deflection) that remain on the right-hand side.
    ``tension``
        The centrifugal force ``P`` the absorber adds to the blade tension
        inboard of its station (scalar).
    """
    t = sp.symbols("t", real=True)
    m_a, a, x_s, k_a, c_a, beta_p = PARAMETERS
    v, w, x, u = (sp.Function(n)(t) for n in ("v", "w", "x", "u"))
    eps = sp.symbols("eps")

    # precone frame: x_b along the coned blade axis, j lead, z_b normal (flap up)
    rx = a + x_s + x + u
    ry = v
    rz = w
    # shaft axis k_H in the precone frame, Omega = 1 (time psi)
    kx, ky, kz = sp.sin(beta_p), 0, sp.cos(beta_p)
    vel = sp.Matrix([rx.diff(t), ry.diff(t), rz.diff(t)]) + sp.Matrix(
        [ky * rz - kz * ry, kz * rx - kx * rz, kx * ry - ky * rx]
    )
    T = sp.Rational(1, 2) * m_a * vel.dot(vel)
    V = sp.Rational(1, 2) * k_a * x**2
    D = sp.Rational(1, 2) * c_a * x.diff(t) ** 2
    L = T - V

    # tension share: coefficient of u in L, at the undeformed state
    zero = {q: 0 for q in (v, w, x, u)}
    tension = sp.simplify(
        L.diff(u).subs({q.diff(t): 0 for q in (v, w, x, u)}).subs(zero).subs(beta_p, 0)
    )

    def lagrange(q):
        return L.diff(q.diff(t)).diff(t) - L.diff(q) + D.diff(q.diff(t))

    qs = (v, w, x)
    # u is quadratic in the blade slopes: it contributes only through `tension`
    eqs = [lagrange(q).subs({u.diff(t, 2): 0, u.diff(t): 0}).subs(u, 0) for q in qs]

    motions = [q.diff(t, k) for k in range(3) for q in qs]
    svars = sp.symbols(f"s0:{len(motions)}")
    scaled = [e.subs({d: eps * s for d, s in reversed(list(zip(motions, svars)))}) for e in eqs]
    # beta_p is O(eps): scale it too and keep first order in motions x (1, beta_p)
    bp = sp.symbols("bp")
    scaled = [e.subs(beta_p, eps * bp) for e in scaled]
    lin = [sp.expand(sp.series(e, eps, 0, 3).removeO()) for e in scaled]

    def part(e, order_motion):
        """Terms linear in the motions (order_motion=1) or free of them (0), to first order in beta_p."""
        terms = sp.Add.make_args(e)
        keep = []
        for term in terms:
            n_mot = sum(sp.degree(term, s) for s in svars if term.has(s))
            n_eps = sp.degree(term, eps)
            n_bp = n_eps - n_mot
            if n_mot == order_motion and n_bp <= 1:
                keep.append(term)
        return sp.Add(*keep).subs(eps, 1).subs(bp, beta_p)

    def coeff_matrix(k):
        cols = svars[3 * k : 3 * k + 3]
        return sp.Matrix([[sp.expand(part(e, 1)).coeff(c) for c in cols] for e in lin])

    K, C, M = coeff_matrix(0), coeff_matrix(1), coeff_matrix(2)
    f = sp.Matrix([-part(e, 0) for e in lin])
    return {
        "M": sp.simplify(M),
        "C": sp.simplify(C),
        "K": sp.simplify(K),
        "f": sp.simplify(f),
        "tension": tension,
    }
