"""Quasi-steady strip aerodynamics of the elastic flap-lag blade (thesis Appendix B, Eqs. B.1-B.10).

Frames and signs (rotating, undeformed blade frame; ``psi`` the azimuth, 0 downstream,
positive in the sense of rotation): ``x`` radial out, ``y`` in the lead direction (``v``
positive towards the leading edge), ``z`` up (``w`` positive up). Everything is
nondimensional as the beam (:mod:`rotorabs.models.blade.beam`): lengths by ``R``, time by
``1/Omega`` (``( )* = d/dpsi``), velocities by ``Omega R``, mass per length by ``m0``, so
section loads per unit span are in units of ``m0 Omega^2 R``.

**Velocities** (derived here, Eq. B.1 being illegible). The air velocity relative to a
point ``(x, v, w)`` of the elastic axis, in the undeformed rotating frame, is
``(mu cos psi + v, -(x + mu sin psi + v*), -(lambda + w*))``: free stream ``mu`` aft,
inflow ``lambda`` down (:mod:`rotorabs.models.blade.inflow`), blade motion ``Omega x
(x, v, w)`` and the elastic velocities; precone, torsion and the foreshortening ``u`` are
neglected. Resolved on the deformed section axes ``e_x' = (1, v', w')``, ``e_y' = (-v', 1, 0)``,
``e_z' = (-w', 0, 1)`` (first order in the slopes) the oncoming components are

    U_R = mu cos psi + v                      (radial, outward)
    U_T = x + mu sin psi + v* + v' U_R        (tangential, from the leading edge)
    U_P = lambda + w* + w' U_R                (perpendicular, down through the section)

(the ``w' mu cos psi`` term is the ``beta mu cos psi`` of a flapping rigid blade).

**Airloads** (Eqs. B.4-B.8). ``C_l = c0 + c1 alpha``, ``C_d = d0 + d2 alpha^2``, angle of
attack ``alpha = theta - phi`` with the inflow angle ``phi = U_P / U_T`` (small), lift normal
and drag parallel to the resultant ``U ~ U_T``; with ``F = rho c R / m0 = gamma / (3 c1)``
(Lock number ``gamma = rho c1 c R^4 / I_b``, ``I_b = m0 R^3 / 3``), in the deformed frame:

    L_z' =  F/2 [ (c0 + c1 theta) U_T^2 - (c1 + d0) U_T U_P ]
    L_y' = -F/2 [ (c0 + c1 theta) U_T U_P - c1 U_P^2 + d0 U_T^2 + d2 (theta U_T - U_P)^2 ]
    L_x' = -F/2 d0 U_T U_R

(at ``theta = 0`` these are the legible forms of Eq. B.8: ``L_w = F/2 [c0 U_T^2 - (c1 + d0)
U_P U_T]``, ``L_v = F/2 [-d0 U_T^2 - c0 U_P U_T + (c1 - d2) U_P^2]``, ``L_u = -F/2 d0 U_T U_R``;
here the pitch enters through ``alpha`` rather than a rotation of the section axes, which
differs at order ``alpha^2 theta``). Transformation to the undeformed frame (Eqs. B.9, B.10
to first order in the slopes):

    L_u = L_x' - v' L_y' - w' L_z',   L_v = L_y' + v' L_x',   L_w = L_z' + w' L_x'.

Pitch (Eq. 5.12): ``theta = theta_75 + theta_tw(x) + theta_1c cos psi + theta_1s sin psi``
with ``theta_tw`` the section pretwist relative to its value at ``0.75 R``. No tip loss,
compressibility, reverse flow or stall (as in the thesis).

**Finite elements.** Generalized loads on the constrained dofs ``q`` (blade, then absorber,
which carries no airload): ``Q(psi) = int_{x_c}^1 (N_v^T L_v + N_w^T L_w) dx`` with ``N_v,
N_w`` the Hermite interpolation (:func:`rotorabs.models.blade.beam.hermite`) and Gauss
quadrature over the aerodynamic part ``[max(x_1, x_c), x_2]`` of every element (root
cut-out ``x_c``). The radial load does no work on the flap-lag beam (no axial dof); it
enters the radial shear of the force summation. The loads are polynomials (up to fourth
degree) of the local states ``s = (v, v', v*, w, w', w*)``, and Appendix B's split is

    Q(q, q*, psi) = F_A0(psi) - C_A(psi) q* - K_A(psi) q + Q_NL(q, q*, psi),

the aerodynamic damping and stiffness matrices ``C_A = -dQ/dq*``, ``K_A = -dQ/dq`` at
``q = 0`` (periodic in ``psi``, constant in hover) and the constant load ``F_A0`` at
``q = 0`` (in hover about the undeformed blade ``K_A = 0``: the slopes meet no radial
flow); :meth:`StripAero.loads` returns ``Q`` and its exact Jacobians at any state
(used by the Newton iteration of the harmonic balance). Everything is vectorized over
azimuth and Gauss points.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from rotorabs.models.blade import beam

__all__ = [
    "STATES",
    "Airfoil",
    "AeroParameters",
    "Controls",
    "Flight",
    "velocities",
    "section_loads",
    "StripAero",
    "strip",
    "thrust_coefficient",
]

STATES = ("v", "v'", "v*", "w", "w'", "w*")
"""Local section states, in the order of the last axis of the Jacobians."""


@dataclass(frozen=True)
class Airfoil:
    """``C_l = c0 + c1 alpha``, ``C_d = d0 + d2 alpha^2`` (alpha in rad)."""

    c0: float = 0.0
    c1: float = 5.73
    d0: float = 0.0095
    d2: float = 0.2


@dataclass(frozen=True)
class AeroParameters:
    """Rotor aerodynamic data.

    airfoil : Airfoil; lock_number : ``gamma = rho c1 c R^4 / I_b`` with ``I_b = m0 R^3 / 3``;
    solidity : ``sigma = N_b c / (pi R)``; n_blades : ``N_b``; root_cutout : ``x_c = r_c / R``.
    """

    airfoil: Airfoil = Airfoil()
    lock_number: float = 6.34
    solidity: float = 0.1
    n_blades: int = 4
    root_cutout: float = 0.0

    @property
    def factor(self):
        """``F = rho c R / m0 = gamma / (3 c1)``: section loads ``F/2 U^2 C`` in ``m0 Omega^2 R``."""
        return self.lock_number / (3.0 * self.airfoil.c1)

    @classmethod
    def from_rotor(cls, rotor):
        """From a :class:`rotorabs.rotors.Rotor` (Table C-2: ``c0 = 0``, ``c1`` the lift slope)."""
        p = rotor.value
        return cls(Airfoil(0.0, float(p("lift_curve_slope")), float(p("cd0")), float(p("cd2"))),
                   float(p("lock_number")), float(p("solidity")), int(p("n_blades")),
                   float(p("root_cutout_over_R")))


@dataclass(frozen=True)
class Controls:
    """Blade pitch controls (rad): collective at 0.75 R and the two first-harmonic cyclics."""

    theta_75: float = 0.0
    theta_1c: float = 0.0
    theta_1s: float = 0.0

    def pitch(self, twist, psi):
        """``theta = theta_75 + twist + theta_1c cos psi + theta_1s sin psi`` broadcast over
        ``psi[..., None]`` and ``twist`` (the last axis)."""
        psi = np.asarray(psi, dtype=float)[..., None]
        return self.theta_75 + twist + self.theta_1c * np.cos(psi) + self.theta_1s * np.sin(psi)


@dataclass(frozen=True)
class Flight:
    """Advance ratio ``mu`` (``V cos(alpha_s) / (Omega R)``) and the inflow field
    (a callable ``inflow(x, psi)``, e.g. :class:`rotorabs.models.blade.inflow.Inflow`)."""

    mu: float
    inflow: object


def velocities(x, psi, s, mu, lam):
    """Oncoming velocities ``U`` ``(..., 3)``, ``(U_R, U_T, U_P)`` by ``Omega R``.

    ``x`` stations /R; ``psi`` azimuth (rad); ``s`` ``(..., 6)`` local states :data:`STATES`; ``mu``
    advance ratio; ``lam`` inflow ratio at ``(x, psi)``. All broadcast. Their gradients with respect to
    the states, used by :func:`section_loads`, are ``dU_R = dv``, ``dU_T = v' dv + U_R dv' + dv*``,
    ``dU_P = w' dv + U_R dw' + dw*``.
    """
    s = np.asarray(s, dtype=float)
    v, vp, vd, w, wp, wd = np.moveaxis(s, -1, 0)
    UR = mu * np.cos(psi) + v
    UT = x + mu * np.sin(psi) + vd + vp * UR
    UP = lam + wd + wp * UR
    return np.stack(np.broadcast_arrays(UR, UT, UP), axis=-1)


def _state_gradient(g, UR, vp, wp):
    """``d/ds`` ``(..., r, 6)`` of ``r`` functions of ``(U_R, U_T, U_P)`` with partials ``g`` ``(..., r, 3)``, by the
    chain rule through the gradients of :func:`velocities` (states :data:`STATES`: v, v', v*, w, w', w*);
    ``UR, vp, wp`` ``(...)``."""
    gR, gT, gP = np.moveaxis(g, -1, 0)
    UR, vp, wp = UR[..., None], vp[..., None], wp[..., None]
    out = np.empty(gT.shape + (6,))
    out[..., 0] = gR + gT * vp + gP * wp
    out[..., 1] = gT * UR
    out[..., 2] = gT
    out[..., 3] = 0.0
    out[..., 4] = gP * UR
    out[..., 5] = gP
    return out


def section_loads(U, s, theta, airfoil, factor, gradient=True):
    """Section airloads in the undeformed frame and their gradients.

    Parameters
    ----------
    U : from :func:`velocities`; s : ``(..., 6)`` local states; theta : pitch (rad); airfoil : Airfoil;
    factor : ``rho c R / m0``; gradient : also return the gradients.

    Returns
    -------
    L : ``(..., 3)`` ``(L_u, L_v, L_w)`` per unit span, in ``m0 Omega^2 R``;
    dL : ``(..., 3, 6)`` gradients with respect to :data:`STATES` (or ``None``).
    """
    c0, c1, d0, d2 = airfoil.c0, airfoil.c1, airfoil.d0, airfoil.d2
    h = 0.5 * factor
    UR, UT, UP = np.moveaxis(U, -1, 0)
    A = c0 + c1 * theta
    ang = theta * UT - UP
    Fz = h * (A * UT**2 - (c1 + d0) * UT * UP)
    Fy = -h * (A * UT * UP - c1 * UP**2 + d0 * UT**2 + d2 * ang**2)
    Fx = -h * d0 * UT * UR
    vp = s[..., 1]
    wp = s[..., 4]
    L = np.stack([Fx - vp * Fy - wp * Fz, Fy + vp * Fx, Fz + wp * Fx], axis=-1)
    if not gradient:
        return L, None
    # partial derivatives of (F_x, F_y, F_z) with respect to (U_R, U_T, U_P)
    g = np.zeros(UT.shape + (3, 3))
    g[..., 0, 0], g[..., 0, 1] = -h * d0 * UT, -h * d0 * UR
    g[..., 1, 1] = -h * (A * UP + 2 * d0 * UT + 2 * d2 * theta * ang)
    g[..., 1, 2] = -h * (A * UT - 2 * c1 * UP - 2 * d2 * ang)
    g[..., 2, 1], g[..., 2, 2] = h * (2 * A * UT - (c1 + d0) * UP), -h * (c1 + d0) * UT
    dF = _state_gradient(g, UR, vp, wp)
    dFx, dFy, dFz = dF[..., 0, :], dF[..., 1, :], dF[..., 2, :]
    dLu = dFx - vp[..., None] * dFy - wp[..., None] * dFz
    dLu[..., 1] -= Fy
    dLu[..., 4] -= Fz
    dLv = dFy + vp[..., None] * dFx
    dLv[..., 1] += Fx
    dLw = dFz + wp[..., None] * dFx
    dLw[..., 4] += Fx
    return L, np.stack([dLu, dLv, dLw], axis=-2)


def hermite_interpolation(system, x, element):
    """Hermite interpolation ``(len(x), n)`` of ``v, v', w, w'`` at stations ``x`` (lying in
    ``element``) on the constrained dofs of ``system`` (a BladeSystem; absorber column zero)."""
    b = system.beam
    nodes = np.asarray(b.nodes, dtype=float)
    if nodes.ndim != 1:
        raise ValueError("strip aerodynamics is built for one case (unbatched system)")
    n_full = b.M_full.shape[-1]
    n = system.M.shape[-1]
    x1, x2 = nodes[element], nodes[element + 1]
    ln = x2 - x1
    H, dH, _ = beam.hermite((x - x1) / ln, ln)
    nd = len(b.directions)
    out = {}
    for name in ("lag", "flap"):
        for comp, fun in ((0, H), (1, dH)):
            full = np.zeros((len(x), n_full))
            if name in b.directions:
                d = b.directions.index(name)
                loc = np.arange(4)
                idx = (element[:, None] + loc // 2) * (2 * nd) + 2 * d + loc % 2
                np.put_along_axis(full, idx, fun, axis=-1)
            mat = np.zeros((len(x), n))
            mat[:, : len(b.free)] = full[:, b.free]
            out[(name, comp)] = mat
    return out


@dataclass(frozen=True)
class StripAero:
    """Strip aerodynamics of one blade on a set of generalized coordinates.

    x, weight, twist : ``(n_pts,)`` Gauss stations /R, quadrature weights (/R) and pretwist
        relative to 0.75 R (rad), over the aerodynamic span of every element.
    element : ``(n_pts,)`` element index of each point.
    Nv, Nvp, Nw, Nwp : ``(n_pts, n)`` interpolation of ``v, v', w, w'`` from the coordinates
        (constrained physical dofs, or modal coordinates after :meth:`modal`).
    params : AeroParameters.
    """

    x: np.ndarray
    weight: np.ndarray
    twist: np.ndarray
    element: np.ndarray
    Nv: np.ndarray
    Nvp: np.ndarray
    Nw: np.ndarray
    Nwp: np.ndarray
    params: AeroParameters

    def modal(self, phi):
        """The same aerodynamics on modal coordinates ``q = phi p`` (``phi`` ``(n, n_modes)``)."""
        return replace(self, Nv=self.Nv @ phi, Nvp=self.Nvp @ phi, Nw=self.Nw @ phi,
                       Nwp=self.Nwp @ phi)

    def states(self, q, qd):
        """Local states ``(..., n_pts, 6)`` from coordinates ``q, q*`` ``(..., n)``."""
        v, vp, w, wp = (q @ N.T for N in (self.Nv, self.Nvp, self.Nw, self.Nwp))
        vd, wd = (qd @ N.T for N in (self.Nv, self.Nw))
        return np.stack([v, vp, vd, w, wp, wd], axis=-1)

    def section(self, q, qd, psi, controls, flight, gradient=True):
        """Section loads ``L`` ``(n_psi, n_pts, 3)`` (``L_u, L_v, L_w``), their gradients
        ``(n_psi, n_pts, 3, 6)`` and the local states, for ``q, q*`` ``(n_psi, n)`` at ``psi``
        ``(n_psi,)`` (rad)."""
        psi = np.atleast_1d(np.asarray(psi, dtype=float))
        n = self.Nv.shape[1]
        q = np.broadcast_to(np.asarray(q, dtype=float), psi.shape + (n,))
        qd = np.broadcast_to(np.asarray(qd, dtype=float), psi.shape + (n,))
        s = self.states(q, qd)
        P = psi[:, None]
        lam = flight.inflow(self.x, P)
        U = velocities(self.x, P, s, flight.mu, lam)
        theta = controls.pitch(self.twist, psi)
        L, dL = section_loads(U, s, theta, self.params.airfoil, self.params.factor, gradient)
        return L, dL, s

    def loads(self, q, qd, psi, controls, flight, jacobian=True):
        """Generalized airloads on the coordinates.

        Parameters
        ----------
        q, qd : ``(n_psi, n)`` coordinates and their azimuth derivatives (any array
            broadcastable to it, e.g. zeros); psi : ``(n_psi,)`` rad.

        Returns
        -------
        Q : ``(n_psi, n)`` in ``m0 Omega^2 R`` per unit coordinate; with ``jacobian`` also
        ``dQ/dq`` and ``dQ/dq*`` ``(n_psi, n, n)``.
        """
        L, dL, _ = self.section(q, qd, psi, controls, flight, jacobian)
        Q = (self.weight * L[..., 1]) @ self.Nv + (self.weight * L[..., 2]) @ self.Nw
        if not jacobian:
            return Q
        # rows: v and w test functions; columns: d/d(v, v', w, w') and d/d(v*, w*)
        rows = np.stack([self.Nv, self.Nw])  # (2, p, n)
        g = dL[..., 1:, :] * self.weight[:, None, None]  # (s, p, 2, 6)
        disp = np.stack([self.Nv, self.Nvp, self.Nw, self.Nwp])  # (4, p, n)
        rate = np.stack([self.Nv, self.Nw])
        return Q, _project(rows, g[..., [0, 1, 3, 4]], disp), _project(rows, g[..., [2, 5]], rate)

    def matrices(self, psi, controls, flight):
        """Linear decomposition at ``q = 0``: ``(F_A0, C_A, K_A)`` with shapes ``(n_psi, n)``,
        ``(n_psi, n, n)``, ``(n_psi, n, n)``; ``Q = F_A0 - C_A q* - K_A q + Q_NL``."""
        Q, dq, dqd = self.loads(0.0, 0.0, psi, controls, flight)
        return Q, -dqd, -dq

    def thrust(self, q, qd, psi, controls, flight):
        """Rotor thrust coefficient ``C_T`` at each azimuth (all blades at the same state)."""
        L, _, _ = self.section(q, qd, psi, controls, flight, gradient=False)
        return thrust_coefficient(L[..., 2] @ self.weight, self.params)


def _project(rows, g, cols):
    """``sum_{r,p,k} rows[r,p,i] g[s,p,r,k] cols[k,p,j]``, shape ``(s, i, j)``: the Galerkin projection of the
    section-load gradients ``g`` (azimuth ``s``, point ``p``, load ``r``, state ``k``) onto the test functions
    ``rows`` and the state shape functions ``cols``, as two matrix products (an einsum of the three operands
    costs about 20 times more at these sizes)."""
    s, p, r, k = g.shape
    n = cols.shape[-1]
    t = np.matmul(g.transpose(1, 0, 2, 3).reshape(p, s * r, k), cols.transpose(1, 0, 2))  # (p, s r, j)
    t = t.reshape(p, s, r, n).transpose(1, 2, 0, 3).reshape(s, r * p, n)
    return np.matmul(rows.reshape(r * p, -1).T, t)


def thrust_coefficient(blade_lift, params):
    """``C_T = T / (rho pi R^2 (Omega R)^2)`` from one blade's vertical airload ``int L_w dx``
    (``m0 Omega^2 R^2``) for ``N_b`` identical blades: ``C_T = sigma int L_w dx / F``."""
    return np.asarray(blade_lift) * params.solidity / params.factor


def strip(system, params, section=None, n_gauss=6):
    """StripAero on the constrained physical dofs of a (single-case) BladeSystem.

    Each element's aerodynamic part ``[max(x_1, x_c), x_2]`` gets ``n_gauss`` Gauss points
    (elements wholly inboard of the cut-out get zero weight). ``section`` (a beam Section)
    supplies the pretwist, taken relative to its value at 0.75 R; ``None`` for no twist.
    """
    nodes = np.asarray(system.beam.nodes, dtype=float)
    n_el = len(nodes) - 1
    gs, gw = beam.gauss_legendre(n_gauss)
    lo = np.maximum(nodes[:-1], params.root_cutout)
    hi = np.maximum(nodes[1:], lo)
    span = hi - lo
    x = (lo[:, None] + span[:, None] * 0.5 * (gs + 1.0)).ravel()
    weight = (0.5 * span[:, None] * gw).ravel()
    element = np.repeat(np.arange(n_el), n_gauss)
    N = hermite_interpolation(system, x, element)
    twist = np.zeros_like(x)
    if section is not None:
        twist = np.interp(x, section.x, section.twist) - np.interp(0.75, section.x, section.twist)
    return StripAero(x, weight, twist, element, N[("lag", 0)], N[("lag", 1)],
                     N[("flap", 0)], N[("flap", 1)], params)
