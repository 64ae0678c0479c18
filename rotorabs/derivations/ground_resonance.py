"""Rotor-body ground resonance with one radial absorber per blade (thesis Ch. 3, App. A).

Kinematics (thesis Section 3.1-3.2, Fig. 3-1)
---------------------------------------------
The body pivots about a point below the hub; its small roll ``alpha_x`` (about the
rearward axis ``X_H``) and pitch ``alpha_y`` (about the advancing-side axis ``Y_H``)
rotate the shaft: inertial position = ``R_x(alpha_x) R_y(alpha_y) p``, with ``p`` in the
hub-fixed non-rotating frame. The hub is at height ``h`` above the pivot. Blade ``i``
is at azimuth ``psi_i = psi + 2 pi (i - 1) / N_b`` (``psi = Omega t`` from ``X_H``,
rotation anticlockwise seen from above, constant ``Omega``). Each blade is a rigid
line body that flaps (``beta``, up positive) and lags (``zeta``, positive against the
rotation) about collocated spring-restrained hinges at the offset ``e``; its
direction in the rotating frame is ``b = (cos beta cos zeta, -cos beta sin zeta,
sin beta)`` (thesis Eq. 3.1). A point at distance ``rho`` outboard of the hinge is at
``R_x R_y [h k + R_z(psi) (e i + rho b)]``. The absorber, a point mass ``m_a``,
slides along the blade at ``rho = a + x_r`` (``a``: its equilibrium distance from
the hinge) on a spring ``k_a`` and damper ``c_a``. Springs ``k_beta``, ``k_zeta`` and
a lag damper ``c_zeta`` act at the hinges; the body has roll and pitch springs and
dampers. Gravity is not modelled.

Because the blade is a straight line body, its kinetic energy is exact in terms of
three mass moments about the hinge, ``M_b = int m``, ``S_beta = int m rho``,
``I_beta = int m rho^2`` (``T = M_b v_h^2 / 2 + S_beta v_h . b' + I_beta b'^2 / 2``,
``v_h`` the hinge velocity), so any spanwise mass distribution is covered by
``(M_b, S_beta, I_beta)``. Lagrange's equations are formed for one blade with the
body coordinates; the blade's generalised forces on ``alpha_x, alpha_y`` are its
root loads on the body (the thesis sums blade-root shears and moments, Sections
3.3.4-3.3.5, which is the same thing by virtual work).

Ordering and linearisation (thesis Table 3-1)
---------------------------------------------
``beta, zeta, x_r, alpha_x, alpha_y``, their rates and the coning ``beta_0`` are
``O(eps)``; blade, absorber and body properties ``O(1)``. Terms of ``O(eps^3)`` are
dropped from the equations (the kinetic energy is kept to ``O(eps^3)``), and the
equations are linearised about ``beta = beta_0``, ``zeta = x_r = alpha = 0``: the
perturbation coefficients are exact to first order in ``beta_0``.

Aerodynamics (thesis Section 3.3.6, App. A.2.2, A.3.2)
-------------------------------------------------------
Quasi-steady strip theory in hover / ground contact with uniform inflow ``lambda``
along the shaft, no pitch perturbation (``delta theta = 0``): lift
``F_z = rho a c / 2 (theta u_T^2 - u_P u_T)`` along the blade normal and drag
``F_x = rho a c / 2 (theta u_P u_T - u_P^2 + C_d0 / a u_T^2)`` against the rotation
(thesis Eqs. 3.48-3.49), ``u_T, u_P`` the section's air-relative velocity components
along the blade's in-plane and normal axes. As in the thesis (Eqs. 3.52, 3.56,
"``int_e^R F (r - e) dr ~ int_0^R F r dr``") the aerodynamic loads are evaluated with
the hinge offset neglected, i.e. on the same blade hinged at the hub centre, from
``r = 0`` to ``R``; their generalised forces follow from the virtual work on that
geometry (hub height ``h`` included). The Lock number is ``gamma = rho a c R^4 / I_beta``.

Nondimensionalisation (thesis Eqs. 3.6-3.7, 3.12, 3.19)
--------------------------------------------------------
Time ``psi = Omega t``, ``( )* = d/dpsi``; lengths by ``R - e``: ``e = e/(R-e)``,
``h = h/(R-e)``, ``a = a/(R-e)`` (absorber distance *from the hinge*), ``x = x_r/(R-e)``.
With this ``a`` the legible Appendix A entries (``M11 = 1 + 3 alpha_m a^2``,
``C35 = -6 alpha_m a``, ...) hold exactly; the thesis' ``C53 = 2 (a - e)`` is our
``C53 = 2 a`` with the thesis' ``a`` measured from the hub centre there. Flap, lag
and body equations are divided by ``I_beta Omega^2``, the absorber equation by
``m_a (R - e) Omega^2``; the cyclic equations use the summation operators
``(2/N_b) sum_i (.) cos psi_i`` and ``(2/N_b) sum_i (.) sin psi_i``, the body equations
are divided by ``N_b I_beta Omega^2 / 2``. Parameters (:data:`PARAMETERS`):

* ``a``, ``zeta_a = c_a / (2 m_a omega_a)``, ``alpha_m``, ``3 alpha_m = m_a (R-e)^2 / I_beta``
  (``= m_a / M_b`` for a uniform blade), ``alpha_f = omega_a / omega_zeta`` with
  ``omega_a^2 = k_a / m_a - Omega^2``;
* ``nu_beta^2 = 1 + e S* + k_beta / (I_beta Omega^2)``, ``nu_zeta^2 = e S* + k_zeta /
  (I_beta Omega^2)`` (rotating blade frequencies without absorber, /rev),
  ``c_zeta = c_zeta / (I_beta Omega)``;
* ``e``, ``h``; ``s_beta = S* = S_beta (R - e) / I_beta``, ``m_b = M_b (R - e)^2 / I_beta``;
* ``beta_0`` (coning, rad), ``gamma``, ``theta_0`` (collective, rad), ``lambda_i``
  (inflow ratio by ``Omega R``), ``cd_a = C_d0 / a_lift``;
* ``i_x = 2 I_x / (N_b I_beta)``, ``c_x = 2 C_x / (N_b I_beta Omega)``,
  ``k_x = 2 K_x / (N_b I_beta Omega^2)``, and the same for pitch (``_y``).

Results
-------
:func:`derive` gives constant 8 x 8 ``M, C, K`` (Eq. 3.83) in
``q = [beta_1c, beta_1s, zeta_1c, zeta_1s, x_1c, x_1s, alpha_x, alpha_y]``, split into
inertial/elastic and aerodynamic parts, and :func:`derive_blade` the periodic
rotating-frame equations of one blade (with its loads on the body) that
``rotorabs.models.ground_resonance.rotating_matrices`` assembles for ``N_b`` blades
without the multiblade
transformation (used for the independent Floquet check).
"""

from __future__ import annotations

from functools import cache

import sympy as sp
from sympy.polys.domains import QQ
from sympy.polys.rings import ring

PARAMETERS = sp.symbols(
    "a zeta_a alpha_m alpha_f nu_beta nu_zeta c_zeta e h s_beta m_b beta_0 "
    "gamma theta_0 lambda_i cd_a i_x i_y c_x c_y k_x k_y",
    real=True,
)
"""Nondimensional parameters, in the order the generated functions take them."""

COORDINATES = ("beta_1c", "beta_1s", "zeta_1c", "zeta_1s", "x_1c", "x_1s", "alpha_x", "alpha_y")
"""Fixed-frame coordinates of the 8 x 8 system, in matrix order."""

BLADE_COORDINATES = ("beta", "zeta", "x", "alpha_x", "alpha_y")
"""Rows/columns of the single-blade rotating-frame matrices of :func:`derive_blade`."""

PSI = sp.Symbol("psi", real=True)
"""Blade azimuth in the single-blade matrices."""

# Polynomial ring of the derivation: the small quantities (ordering O(eps); beta is
# the perturbation about the coning beta_0), the azimuth harmonics c = cos psi,
# s = sin psi, the aerodynamic station r and the parameters (R1 = R / (R - e) = 1 + e
# and its inverse RI are separate generators). Ring arithmetic with truncation after
# every product keeps the derivation to a few seconds.
_MOTIONS = ("beta", "zeta", "x", "alpha_x", "alpha_y")
_SMALL = (*_MOTIONS, *(n + "_d" for n in _MOTIONS), *(n + "_dd" for n in _MOTIONS), "beta_0")
_OTHER = ("c_psi", "s_psi", "r", *(str(p) for p in PARAMETERS[:16] if str(p) != "beta_0"),
          "R1", "RI")
_RING, *_GENS = ring(",".join(_SMALL + _OTHER), QQ)
_G = dict(zip(_SMALL + _OTHER, _GENS, strict=True))
_N_SMALL = len(_SMALL)
_I_C, _I_S, _I_R = _N_SMALL, _N_SMALL + 1, _N_SMALL + 2
_Q = [_G[n] for n in _MOTIONS]
_QD = [_G[n + "_d"] for n in _MOTIONS]
_QDD = [_G[n + "_dd"] for n in _MOTIONS]


def _truncate(p, order):
    """Drop the terms of ring element ``p`` of degree above ``order`` in the small quantities."""
    return _RING({m: k for m, k in p.items() if sum(m[:_N_SMALL]) <= order})


def _mat_mul(A, B, order):
    return [[_truncate(sum((A[i][k] * B[k][j] for k in range(len(B))), _RING(0)), order)
             for j in range(len(B[0]))] for i in range(len(A))]


def _dot(u, v, order):
    return _truncate(sum((ui * vi for ui, vi in zip(u, v, strict=True)), _RING(0)), order)


def _rot(axis, c, s):
    """Rotation matrix about ``axis`` (0, 1, 2) with cosine ``c`` and sine ``s``."""
    one, zero = _RING(1), _RING(0)
    if axis == 0:
        return [[one, zero, zero], [zero, c, -s], [zero, s, c]]
    if axis == 1:
        return [[c, zero, s], [zero, one, zero], [-s, zero, c]]
    return [[c, -s, zero], [s, c, zero], [zero, zero, one]]


def _apply(R, v, order):
    """Matrix ``R`` (list of rows) times vector ``v`` (list), truncated."""
    return [_dot(row, v, order) for row in R]


def _ddpsi(p):
    """Derivative by ``psi`` of a ring element: chain rule in the motions, explicit in psi."""
    c, s = _G["c_psi"], _G["s_psi"]
    out = p.diff(c) * (-s) + p.diff(s) * c
    for q, qd, qdd in zip(_Q, _QD, _QDD, strict=True):
        out += p.diff(q) * qd + p.diff(qd) * qdd
    return out


def _to_sympy(p):
    """Ring element -> sympy expression in :data:`PARAMETERS` and :data:`PSI`."""
    e = PARAMETERS[7]
    subs = {sp.Symbol("c_psi"): sp.cos(PSI), sp.Symbol("s_psi"): sp.sin(PSI),
            sp.Symbol("R1"): 1 + e, sp.Symbol("RI"): 1 / (1 + e)}
    subs.update({sp.Symbol(str(v)): v for v in PARAMETERS})
    return sp.factor(p.as_expr().xreplace(subs))


@cache
def _blade_rings():
    """The single-blade linear equations as ring elements (see :func:`derive_blade`)."""
    g = _G
    one = _RING(1)
    beta = g["beta_0"] + g["beta"]
    zeta, x, ax, ay = g["zeta"], g["x"], g["alpha_x"], g["alpha_y"]

    def cos_(u):
        return one - u**2 / 2

    def sin_(u):
        return u - u**3 / 6

    body = _mat_mul(_rot(0, cos_(ax), sin_(ax)), _rot(1, cos_(ay), sin_(ay)), 3)
    frame = _mat_mul(body, _rot(2, g["c_psi"], g["s_psi"]), 3)
    cb, sb, cz, sz = cos_(beta), sin_(beta), cos_(zeta), sin_(zeta)
    b_in = _apply(frame, [cb * cz, -cb * sz, sb], 3)
    hub = _apply(body, [_RING(0), _RING(0), g["h"]], 3)
    hinge = [u + v for u, v in zip(hub, _apply(frame, [g["e"], _RING(0), _RING(0)], 3),
                                   strict=True)]

    # unit moments of the nondimensional system: I_beta = 1, R - e = 1, Omega = 1
    v_h, b_d = [_ddpsi(u) for u in hinge], [_ddpsi(u) for u in b_in]
    v_a = [_ddpsi(h_ + (g["a"] + x) * b_) for h_, b_ in zip(hinge, b_in, strict=True)]
    T_blade = (g["m_b"] * _dot(v_h, v_h, 3) / 2 + g["s_beta"] * _dot(v_h, b_d, 3)
               + _dot(b_d, b_d, 3) / 2)
    T_abs = _dot(v_a, v_a, 3) / 2  # per unit absorber mass m_a = 3 alpha_m
    k_beta = g["nu_beta"] ** 2 - 1 - g["e"] * g["s_beta"]
    k_zeta = g["nu_zeta"] ** 2 - g["e"] * g["s_beta"]
    k_a = (g["alpha_f"] * g["nu_zeta"]) ** 2 + 1  # k_a / (m_a Omega^2), Eq. 3.19
    c_a = 2 * g["zeta_a"] * g["alpha_f"] * g["nu_zeta"]  # c_a / (m_a Omega)
    L_all = T_blade + 3 * g["alpha_m"] * T_abs - (k_beta * g["beta"] ** 2 + k_zeta * zeta**2) / 2
    L_abs = T_abs - k_a * x**2 / 2  # the absorber row, divided by m_a
    D_all = g["c_zeta"] * g["zeta_d"] ** 2 / 2
    D_abs = c_a * g["x_d"] ** 2 / 2

    def lagrange(L, D, k):
        return _ddpsi(L.diff(_QD[k])) - L.diff(_Q[k]) + D.diff(_QD[k])

    eqs = [lagrange(L_abs, D_abs, k) if k == 2 else lagrange(L_all, D_all, k) for k in range(5)]

    # aerodynamic generalised forces: blade hinged at the hub centre (thesis Eq. 3.52),
    # stations r = 0 ... R with R = R1 (R - e); rho a c = gamma / R^4
    r, R1, RI = g["r"], g["R1"], g["RI"]
    p_aero = [h_ + r * b_ for h_, b_ in zip(hub, b_in, strict=True)]
    shaft = _apply(body, [_RING(0), _RING(0), one], 2)
    # section velocity relative to the air (inflow lambda Omega R down the shaft)
    rel = [_truncate(_ddpsi(v) + g["lambda_i"] * R1 * k_, 2)
           for v, k_ in zip(p_aero, shaft, strict=True)]
    j_in = _apply(frame, [sz, cz, _RING(0)], 2)
    k_in = _apply(frame, [-sb * cz, sb * sz, cb], 2)
    u_t, u_p = _dot(rel, j_in, 2), _dot(rel, k_in, 2)
    th, cd_a = g["theta_0"], g["cd_a"]
    f_z = _truncate(th * u_t**2 - u_p * u_t, 2)  # lift / (rho a c / 2), Eq. 3.48
    f_x = _truncate(th * u_p * u_t - u_p**2 + cd_a * u_t**2, 2)  # drag, Eq. 3.49
    force = [f_z * kk - f_x * jj for kk, jj in zip(k_in, j_in, strict=True)]
    aero = []
    for q in _Q:
        integrand = _dot(force, [u.diff(q) for u in p_aero], 2)
        total = _RING(0)
        for m, k in integrand.items():
            mono = list(m)
            n, mono[_I_R] = mono[_I_R], 0
            total += _RING({tuple(mono): k / (n + 1)}) * R1 ** (n + 1)
        # generalised force moved to the left-hand side
        aero.append(-g["gamma"] * RI**4 / 2 * total)

    def jac(exprs):
        """Coefficients of the motions at the equilibrium, to first order in beta_0."""
        out = {}
        for name, cols in (("K", _Q), ("C", _QD), ("M", _QDD)):
            out[name] = [[_RING({m: k for m, k in ex.diff(col).items()
                                 if not any(m[: _N_SMALL - 1]) and m[_N_SMALL - 1] <= 1})
                          for col in cols] for ex in exprs]
        return out

    inert, aer = jac(eqs), jac(aero)
    return {"M": inert["M"], "C": inert["C"], "K": inert["K"], "Ca": aer["C"], "Ka": aer["K"]}


@cache
def derive_blade():
    """Linear rotating-frame equations of one blade, its absorber and its body loads.

    Returns
    -------
    dict of sympy matrices ``M, C, K`` (inertial + elastic) and ``Ca, Ka``
    (aerodynamic, moved to the left-hand side), each 5 x 5 with rows and columns
    :data:`BLADE_COORDINATES`. Rows ``beta, zeta`` are the blade's hinge equations
    (divided by ``I_beta Omega^2``), row ``x`` the absorber equation (by
    ``m_a (R-e) Omega^2``), rows ``alpha_x, alpha_y`` the blade's contributions to
    the body roll and pitch equations (by ``I_beta Omega^2``, without the body's own
    inertia, springs and dampers). Entries are trigonometric polynomials in the
    blade azimuth :data:`PSI`.
    """
    return {k: sp.Matrix([[_to_sympy(p) for p in row] for row in m])
            for k, m in _blade_rings().items()}


def _psi_mean(p):
    """Average over one revolution of a ring element, polynomial in ``cos psi, sin psi``."""
    out = {}
    for m, k in p.items():
        pc, ps = m[_I_C], m[_I_S]
        if pc % 2 or ps % 2:
            continue
        # mean of cos^p sin^q = (p-1)!! (q-1)!! / (p+q)!! for even p, q
        w = QQ(int(sp.factorial2(pc - 1) * sp.factorial2(ps - 1)), int(sp.factorial2(pc + ps)))
        mono = list(m)
        mono[_I_C] = mono[_I_S] = 0
        out[tuple(mono)] = out.get(tuple(mono), QQ(0)) + k * w
    return _RING(out)


@cache
def derive():
    """Constant 8 x 8 multiblade matrices of the isotropic rotor on the body (Eq. 3.83).

    The single-blade equations of :func:`derive_blade` are transformed with
    ``beta_i = beta_1c cos psi_i + beta_1s sin psi_i`` (the same for ``zeta``, ``x``;
    collective and differential coordinates do not couple with the body for
    ``N_b >= 3`` and are omitted) and the operators ``(2/N_b) sum_i cos psi_i (.)``,
    ``(2/N_b) sum_i sin psi_i (.)``; the blade loads on the body are summed,
    ``(2/N_b) sum_i (.)``. For the trigonometric polynomials of degree <= 2 that occur,
    these blade sums equal twice the azimuth mean exactly when ``N_b >= 3``.

    Returns
    -------
    dict of sympy 8 x 8 matrices: ``M``, ``C``, ``K`` (total), ``C_inertial``,
    ``K_inertial`` (inertial + elastic) and ``Ca``, ``Ka`` (aerodynamic, on the
    left-hand side, so ``C = C_inertial + Ca``); ``energy_weights`` (8 x 1, the
    kinetic-energy weights of ``q`` in units of ``N_b I_beta Omega^2 / 2``).
    """
    blade = _blade_rings()
    c, s, zero = _G["c_psi"], _G["s_psi"], _RING(0)
    # rotating coordinates [beta, zeta, x, alpha_x, alpha_y] = T(psi) q
    T = [[zero] * 8 for _ in range(5)]
    for k in range(3):
        T[k][2 * k], T[k][2 * k + 1] = c, s
    T[3][6], T[4][7] = _RING(1), _RING(1)
    Td = [[_ddpsi(u) for u in row] for row in T]
    Tdd = [[_ddpsi(u) for u in row] for row in Td]
    # row operators: cyclic projections of the blade rows, sums of the body loads
    L = [[zero] * 5 for _ in range(8)]
    for k in range(3):
        L[2 * k][k], L[2 * k + 1][k] = 2 * c, 2 * s
    L[6][3], L[7][4] = _RING(2), _RING(2)

    def mul(A, B):
        return [[sum((A[i][k] * B[k][j] for k in range(len(B))), zero)
                 for j in range(len(B[0]))] for i in range(len(A))]

    def add(*mats):
        return [[sum((m[i][j] for m in mats), zero) for j in range(len(mats[0][0]))]
                for i in range(len(mats[0]))]

    def fixed(p):
        return sp.Matrix([[_to_sympy(_psi_mean(u)) for u in row] for row in p])

    M_r, C_r, K_r, Ca_r, Ka_r = (blade[k] for k in ("M", "C", "K", "Ca", "Ka"))
    M = fixed(mul(L, mul(M_r, T)))
    C_in = fixed(mul(L, add(mul(M_r, Td), mul(M_r, Td), mul(C_r, T))))
    K_in = fixed(mul(L, add(mul(M_r, Tdd), mul(C_r, Td), mul(K_r, T))))
    Ca = fixed(mul(L, mul(Ca_r, T)))
    Ka = fixed(mul(L, add(mul(Ca_r, Td), mul(Ka_r, T))))
    i_x, i_y, c_x, c_y, k_x, k_y = PARAMETERS[-6:]
    M = M + sp.diag(0, 0, 0, 0, 0, 0, i_x, i_y)
    C_in = C_in + sp.diag(0, 0, 0, 0, 0, 0, c_x, c_y)
    K_in = K_in + sp.diag(0, 0, 0, 0, 0, 0, k_x, k_y)
    alpha_m = PARAMETERS[2]
    weights = sp.Matrix([M[i, i] * (3 * alpha_m if i in (4, 5) else 1) for i in range(8)])
    return {
        "M": M,
        "C": (C_in + Ca).applyfunc(sp.factor),
        "K": (K_in + Ka).applyfunc(sp.factor),
        "C_inertial": C_in,
        "K_inertial": K_in,
        "Ca": Ca,
        "Ka": Ka,
        "energy_weights": weights,
    }
