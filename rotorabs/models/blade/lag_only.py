"""The lag-only elastic blade with the radial absorber (thesis Appendix E, Sections E.1-E.8) and its solvers.

Model. The in-plane Hermite beam of :func:`rotorabs.models.blade.beam.assemble` with
``directions=("lag",)`` (thesis Eqs. E.19, E.20: mass, bending stiffness, centrifugal tension and
in-plane softening) and the absorber of :mod:`rotorabs.models.blade.absorber` (Eqs. E.21-E.25:
mass, Coriolis coupling ``+/-2 m_a``, softening, spring, damper) at a node; cantilevered or on a
hinge spring. No aerodynamics: a tip force ``F(psi) = F1 + F2 sin psi`` in the lead direction
(:class:`TipForce`) drives the blade.

Nondimensionalisation (thesis Section E.1.2, UMARC): lengths by ``R``, time by ``1/Omega``
(``psi = Omega t``, ``( )* = d/dpsi``), mass per length by ``m0``; forces by ``m0 Omega^2 R^2``,
moments by ``m0 Omega^2 R^3``, frequencies in /rev, deflections by ``R``. The absorber's steady
centrifugal load is carried by its static spring at the static offset ``x_s``
(:func:`harmonic_balance.dynamic_load`), so the absorber dof ``x`` is the motion about ``x_s``.

Response (thesis Section E.5): modal reduction on the undamped modes and harmonic balance
(:func:`solve_response`, :func:`rotorabs.models.blade.harmonic_balance.solve`, the tip force as
the external load), or direct time integration of the same modal equations (:func:`integrate`);
without aerodynamics the system is linear and time invariant, so :func:`frequency_domain` solves
the unreduced equations harmonic by harmonic as the independent check.

Loads, in the thesis' sign (thesis Eq. E.29 and Figs E-7 ... E-14): the force and moment that the
inboard part (at the root, the hub) applies to the blade outboard of a station, ``R = -S`` with
``S`` the load of the outboard part on the inboard one (:mod:`rotorabs.models.blade.loads`); so
the centrifugal axial force is negative. Three methods:

* :func:`root_constraint` (finite-element constraint, Eq. E.29): the root rows of the
  unconstrained equations, ``R = M_cf q** + C_cf q* + K_cf q - F_c``;
* :func:`element_reactions` (reaction force, Eq. E.34): per element
  ``Q = M_e q_e** + C_e q_e* + K_e q_e - F_e`` with the unmodified elemental matrices; its
  inboard-node entries are the loads at that node (the absorber's terms belong to the element
  whose inboard node is the absorber station);
* :func:`force_summation` (Eqs. E.35-E.39): inertial loads integrated from the station to the tip
  plus the tip force and the absorber's point load (included at its own station, i.e. the
  section just inboard of it carries it). Radial ``f_u = m (xi + 2 v*)``, in-plane
  ``f_v = -m (v** - v)``; absorber ``F_au = m_a (a + x_s + x + 2 v_a* - x**)``,
  ``F_av = -m_a (v_a** + 2 x* - v_a)``; the foreshortening terms of Eq. E.36 (second order,
  ``v'^2 ~ 1e-4``) are neglected. The axial force comes only from this method (no axial dof).

The shears agree to round-off when all modes are kept; the lag moments differ by the dynamic
radial loads (Coriolis ``2 m v*``, absorber dynamic radial force) times the deflection, second
order.
"""

from __future__ import annotations

import numpy as np

from rotorabs.models.blade import absorber, beam, harmonic_balance, loads, modes

__all__ = ["LagOnlyBlade", "lag_only_blade", "TipForce", "solve_response", "integrate", "frequency_domain",
           "tip_force_for_response", "root_constraint", "element_reactions", "force_summation"]


class LagOnlyBlade:
    """A lag-only blade system and what the loads need.

    Attributes: ``system`` (BladeSystem), ``section`` (unscaled beam Section), ``scale``
    (factor on the distributed mass), ``static_offset`` (x_s / R), ``tip`` (constrained
    index of the tip ``v`` dof), ``tip_full`` (its unconstrained index), ``elements``
    (elemental ``M, C, K`` of shape ``(n_el, 4, 4)``, absorber terms on the element whose
    inboard node is the absorber station, the absorber row and column dropped there but
    kept in ``absorber_element`` ``(k, M5, C5, K5)``).
    """

    def __init__(self, system, section, scale, static_offset, elements, absorber_element):
        self.system = system
        self.section = section
        self.scale = scale
        self.static_offset = static_offset
        b = system.beam
        self.tip_full = int(b.dof("lag", 0, -1))
        self.tip = int(np.flatnonzero(b.free == self.tip_full)[0])
        self.elements = elements
        self.absorber_element = absorber_element

    @property
    def n(self):
        return self.system.M.shape[-1]

    def full(self, q):
        """Constrained vectors ``(..., n)`` -> unconstrained ``(..., n_full)`` (root dofs zero)."""
        b = self.system.beam
        n_blade = len(b.free)
        out = np.zeros(q.shape[:-1] + (self.system.M_full.shape[-1],))
        out[..., b.free] = q[..., :n_blade]
        out[..., b.M_full.shape[-1]:] = q[..., n_blade:]
        return out


def lag_only_blade(section, n_elements=20, a=0.5, zeta_a=0.3, alpha_m=0.05, alpha_f=1.0, nu_lag=None,
                   static_offset=0.0, with_absorber=True, keep_mass=False, root="cantilever",
                   root_spring=0.0, absorber_tension=True):
    """The lag-only blade (thesis Eqs. E.17-E.25) with or without the absorber.

    ``section`` nondimensional (:class:`beam.Section`); ``nu_lag`` the baseline first lag
    frequency (/rev) for the tuning (default: computed); ``static_offset`` the absorber's static
    offset ``x_s / R`` (its static spring holds the centrifugal load there); the mesh always has a node at ``a``
    (with and without the absorber, so both share nodes). ``root`` ``"cantilever"`` or
    ``"hinge"`` with ``root_spring`` in ``m0 Omega^2 R^3`` per rad. ``absorber_tension=False``
    leaves the absorber's centrifugal force ``m_a (a + x_s)`` out of the beam tension (a
    diagnostic: thesis Eq. E.20 writes the tension of the blade mass only, which would explain its
    statement that the absorber raises the static tip deflection; the force summation still
    carries the absorber's centrifugal force).
    """
    nodes = beam.mesh(n_elements, root=section.x[0], stations=[a])
    springs = (root_spring, 0.0)
    if nu_lag is None:
        bare = absorber.attach(beam.assemble(section, nodes, directions=("lag",), root=root,
                                             root_springs=springs), None)
        nu_lag = float(modes.analyse(bare).take("lag")[0][0])
    if with_absorber:
        blade_mass = section.mass_moment(0, lower=section.x[0])
        ab = absorber.tuned(a, alpha_m * blade_mass, zeta_a, alpha_f, nu_lag, static_offset)
        scale = 1.0 - alpha_m if keep_mass else 1.0
        point = [ab.tension_share()] if absorber_tension else []
    else:
        ab, scale, point = None, 1.0, []
    system = absorber.attach(beam.assemble(section, nodes, directions=("lag",), mass_scale=scale,
                                           point_forces=point, root=root, root_springs=springs), ab)
    # elemental matrices: each element assembled alone (tension depends on the station only)
    pairs = np.stack([nodes[:-1], nodes[1:]], axis=-1)
    el = beam.assemble(section, pairs, directions=("lag",), mass_scale=scale, point_forces=point)
    elements = (el.M_full, el.C_full, el.K_full)
    absorber_element = None
    if ab is not None:
        k = int(np.argmin(np.abs(nodes - a)))
        one = beam.assemble(section, nodes[k:k + 2], directions=("lag",), mass_scale=scale,
                            point_forces=point)
        full = absorber.attach(one, ab)
        absorber_element = (k, full.M_full, full.C_full, full.K_full)
    return LagOnlyBlade(system, section, scale, static_offset, elements, absorber_element)


class TipForce:
    """Tip force ``F1 + F2 sin psi`` (``m0 Omega^2 R^2``, lead positive) as the external modal load
    of :mod:`harmonic_balance` (the interface of ``StripAero.modal``: ``loads(p, p*, psi, ...)``
    returning the generalized load and its Jacobians, here zero)."""

    def __init__(self, phi_tip, f1, f2):
        self.phi_tip = np.asarray(phi_tip, dtype=float)
        self.f1, self.f2 = float(f1), float(f2)

    def force(self, psi):
        return self.f1 + self.f2 * np.sin(psi)

    def loads(self, p, pd, psi, controls=None, flight=None, jacobian=True):
        Q = self.force(np.asarray(psi, dtype=float))[:, None] * self.phi_tip[None, :]
        if not jacobian:
            return Q
        m = self.phi_tip.size
        zero = np.zeros((len(Q), m, m))
        return Q, zero, zero


def _problem(blade, f1, f2, n_modes):
    n_modes = blade.n if n_modes is None else int(n_modes)
    red = modes.reduce(blade.system, n_modes)
    load = harmonic_balance.dynamic_load(blade.system)
    return harmonic_balance.modal_problem(red, TipForce(red.phi[blade.tip], f1, f2), None, None, load), red


def solve_response(blade, f1, f2, n_modes=None, n_harmonics=2):
    """Periodic response by harmonic balance in modal space (thesis Section E.5).

    ``f1, f2`` in ``m0 Omega^2 R^2``; ``n_modes`` undamped modes (default all, so that the
    three load methods agree to round-off). Returns a :class:`harmonic_balance.Response`
    (``physical(psi)`` gives the constrained dofs, /R; the absorber dof is its motion about
    the static offset).
    """
    problem, red = _problem(blade, f1, f2, n_modes)
    return harmonic_balance.solve(problem, red.phi, n_harmonics=n_harmonics)


def integrate(blade, f1, f2, revolutions, initial, n_modes=None, points_per_rev=72):
    """Direct time integration (``scipy.integrate.solve_ivp``) of the same modal equations from the
    modal state ``initial`` ``[p, p*]`` at ``psi = 0`` (:func:`harmonic_balance.integrate`)."""
    problem, _ = _problem(blade, f1, f2, n_modes)
    return harmonic_balance.integrate(problem, revolutions, initial, points_per_rev)


def frequency_domain(blade, f1, f2):
    """The unreduced linear periodic problem solved harmonic by harmonic.

    ``K q_0 = F1 e_tip``, ``(K - M + i C) Q_1 = -i F2 e_tip`` (``F2 sin psi = Re(-i F2 e^{i psi})``),
    ``q = q_0 + Re(Q_1 e^{i psi})``. Returns a Response with the identity modal matrix.
    """
    s = blade.system
    e = np.zeros(blade.n)
    e[blade.tip] = 1.0
    q0 = np.linalg.solve(s.K, f1 * e + harmonic_balance.dynamic_load(s))
    Q1 = np.linalg.solve(s.K - s.M + 1j * s.C, -1j * f2 * e)
    coef = np.stack([q0, Q1.real, -Q1.imag])
    return harmonic_balance.Response(coef, np.eye(blade.n))


def tip_force_for_response(blade, tip_mean, tip_amplitude):
    """``(F1, F2)`` (``m0 Omega^2 R^2``) giving a tip response of mean ``tip_mean`` and 1/rev
    amplitude ``tip_amplitude`` (/R) for ``blade`` without damping, with ``F2 > 0`` (the literal
    reading of ``F1 + F2 sin psi``). The HART I 1/rev forcing lies above the first lag frequency
    (0.60 /rev), so the 1/rev tip response is then in anti-phase: ``tip_mean - tip_amplitude sin psi``."""
    unit = frequency_domain(blade, 1.0, 1.0).coefficients[:, blade.tip]
    return float(tip_mean / unit[0]), float(abs(tip_amplitude / unit[2]))


# --------------------------------------------------------------------------------------
# Loads
# --------------------------------------------------------------------------------------

def _states(blade, response, psi):
    return tuple(blade.full(response.physical(psi, k)) for k in range(3))


def root_constraint(blade, response, f1, f2, psi):
    """Root drag shear and lag moment by the finite-element constraint method (thesis Eq. E.29):
    ``R = M_cf q** + C_cf q* + K_cf q - F_c`` on the root ``v, v'`` rows (``F_c = 0``: no force on
    the root node). ``psi`` rad; returns ``(shear, moment)``, ``(n_psi,)`` each, thesis sign."""
    s = blade.system
    b = s.beam
    q, qd, qdd = _states(blade, response, psi)
    rows = np.array([b.dof("lag", 0, 0), b.dof("lag", 1, 0)])
    F = np.zeros((len(psi), s.M_full.shape[-1]))
    F[:, blade.tip_full] = f1 + f2 * np.sin(psi)
    R = qdd @ s.M_full[rows].T + qd @ s.C_full[rows].T + q @ s.K_full[rows].T - F[:, rows]
    return R[:, 0], R[:, 1]


def element_reactions(blade, response, f1, f2, psi):
    """Drag shear and lag moment at every node but the tip by the reaction-force method (thesis
    Eq. E.34): the inboard-node entries of ``Q = M_e q** + C_e q* + K_e q - F_e`` per element.

    Returns ``(shear, moment)`` of shape ``(n_psi, n_nodes - 1)`` at ``blade.system.beam.nodes[:-1]``
    (thesis sign: the load the inboard part applies to the element).
    """
    q, qd, qdd = _states(blade, response, psi)
    n_el = blade.elements[0].shape[0]
    idx = 2 * np.arange(n_el)[:, None] + np.arange(4)[None, :]  # (e, 4) lag-only nodal dofs
    Me, Ce, Ke = blade.elements
    Q = (np.einsum("eij,sej->sei", Me, qdd[:, idx]) + np.einsum("eij,sej->sei", Ce, qd[:, idx])
         + np.einsum("eij,sej->sei", Ke, q[:, idx]))
    Q[:, -1, 2] -= f1 + f2 * np.sin(psi)  # tip force on the last element's outboard node
    if blade.absorber_element is not None:
        k, M5, C5, K5 = blade.absorber_element
        i5 = np.append(idx[k], q.shape[-1] - 1)
        Q[:, k] = (qdd[:, i5] @ M5.T + qd[:, i5] @ C5.T + q[:, i5] @ K5.T)[:, :4]
    return Q[:, :, 0], Q[:, :, 1]


def force_summation(blade, response, f1, f2, psi, r, n_gauss=6, centrifugal_only=False):
    """Axial force, drag shear and lag moment at stations ``r`` (/R) by force summation
    (thesis Eqs. E.35-E.39). ``psi`` rad. Returns a dict ``axial, shear, moment`` of arrays
    ``(n_psi, n_r)`` in the thesis sign (``m0 Omega^2 R^2``, ``m0 Omega^2 R^3``).
    ``centrifugal_only`` keeps only the steady centrifugal radial loads ``m xi`` and
    ``m_a (a + x_s)`` (those the beam carries as tension): the moments are then those of the
    constraint method exactly (a consistency check)."""
    s = blade.system
    b = s.beam
    nodes = np.asarray(b.nodes, dtype=float)
    r = np.atleast_1d(np.asarray(r, dtype=float))
    q, qd, qdd = (response.physical(psi, k) for k in range(3))  # constrained

    def at(x, Q):  # deflections (len(x) flat, n_psi) -> (n_psi, len(x))
        return modes.shape(s, Q.T, np.ravel(x)).T

    xs, ws, _ = loads._quadrature(nodes, r, n_gauss)  # (n_r, K)
    shape = (len(psi),) + xs.shape
    v, vd, vdd = (at(xs, Q).reshape(shape) for Q in (q, qd, qdd))
    v0 = at(r, q)[..., None]
    m = blade.scale * np.interp(xs, blade.section.x, blade.section.mass)
    dyn = 0.0 if centrifugal_only else 1.0
    fu = m * (xs + 2.0 * dyn * vd)
    fv = -m * (vdd - v)
    # the steady centrifugal part exactly (piecewise linear mass), the dynamic part by quadrature
    Su = blade.scale * blade.section.mass_moment(1, r)[None, :] + (ws * (fu - m * xs)).sum(-1)
    Sv = (ws * fv).sum(-1)
    Mz = (ws * ((xs - r[:, None]) * fv - (v - v0) * fu)).sum(-1)
    F = (f1 + f2 * np.sin(psi))[:, None]
    Sv = Sv + F
    Mz = Mz + (1.0 - r) * F  # the tip force has no radial component
    ab = s.absorber
    if ab is not None:
        a, ma = float(ab.station), float(ab.mass)
        va, vad, vadd = (at([a], Q)[:, 0] for Q in (q, qd, qdd))
        x, xd, xdd = q[:, -1], qd[:, -1], qdd[:, -1]
        Fu = ma * (a + blade.static_offset + dyn * (x + 2.0 * vad - xdd))
        Fv = -ma * (vadd + 2.0 * xd - va)
        inboard = (r <= a + 1e-12)[None, :]
        Su = Su + inboard * Fu[:, None]
        Sv = Sv + inboard * Fv[:, None]
        Mz = Mz + inboard * ((a - r[None, :]) * Fv[:, None] - (va[:, None] - v0[..., 0]) * Fu[:, None])
    return {"axial": -Su, "shear": -Sv, "moment": -Mz}
