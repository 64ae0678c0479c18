"""Blade loads and hub loads of the elastic blade with the radial absorber (thesis Sections 5.6, 5.7).

Nondimensional as the beam: forces by ``m0 Omega^2 R^2``, moments by ``m0 Omega^2 R^3``,
stations by ``R``, time by ``1/Omega``; rotating undeformed blade frame ``x`` radial out,
``y`` lead, ``z`` up (see :mod:`rotorabs.models.blade.aero`).

**Force summation** (thesis Eq. 5.39). The loads that the blade outboard of station
``x0`` exerts on the part inboard of it are

    S(x0) = int_{x0}^1 f dxi + F_a [x0 < a],
    M(x0) = int_{x0}^1 (r(xi) - r(x0)) x f dxi + (r_a - r(x0)) x F_a [x0 < a],

with ``r = (xi, v, w)`` the deformed elastic axis and the distributed load per unit span
``f = f_aero + f_inertia``: ``f_aero = (L_u, L_v, L_w)`` of the strip theory and

    f_inertia = (m (xi + 2 v*), -m (v** - v), -m w**)

(centrifugal, Coriolis and the acceleration of the rotating frame; precone and the
foreshortening neglected as in the structural model). The absorber's point load at its
node ``a`` (thesis Eqs. 5.40-5.42, no precone):

    F_a = ( m_a (a + x_s + x + 2 v_k* - x**),  -m_a (v_k** + 2 x* - v_k),  -m_a w_k** ),

the radial component being the sum of the inertial forces on the absorber mass (thesis
Eq. 5.42). Reported components: shears ``S_u`` (radial), ``S_v`` (in-plane, "drag shear"),
``S_w`` (vertical); moments ``M_flap = int (xi - x0) f_w - (w - w0) f_u`` (``= EI w''`` of an
exact solution), ``M_lag = int (xi - x0) f_v - (v - v0) f_u`` (``= EI v''``) and
``M_torsion = int (v - v0) f_w - (w - w0) f_v``; as a vector ``M = (M_torsion, -M_flap, M_lag)``.

**Finite-element constraint equation method** (thesis Eq. 5.37, :func:`constraint_loads`,
earlier name :func:`root_reaction`): the rows of the unreduced equations removed by the
cantilever boundary condition, ``R = M q** + C q* + K q - F`` on ``v_1, v_1', w_1, w_1'``
(``M, C, K`` the unconstrained blade-absorber matrices, ``F`` the assembled airloads
:func:`full_airloads` plus the constant load), are the loads the support applies; the blade's
root loads are ``S_v = -R_v1``, ``S_w = -R_w1``, ``M_lag = -R_v1'``, ``M_flap = -R_w1'``.

**Reaction force method** (thesis Eq. 5.38, :func:`reaction_loads`): the same with each
element's own (unmodified) matrices, :func:`element_matrices`, giving the loads at every node;
the absorber's terms go to the element inboard of its node. At the root it is the constraint
method exactly (the root rows belong to the first element only).

**Agreement of the three methods** (tested in ``tests/test_blade_loads.py``). Where they
overlap (the in-plane and vertical shears and the lag and flap moments; the radial shear
and torsion exist in the force summation only, the model having no axial or torsion dof):

* constraint vs reaction at the root: the same rows, round-off (``1e-15`` of the loads);
* reaction (every node) vs force summation, shears: equal when the free equations hold, i.e.
  with all modes kept (the harmonic balance then satisfies them harmonic by harmonic): round-off
  (``< 1e-12`` absolute on the Fourier coefficients up to ``N``, the loads being ``1e-2``). Summing
  the element equations of the blade outboard of a node on its rigid translation gives exactly
  the force summation of the FE-interpolated inertial and aerodynamic loads;
* moments: the same identity on the rigid rotation holds with the radial loads that the linear
  structure carries, the centrifugal tension ``m xi`` and ``m_a (a + x_s)`` (``force_summation(...,
  centrifugal_only=True)``), again to round-off; the full force summation adds second-order radial
  loads (Coriolis ``2 m v*``, drag and tilted lift ``L_u``, the absorber's dynamic radial force)
  times the deflections: 3-10 % of the root moment amplitude in the BO-105-type case;
* with a truncated modal basis (8 modes, as in the study) the free equations hold only in the
  modal subspace and the methods differ by the truncation: about 1-2 % of the root shear and
  moment amplitudes (6 elements, absorber at 0.7 R); the force summation is the one reported.

**Hub loads** (thesis Eq. 5.44). Hub frame ``X`` aft (``psi = 0``), ``Y`` to the advancing
side, ``Z`` up; blade ``m`` at ``psi_m = psi + 2 pi m / N_b`` (identical blades):

    F_H = sum_m S_u e_r + S_v e_psi + S_w e_Z,   M_H = sum_m M_x e_r + M_y e_psi + M_z e_Z + x_root e_r x S,

``e_r = (cos psi_m, sin psi_m, 0)``, ``e_psi = (-sin psi_m, cos psi_m, 0)``. ``F_X`` is the rotor
drag (H force, positive aft), ``F_Z`` the thrust, ``M_X`` the rolling moment (positive
advancing side up... right side down, i.e. about +X), ``M_Y`` the pitching moment (about
+Y, nose up when the hub is at the front). Only the steady and ``k N_b``/rev harmonics
survive the sum.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rotorabs.models.blade import beam
from rotorabs.models.blade.aero import hermite_interpolation, section_loads, velocities

__all__ = ["BladeLoads", "ElementMatrices", "force_summation", "constraint_loads", "root_reaction",
           "element_matrices", "element_airloads", "full_airloads", "reaction_loads", "hub_loads",
           "hub_coefficient", "fourier", "mass_scale"]


@dataclass(frozen=True)
class BladeLoads:
    """Loads at stations ``r`` (/R) and azimuths ``psi`` (rad), arrays ``(n_psi, n_r)``.

    shear : dict ``u, v, w`` (``m0 Omega^2 R^2``); moment : dict ``flap, lag, torsion``
    (``m0 Omega^2 R^3``).
    """

    psi: np.ndarray
    r: np.ndarray
    shear: dict
    moment: dict


def mass_scale(system):
    """Factor on the blade's distributed mass in ``system`` (``1 - alpha_m`` with ``keep_mass``), as
    the beam was assembled (single case)."""
    return float(system.beam.mass_scale)


def _quadrature(nodes, lower, n_gauss):
    """Gauss points and weights on ``[max(x_1, lower), x_2]`` of every element, for each
    ``lower`` (``(n_r,)``): ``x, w, element`` of shape ``(n_r, n_el n_gauss)``."""
    gs, gw = beam.gauss_legendre(n_gauss)
    lo = np.maximum(nodes[:-1], lower[:, None])
    hi = np.maximum(nodes[1:], lo)
    span = hi - lo
    x = (lo[..., None] + span[..., None] * 0.5 * (gs + 1.0)).reshape(len(lower), -1)
    w = (0.5 * span[..., None] * gw).reshape(len(lower), -1)
    el = np.broadcast_to(np.repeat(np.arange(len(nodes) - 1), n_gauss), x.shape)
    return x, w, el


def force_summation(system, aero, section, response, controls, flight, psi, r=None, n_gauss=6,
                    static_offset=0.0, centrifugal_only=False):
    """Radial distributions of shears and moments by force summation.

    Parameters
    ----------
    system : BladeSystem (single case); aero : StripAero on its constrained dofs
        (:func:`rotorabs.models.blade.aero.strip`); section : its beam Section;
    response : :class:`rotorabs.models.blade.harmonic_balance.Response` (``physical`` gives
        the constrained dofs); controls, flight : as for the airloads;
    psi : ``(n_psi,)`` rad; r : stations /R (default the nodes); static_offset : the
        absorber's ``x_s / R`` (its radial load ``m_a (a + x_s + ...)``);
    centrifugal_only : keep only the steady centrifugal radial loads ``m xi`` and
        ``m_a (a + x_s)`` (the radial load the linear structural model carries as tension);
        the moments are then those of the reaction method exactly (a consistency check).

    Returns
    -------
    BladeLoads.
    """
    psi = np.atleast_1d(np.asarray(psi, dtype=float))
    nodes = np.asarray(system.beam.nodes, dtype=float)
    r = nodes.copy() if r is None else np.atleast_1d(np.asarray(r, dtype=float))
    q, qd, qdd = (response.physical(psi, k) for k in range(3))
    scale = mass_scale(system)

    def interp(xq, el):
        N = hermite_interpolation(system, xq.ravel(), el.ravel())
        return {k: v.reshape(xq.shape + (-1,)) for k, v in N.items()}

    def field(N, key, Q):
        return np.einsum("rpi,si->srp", N[key], Q)

    # deflections at the stations themselves
    e0 = np.clip(np.searchsorted(nodes, r, side="right") - 1, 0, len(nodes) - 2)
    N0 = interp(r[:, None], e0[:, None])
    v0 = field(N0, ("lag", 0), q)[..., 0]
    w0 = field(N0, ("flap", 0), q)[..., 0]

    # structural (inertial) quadrature over [max(x0, root), 1]
    xs, ws, els = _quadrature(nodes, r, n_gauss)
    Ns = interp(xs, els)
    m = scale * np.interp(xs, section.x, section.mass)
    v, w = field(Ns, ("lag", 0), q), field(Ns, ("flap", 0), q)
    vd = field(Ns, ("lag", 0), qd)
    vdd, wdd = field(Ns, ("lag", 0), qdd), field(Ns, ("flap", 0), qdd)
    fu = m * (xs + (0.0 if centrifugal_only else 2.0) * vd)
    fv = -m * (vdd - v)
    fw = -m * wdd
    dxi, dv, dw = xs - r[:, None], v - v0[..., None], w - w0[..., None]
    S = {"u": (ws * fu).sum(-1), "v": (ws * fv).sum(-1), "w": (ws * fw).sum(-1)}
    Mo = {"flap": (ws * (dxi * fw - dw * fu)).sum(-1), "lag": (ws * (dxi * fv - dv * fu)).sum(-1),
          "torsion": (ws * (dv * fw - dw * fv)).sum(-1)}

    # aerodynamic quadrature over [max(x0, cut-out), 1], the strip's points per element
    xa, wa, ela = _quadrature(nodes, np.maximum(r, aero.params.root_cutout), n_gauss)
    Na = interp(xa, ela)
    twist = np.interp(xa, section.x, section.twist) - np.interp(0.75, section.x, section.twist)
    s = np.stack([field(Na, ("lag", 0), q), field(Na, ("lag", 1), q), field(Na, ("lag", 0), qd),
                  field(Na, ("flap", 0), q), field(Na, ("flap", 1), q), field(Na, ("flap", 0), qd)],
                 axis=-1)
    P = psi[:, None, None]
    lam = flight.inflow(xa, P)
    U = velocities(xa, P, s, flight.mu, lam)
    theta = controls.theta_75 + twist + controls.theta_1c * np.cos(P) + controls.theta_1s * np.sin(P)
    L, _ = section_loads(U, s, theta, aero.params.airfoil, aero.params.factor, gradient=False)
    lu, lv, lw = np.moveaxis(L, -1, 0)
    if centrifugal_only:
        lu = 0.0 * lu
    dxi, dv, dw = xa - r[:, None], s[..., 0] - v0[..., None], s[..., 3] - w0[..., None]
    S["u"] = S["u"] + (wa * lu).sum(-1)
    S["v"] = S["v"] + (wa * lv).sum(-1)
    S["w"] = S["w"] + (wa * lw).sum(-1)
    Mo["flap"] = Mo["flap"] + (wa * (dxi * lw - dw * lu)).sum(-1)
    Mo["lag"] = Mo["lag"] + (wa * (dxi * lv - dv * lu)).sum(-1)
    Mo["torsion"] = Mo["torsion"] + (wa * (dv * lw - dw * lv)).sum(-1)

    ab = system.absorber
    if ab is not None:
        a = float(ab.station)
        ma = float(ab.mass)
        ea = np.array([min(max(np.searchsorted(nodes, a, side="right") - 1, 0), len(nodes) - 2)])
        Nk = interp(np.array([[a]]), ea[:, None])
        vk, wk = (np.einsum("i,si->s", Nk[(d, 0)][0, 0], q) for d in ("lag", "flap"))
        vkd = np.einsum("i,si->s", Nk[("lag", 0)][0, 0], qd)
        vkdd, wkdd = (np.einsum("i,si->s", Nk[(d, 0)][0, 0], qdd) for d in ("lag", "flap"))
        x, xd, xdd = q[:, -1], qd[:, -1], qdd[:, -1]
        Fu = ma * (a + static_offset + (0.0 if centrifugal_only else 1.0) * (x + 2.0 * vkd - xdd))
        Fv = -ma * (vkdd + 2.0 * xd - vk)
        Fw = -ma * wkdd
        inboard = (r < a)[None, :]
        dxi, dv, dw = a - r[None, :], vk[:, None] - v0, wk[:, None] - w0
        S["u"] = S["u"] + inboard * Fu[:, None]
        S["v"] = S["v"] + inboard * Fv[:, None]
        S["w"] = S["w"] + inboard * Fw[:, None]
        Mo["flap"] = Mo["flap"] + inboard * (dxi * Fw[:, None] - dw * Fu[:, None])
        Mo["lag"] = Mo["lag"] + inboard * (dxi * Fv[:, None] - dv * Fu[:, None])
        Mo["torsion"] = Mo["torsion"] + inboard * (dv * Fw[:, None] - dw * Fv[:, None])
    return BladeLoads(psi, r, S, Mo)


def _full(system, Q):
    """Constrained coordinates ``(..., n)`` (blade free dofs, then the absorber) on the
    unconstrained dofs ``(..., n_full [+ 1])`` (removed dofs zero)."""
    b = system.beam
    n_blade = len(b.free)
    out = np.zeros(Q.shape[:-1] + (system.M_full.shape[-1],))
    out[..., b.free] = Q[..., :n_blade]
    out[..., b.M_full.shape[-1]:] = Q[..., n_blade:]
    return out


def element_airloads(system, aero, response, controls, flight, psi):
    """Consistent element airload vectors ``(n_psi, n_el, 4 n_dir)`` on each element's dofs.

    ``F_e = int_e (H^T L_v, H^T L_w) dx`` by the strip's Gauss points of element ``e``
    (:func:`rotorabs.models.blade.aero.strip`), in the element's unconstrained order
    ``[v_1, v_1', w_1, w_1', v_2, v_2', w_2, w_2']`` (node by node, as the assembly; the
    element's dofs are ``e 2 n_dir + arange(4 n_dir)``). Summed over the elements these are the
    generalized airloads of the unconstrained blade; their free rows are ``StripAero.loads``.
    """
    psi = np.atleast_1d(np.asarray(psi, dtype=float))
    b = system.beam
    nodes = np.asarray(b.nodes, dtype=float)
    n_el, nd = len(nodes) - 1, len(b.directions)
    q, qd = response.physical(psi), response.physical(psi, 1)
    L = aero.section(q, qd, psi, controls, flight, gradient=False)[0]  # (s, p, 3)
    x1, ln = nodes[aero.element], np.diff(nodes)[aero.element]
    H, _, _ = beam.hermite((aero.x - x1) / ln, ln)  # (p, 4): [u1, u1', u2, u2']
    out = np.zeros((len(psi), n_el, 4 * nd))
    for d, name in enumerate(b.directions):
        wl = aero.weight * L[..., 1 if name == "lag" else 2]  # (s, p)
        for i in range(4):
            loc = (i // 2) * 2 * nd + 2 * d + i % 2
            np.add.at(out, (slice(None), aero.element, loc), wl * H[:, i])
    return out


def full_airloads(system, aero, response, controls, flight, psi):
    """Generalized airloads ``(n_psi, n_full [+ 1])`` on the unconstrained dofs (assembled
    :func:`element_airloads`; the absorber carries none)."""
    Fe = element_airloads(system, aero, response, controls, flight, psi)
    n_el, k = Fe.shape[1], Fe.shape[2]
    out = np.zeros(Fe.shape[:1] + (system.M_full.shape[-1],))
    dofs = np.arange(n_el)[:, None] * (k // 2) + np.arange(k)
    np.add.at(out, (slice(None), dofs), Fe)
    return out


def _constant_load(system, load):
    """Constant physical load on the unconstrained dofs: ``load`` (the constrained vector used
    in the response, e.g. :func:`rotorabs.models.blade.harmonic_balance.dynamic_load`) on the free
    dofs, ``f_full`` on the removed ones; zero for ``load=None``."""
    if load is None:
        return np.zeros(system.M_full.shape[-1])
    out = _full(system, np.asarray(load, dtype=float))
    fixed = np.setdiff1d(np.arange(system.beam.M_full.shape[-1]), system.beam.free)
    out[fixed] = np.asarray(system.f_full)[fixed]
    return out


def constraint_loads(system, aero, response, controls, flight, psi, load=None):
    """Root loads by the finite-element constraint equation method (thesis Eq. 5.37).

    The rows of the unreduced (unconstrained) equations removed by the root boundary condition,
    ``R = M_full q** + C_full q* + K_full q - F_full`` (blade plus absorber, ``F_full`` the
    assembled airloads plus the constant ``load``), evaluated on the periodic response expanded to
    the unconstrained dofs (removed dofs zero); ``R`` is what the support applies to the blade,
    the blade's root loads are ``-R``.

    Returns a dict, arrays ``(n_psi,)``: for a cantilever ``v, lag`` (``S_v = -R_v1``, ``M_lag =
    -R_v1'``) and ``w, flap`` (``S_w = -R_w1``, ``M_flap = -R_w1'``), as far as the beam has the
    direction; for a hinged root the shears only (its moments are the root springs'). Same signs as
    :func:`force_summation`. No radial shear or torsion: the model has no axial or torsion dof.
    """
    psi = np.atleast_1d(np.asarray(psi, dtype=float))
    b = system.beam
    q, qd, qdd = (_full(system, response.physical(psi, k)) for k in range(3))
    F = full_airloads(system, aero, response, controls, flight, psi) + _constant_load(system, load)
    fixed = np.setdiff1d(np.arange(b.M_full.shape[-1]), b.free)
    R = (qdd @ system.M_full[fixed].T + qd @ system.C_full[fixed].T + q @ system.K_full[fixed].T
         - F[:, fixed])
    out = {}
    for name, shear, moment in (("lag", "v", "lag"), ("flap", "w", "flap")):
        if name not in b.directions:
            continue
        for comp, key in ((0, shear), (1, moment)):
            i = np.flatnonzero(fixed == b.dof(name, comp, 0))
            if len(i):
                out[key] = -R[:, i[0]]
    return out


def root_reaction(system, aero, response, controls, flight, psi, load=None):
    """Root loads by the finite-element constraint equation method, thesis Eq. 5.37 (the earlier
    name of :func:`constraint_loads`, same arguments and result).

    ``load`` : the constant physical load on the constrained dofs used in the response (e.g.
    ``harmonic_balance.dynamic_load(system)``; its root rows are taken from ``system.f_full``;
    default: none).
    """
    return constraint_loads(system, aero, response, controls, flight, psi, load)


@dataclass(frozen=True)
class ElementMatrices:
    """Unmodified element matrices of the blade (thesis Eq. 5.38).

    M, C, K : ``(n_el, 4 n_dir, 4 n_dir)`` in the element's unconstrained order (node by node,
    ``[v_1, v_1', w_1, w_1', v_2, ...]``); dofs : ``(n_el, 4 n_dir)`` their unconstrained
    indices; absorber_element : the element that carries the absorber's terms (the one inboard of
    its node, so that the loads at the absorber's node are those of the blade outboard of it, as
    in :func:`force_summation`), or ``None``.
    """

    M: np.ndarray
    C: np.ndarray
    K: np.ndarray
    dofs: np.ndarray
    absorber_element: int | None


def element_matrices(system, section, collective=0.0, precone=0.0, n_gauss=6, rtol=1e-10):
    """The element matrices of ``system``'s blade, each element assembled on its own (the same
    integrals as :func:`rotorabs.models.blade.beam.assemble`, including the absorber's tension
    share and the blade mass factor).

    ``collective``, ``precone`` : those the system was assembled with (the system does not store
    them). The elements must sum to the assembled ``M_full, C_full, K_full`` of the blade within
    ``rtol`` of their largest entry, else ``ValueError`` (wrong collective or precone).
    """
    b = system.beam
    nodes = np.asarray(b.nodes, dtype=float)
    if nodes.ndim != 1:
        raise ValueError("element matrices are built for one case (unbatched system)")
    n_el, nd = len(nodes) - 1, len(b.directions)
    forces = [system.absorber.tension_share()] if system.absorber is not None else []
    el = beam.assemble(section, np.stack([nodes[:-1], nodes[1:]], axis=-1), directions=b.directions,
                       collective=collective, precone=precone, mass_scale=mass_scale(system),
                       point_forces=forces, n_gauss=n_gauss)
    dofs = np.arange(n_el)[:, None] * 2 * nd + np.arange(4 * nd)
    for name, Ae, A in (("M", el.M_full, b.M_full), ("C", el.C_full, b.C_full), ("K", el.K_full, b.K_full)):
        total = np.zeros_like(A)
        for e in range(n_el):
            total[np.ix_(dofs[e], dofs[e])] += Ae[e]
        if np.abs(total - A).max() > rtol * max(np.abs(A).max(), 1.0):
            raise ValueError(f"element {name} matrices do not sum to the assembled blade: "
                             "pass the collective and precone it was assembled with")
    ea = None
    if system.absorber is not None:
        ea = int(np.clip(np.searchsorted(nodes, float(system.absorber.station), side="left") - 1, 0, n_el - 1))
    return ElementMatrices(el.M_full, el.C_full, el.K_full, dofs, ea)


def reaction_loads(system, aero, section, response, controls, flight, psi, *, collective=0.0, precone=0.0,
                   load=None, n_gauss=6):
    """Shears and bending moments at the nodes by the reaction force method (thesis Eq. 5.38).

    Each element's equations with its unmodified matrices, ``Q_e = M_e q_e** + C_e q_e* + K_e q_e
    - F_e`` (:func:`element_matrices`, :func:`element_airloads`), are the nodal loads its neighbours
    (or the support) apply to it; the absorber's terms (its rows of the blade-absorber matrices and
    the constant ``load`` on the blade dofs) are added to the element inboard of its node. The loads
    that the blade outboard of node ``k`` exerts on the part inboard of it are ``-Q_k`` at the inboard
    end of element ``k`` (at the tip ``Q`` at the outboard end of the last element, zero when the free
    equations hold). At the root these are the rows of :func:`constraint_loads`.

    Parameters: as :func:`force_summation`; ``collective``, ``precone`` those of the assembly
    (see :func:`element_matrices`); ``load`` as in :func:`constraint_loads`.

    Returns
    -------
    BladeLoads at ``r`` = the nodes: shear ``v, w`` and moment ``lag, flap`` (those of the beam's
    directions; no radial shear or torsion without axial and torsion dofs).
    """
    psi = np.atleast_1d(np.asarray(psi, dtype=float))
    b = system.beam
    nodes = np.asarray(b.nodes, dtype=float)
    nd = len(b.directions)
    n_blade = b.M_full.shape[-1]
    em = element_matrices(system, section, collective, precone, n_gauss)
    q, qd, qdd = (_full(system, response.physical(psi, k)) for k in range(3))
    qe, qde, qdde = (Q[:, em.dofs] for Q in (q, qd, qdd))  # (s, e, 4 nd)
    Q = (np.einsum("eij,sej->sei", em.M, qdde) + np.einsum("eij,sej->sei", em.C, qde)
         + np.einsum("eij,sej->sei", em.K, qe)
         - element_airloads(system, aero, response, controls, flight, psi))
    f = _constant_load(system, load)
    if system.absorber is not None:
        pad = np.zeros_like(system.M_full)
        dM, dC, dK = (np.asarray(A) - pad for A in (system.M_full, system.C_full, system.K_full))
        for A, bm in ((dM, b.M_full), (dC, b.C_full), (dK, b.K_full)):
            A[:n_blade, :n_blade] -= bm
        Ra = (qdd @ dM[:n_blade].T + qd @ dC[:n_blade].T + q @ dK[:n_blade].T - f[:n_blade])  # (s, n_blade)
        inside = np.zeros(n_blade, bool)
        inside[em.dofs[em.absorber_element]] = True
        if np.abs(Ra[:, ~inside]).max() > 1e-12 * max(np.abs(Ra).max(), 1.0):
            raise ValueError("the absorber's terms reach beyond its element")
        Q[:, em.absorber_element] += Ra[:, em.dofs[em.absorber_element]]
    elif np.any(f[:n_blade]):
        raise ValueError("a constant blade load without an absorber has no element to go to")
    shear, moment = {}, {}
    for d, name in enumerate(b.directions):
        s_key, m_key = ("v", "lag") if name == "lag" else ("w", "flap")
        shear[s_key] = np.concatenate([-Q[:, :, 2 * d], Q[:, -1:, 2 * nd + 2 * d]], axis=1)
        moment[m_key] = np.concatenate([-Q[:, :, 2 * d + 1], Q[:, -1:, 2 * nd + 2 * d + 1]], axis=1)
    return BladeLoads(psi, nodes.copy(), shear, moment)


def fourier(values, psi, n_harmonics):
    """Fourier coefficients ``(2N + 1, ...)`` ``[mean, c1, s1, ...]`` of samples over one
    revolution at equally spaced ``psi`` (first axis)."""
    psi = np.asarray(psi, dtype=float)
    n = np.arange(1, n_harmonics + 1)
    c = np.cos(np.outer(psi, n))
    s = np.sin(np.outer(psi, n))
    values = np.asarray(values, dtype=float)
    k = len(psi)
    out = [values.mean(axis=0)]
    for j in range(n_harmonics):
        out.append(2.0 / k * np.tensordot(c[:, j], values, axes=(0, 0)))
        out.append(2.0 / k * np.tensordot(s[:, j], values, axes=(0, 0)))
    return np.stack(out)


def hub_loads(root, psi, n_blades, x_root=0.0):
    """Hub forces and moments in the hub frame (thesis Eq. 5.44) from one blade's root loads.

    Parameters
    ----------
    root : BladeLoads at the root station (``r[0]``) or a dict with ``u, v, w`` shears and
        ``flap, lag, torsion`` moments, arrays ``(n_psi,)`` over one revolution at equally
        spaced ``psi`` (``n_psi`` a multiple of ``n_blades``).
    x_root : radial station of the root loads (/R), for the moment transfer to the hub centre.

    Returns
    -------
    forces, moments : ``(n_psi, 3)`` ``(X, Y, Z)`` components (``m0 Omega^2 R^2``, ``m0 Omega^2 R^3``).
    """
    if isinstance(root, BladeLoads):
        d = {**{k: v[:, 0] for k, v in root.shear.items()}, **{k: v[:, 0] for k, v in root.moment.items()}}
    else:
        d = root
    psi = np.asarray(psi, dtype=float)
    k = len(psi)
    if k % n_blades:
        raise ValueError("the azimuth grid must be a multiple of the number of blades")
    F = np.zeros((k, 3))
    Mo = np.zeros((k, 3))
    for m in range(n_blades):
        shift = m * k // n_blades
        pm = psi + 2.0 * np.pi * m / n_blades
        Su, Sv, Sw = (np.roll(d[c], -shift) for c in ("u", "v", "w"))
        Mx = np.roll(d["torsion"], -shift)
        My = -np.roll(d["flap"], -shift) - x_root * Sw
        Mz = np.roll(d["lag"], -shift) + x_root * Sv
        c, s = np.cos(pm), np.sin(pm)
        F += np.stack([Su * c - Sv * s, Su * s + Sv * c, Sw], axis=-1)
        Mo += np.stack([Mx * c - My * s, Mx * s + My * c, Mz], axis=-1)
    return F, Mo


def hub_coefficient(value, params):
    """Rotor coefficient of a hub force (``m0 Omega^2 R^2``) or moment (``m0 Omega^2 R^3``):
    ``C = F / (rho pi R^2 (Omega R)^2)``, ``C_M = M / (rho pi R^3 (Omega R)^2)``, i.e. the value
    times ``m0 / (rho pi R^2) = sigma / (N_b rho c R / m0)`` (params: AeroParameters)."""
    return np.asarray(value) * params.solidity / (params.n_blades * params.factor)
