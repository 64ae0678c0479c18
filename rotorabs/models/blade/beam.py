"""Rotating Euler-Bernoulli beam in coupled flap and lag bending (thesis Section 5.3).

The UMARC flap-lag beam (Bir, Chopra et al., *UMARC Theory Manual*, 1992;
thesis Eqs. 5.3-5.11) without torsion and elastic axial deformation,
linearised about the undeformed blade, discretised by Hermite cubic elements
with the nodal degrees of freedom ``v, v', w, w'`` (lag deflection, positive
towards the leading edge; flap deflection, positive up). The same element in
lag only (``directions=("lag",)``, nodal dofs ``v, v'``) is the in-plane beam
of thesis Appendix E (Eqs. E.19, E.20).

Nondimensionalisation (UMARC): lengths by ``R``, time by ``1/Omega``
(``psi = Omega t``), mass per length by the reference ``m0``; hence stiffness
``EI / (m0 Omega^2 R^4)``, tension ``T / (m0 Omega^2 R^2)``, frequencies in /rev,
and the equations are in units of ``m0 Omega^2 R`` per unit (nondimensional)
displacement. Per element of length ``l`` (thesis Eqs. 5.4-5.8):

* ``M_vv = M_ww = int m H H^T``,
* ``K_vv = int (EI_z cos^2 th + EI_y sin^2 th) H'' H''^T + int T H' H'^T - int m H H^T``,
* ``K_ww = int (EI_z sin^2 th + EI_y cos^2 th) H'' H''^T + int T H' H'^T``,
* ``K_vw = K_wv = int (EI_z - EI_y) sin th cos th H'' H''^T`` (structural
  flap-lag coupling through the pitch ``th`` = collective + pretwist),
* ``C_vw = -C_wv = -2 beta_p int m H H^T`` (Coriolis through precone),

with ``EI_y`` the flap and ``EI_z`` the lag bending stiffness and the
centrifugal tension ``T(x) = int_x^1 m xi dxi + sum_p P_p [x < x_p]``, the
point forces ``P_p`` being those of discrete masses (the radial absorber,
thesis Eq. 5.23) acting inboard of their station ``x_p``. The term
``-int m H H^T`` is the in-plane centrifugal softening ``-m Omega^2 v``. The
chordwise offset of the centre of mass from the elastic axis is neglected (it
couples torsion, which this model omits), so the blade alone has no linear
Coriolis damping without precone; Coriolis coupling of lag and flap through
the foreshortening is of second order about the undeformed blade.

Integrals use Gauss-Legendre quadrature over each element, vectorised over
elements, Gauss points and any leading case dimensions (``einsum``).
Boundary conditions (thesis Section 5.5, Fig. 5-2): ``"cantilever"`` removes
``v, v', w, w'`` of the root node (hingeless blade); ``"hinge"`` removes
``v, w`` and puts rotational springs on the root slopes (a blade on a
spring-restrained hinge at the root station; with a very stiff beam this is the
rigid blade of thesis Chapter 2 and Appendix E.9.1).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import numpy as np

__all__ = [
    "DIRECTIONS",
    "Section",
    "BeamSystem",
    "mesh",
    "gauss_legendre",
    "hermite",
    "tension",
    "assemble",
]

DIRECTIONS = ("lag", "flap")
"""Bending directions in dof order: lag ``v`` then flap ``w``."""


@dataclass(frozen=True)
class Section:
    """Spanwise distributions of a blade, piecewise linear between stations.

    All nondimensional: ``x`` station / R (increasing); ``mass`` m / m0;
    ``ei_flap`` EI_y / (m0 Omega^2 R^4); ``ei_lag`` EI_z / (m0 Omega^2 R^4);
    ``twist`` structural pretwist (rad, any reference). A step in a property
    is given by two rows at the same station.
    """

    x: np.ndarray
    mass: np.ndarray
    ei_flap: np.ndarray
    ei_lag: np.ndarray
    twist: np.ndarray

    @classmethod
    def uniform(cls, ei_flap, ei_lag, mass=1.0, twist_rate=0.0, root=0.0):
        """Uniform blade from ``root`` to 1 with linear twist ``twist_rate`` (rad per R, zero at 0.75)."""
        x = np.array([root, 1.0])
        return cls(x, np.full(2, float(mass)), np.full(2, float(ei_flap)),
                   np.full(2, float(ei_lag)), twist_rate * (x - 0.75))

    def at(self, x):
        """``(mass, ei_flap, ei_lag, twist)`` interpolated at stations ``x`` (any shape)."""
        return tuple(np.interp(x, self.x, p) for p in (self.mass, self.ei_flap, self.ei_lag,
                                                       self.twist))

    def scaled(self, ei_factor):
        """The same blade with both bending stiffnesses multiplied by ``ei_factor``."""
        return Section(self.x, self.mass, self.ei_flap * ei_factor, self.ei_lag * ei_factor,
                       self.twist)

    def mass_moment(self, power, lower=None):
        """``int_lower^1 m x^power dx`` (exact for the piecewise linear mass; ``lower`` any shape)."""
        lower = self.x[0] if lower is None else lower
        return _integral(self.x, self.mass, power, np.asarray(lower, dtype=float))


def _integral(x, m, power, lower):
    """``int_lower^x[-1] m(xi) xi^power dxi`` for piecewise linear ``m`` given at ``x`` (power <= 2).

    Simpson's rule is exact for the cubic integrands on every linear piece.
    """
    grid = np.unique(np.concatenate([x, lower.ravel()]))
    a, b = grid[:-1], grid[1:]
    mid = 0.5 * (a + b)

    def f(s):
        return np.interp(s, x, m) * s**power

    # one-sided values at the piece ends so that steps (repeated stations) are honoured
    fa = _side(x, m, a, right=True) * a**power
    fb = _side(x, m, b, right=False) * b**power
    piece = (b - a) / 6.0 * (fa + 4.0 * f(mid) + fb)
    outboard = np.concatenate([np.cumsum(piece[::-1])[::-1], [0.0]])
    return np.interp(lower, grid, outboard)


def _side(x, m, s, right):
    """``m`` at ``s`` taken from the right (``right=True``) or left side of a step."""
    if right:
        idx = np.searchsorted(x, s, side="right") - 1
    else:
        idx = np.searchsorted(x, s, side="left")
    idx = np.clip(idx, 0, len(x) - 1)
    exact = np.isclose(x[idx], s)
    return np.where(exact, m[idx], np.interp(s, x, m))


@cache
def gauss_legendre(n_gauss):
    """Gauss-Legendre points and weights on [-1, 1] (``numpy.polynomial.legendre.leggauss``), computed once
    per ``n_gauss`` and returned read-only (the assembly, the strip and the loads ask for them per case)."""
    points, weights = np.polynomial.legendre.leggauss(int(n_gauss))
    points.flags.writeable = weights.flags.writeable = False
    return points, weights


def mesh(n_elements, root=0.0, tip=1.0, stations=()):
    """Node stations (x/R) of ``n_elements`` equal elements, with the node nearest to each
    of ``stations`` moved onto it (so that a discrete mass sits at a node).

    ``root`` (the cantilever or hinge station) and ``stations`` may be arrays (broadcast
    against each other); the result has shape ``(..., n_elements + 1)``. The root and tip
    nodes never move.
    """
    root = np.asarray(root, dtype=float)
    frac = np.linspace(0.0, 1.0, n_elements + 1)
    uniform = root[..., None] + (tip - root[..., None]) * frac
    stations = [np.asarray(st, dtype=float) for st in stations]
    batch = np.broadcast_shapes(root.shape, *(st.shape for st in stations))
    nodes = np.broadcast_to(uniform, batch + frac.shape).copy()
    for st in stations:
        st = np.broadcast_to(st, batch)
        equal = np.broadcast_to(uniform, batch + frac.shape)[..., 1:-1]
        k = 1 + np.argmin(np.abs(equal - st[..., None]), axis=-1)
        np.put_along_axis(nodes, k[..., None], st[..., None], axis=-1)
    if np.any(np.diff(nodes, axis=-1) <= 0):
        raise ValueError(f"stations cannot be placed on a {n_elements}-element mesh")
    return nodes


def hermite(s, length):
    """Hermite cubic shape functions on an element (thesis Eq. 5.11).

    Parameters
    ----------
    s : array, local coordinate ``(x - x_1) / l`` in ``[0, 1]``.
    length : array, element length ``l`` (broadcast with ``s``).

    Returns
    -------
    H, dH, ddH : arrays ``(..., 4)``: the functions for ``[u_1, u_1', u_2, u_2']`` and
    their first and second derivatives with respect to ``x``.
    """
    s, ln = np.broadcast_arrays(np.asarray(s, dtype=float), np.asarray(length, dtype=float))
    s, ln = s[..., None], ln[..., None]
    one = np.ones_like(s)
    H = np.concatenate([1 - 3 * s**2 + 2 * s**3, ln * (s - 2 * s**2 + s**3),
                        3 * s**2 - 2 * s**3, ln * (-s**2 + s**3)], axis=-1)
    dH = np.concatenate([(-6 * s + 6 * s**2) / ln, (1 - 4 * s + 3 * s**2) * one,
                         (6 * s - 6 * s**2) / ln, (-2 * s + 3 * s**2) * one], axis=-1)
    ddH = np.concatenate([(-6 + 12 * s) / ln**2, (-4 + 6 * s) / ln,
                          (6 - 12 * s) / ln**2, (-2 + 6 * s) / ln], axis=-1)
    return H, dH, ddH


def tension(section, x, mass_scale=1.0, point_forces=()):
    """Centrifugal tension ``T(x) / (m0 Omega^2 R^2)`` at stations ``x``.

    ``T(x) = mass_scale int_x^1 m xi dxi + sum_p P_p [x < x_p]``.

    Parameters
    ----------
    section : Section.
    x : array of stations.
    mass_scale : array broadcast against ``x``, factor on the blade mass (reduced for an absorber).
    point_forces : sequence of ``(station, force)``, both arrays broadcast against ``x``:
        outward point loads (e.g. the absorber's ``m_a (a + x_s)``) acting inboard of ``station``.
    """
    x = np.asarray(x, dtype=float)
    T = np.asarray(mass_scale, dtype=float) * section.mass_moment(1, x)
    for station, force in point_forces:
        T = T + np.asarray(force, dtype=float) * (x < np.asarray(station, dtype=float))
    return T


@dataclass(frozen=True)
class BeamSystem:
    """Assembled beam matrices, before and after the root boundary conditions.

    Attributes
    ----------
    nodes : ``(..., n_nodes)`` node stations x/R.
    directions : bending directions present, in dof order.
    M_full, C_full, K_full : ``(..., n_full, n_full)`` unconstrained matrices, nodal dofs
        ordered node by node, ``[v, v', w, w']`` (or ``[v, v']`` in lag only).
    free : ``(n,)`` indices of the unconstrained dofs kept by the boundary conditions.
    M, C, K : ``(..., n, n)`` the constrained matrices (``free`` rows and columns, plus
        the root springs of a hinged root).
    mass_scale : ``(...)`` or scalar, the factor on the section's distributed mass the matrices
        were assembled with (the loads' inertia uses the same).
    """

    nodes: np.ndarray
    directions: tuple
    M_full: np.ndarray
    C_full: np.ndarray
    K_full: np.ndarray
    free: np.ndarray
    M: np.ndarray
    C: np.ndarray
    K: np.ndarray
    mass_scale: np.ndarray | float = 1.0

    @property
    def dofs_per_node(self):
        return 2 * len(self.directions)

    def dof(self, direction, component=0, node=slice(None)):
        """Unconstrained index of ``direction`` (``"lag"``/``"flap"``) displacement
        (``component=0``) or slope (``1``) at ``node``."""
        d = self.directions.index(direction)
        idx = np.arange(self.nodes.shape[-1]) * self.dofs_per_node + 2 * d + component
        return idx[node]


def _element_dofs(n_elements, n_dir):
    """Global (unconstrained) indices ``(n_elements, 4 n_dir)`` of each element's dofs,
    local order ``[d0: u1, u1', u2, u2', d1: ...]``."""
    e = np.arange(n_elements)[:, None]
    i = np.arange(4 * n_dir)[None, :]
    d, loc = np.divmod(i, 4)
    node = e + loc // 2
    return node * (2 * n_dir) + 2 * d + loc % 2


def assemble(section, nodes, *, directions=DIRECTIONS, collective=0.0, precone=0.0,
             mass_scale=1.0, point_forces=(), root="cantilever", root_springs=(0.0, 0.0),
             n_gauss=6):
    """Assemble the nondimensional rotating-beam matrices.

    Parameters
    ----------
    section : Section, spanwise distributions.
    nodes : ``(..., n_elements + 1)`` node stations x/R (see :func:`mesh`).
    directions : ``("lag", "flap")`` for the coupled beam, ``("lag",)`` for the in-plane beam
        (the flap dofs and the pitch coupling are dropped; the lag stiffness is then
        ``EI_z cos^2 th + EI_y sin^2 th``), ``("flap",)`` for the out-of-plane beam.
    collective : rad, pitch added to the pretwist (array ``(...)`` allowed).
    precone : rad, ``beta_p`` (order epsilon; Coriolis coupling only).
    mass_scale : array ``(...)``, factor on the distributed mass.
    point_forces : ``(station, force)`` pairs, arrays ``(...)``, added to the tension
        (see :func:`tension`).
    root : ``"cantilever"`` or ``"hinge"``.
    root_springs : ``(k_lag, k_flap)`` hinge spring stiffnesses in units of
        ``m0 Omega^2 R^3`` per radian (``"hinge"`` only; array ``(...)`` allowed).
    n_gauss : Gauss points per element.

    Returns
    -------
    BeamSystem with leading dimensions broadcast from the array parameters.
    """
    directions = tuple(directions)
    n_dir = len(directions)
    nodes = np.asarray(nodes, dtype=float)
    n_el = nodes.shape[-1] - 1
    length = np.diff(nodes, axis=-1)
    gs, gw = gauss_legendre(n_gauss)
    s = 0.5 * (gs + 1.0)
    xg = nodes[..., :-1, None] + length[..., None] * s  # (..., e, g)
    wg = 0.5 * gw * length[..., None]  # (..., e, g) weights incl. Jacobian
    H, dH, ddH = hermite(s, length[..., None])  # (..., e, g, 4)

    def field(value):
        return np.asarray(value, dtype=float)[..., None, None]

    mass, ei_y, ei_z, twist = section.at(xg)
    theta = field(collective) + twist
    T = tension(section, xg, field(mass_scale),
                [(field(st), field(f)) for st, f in point_forces])
    m = field(mass_scale) * mass
    c, sn = np.cos(theta), np.sin(theta)
    ei = {("lag", "lag"): ei_z * c**2 + ei_y * sn**2,
          ("flap", "flap"): ei_z * sn**2 + ei_y * c**2,
          ("lag", "flap"): (ei_z - ei_y) * sn * c}
    ei[("flap", "lag")] = ei[("lag", "flap")]

    def integral(f, A, B):  # sum_g f w_g A_gi B_gj per element, as a batched matrix product
        return np.matmul(np.swapaxes(A * (f * wg)[..., None], -1, -2), B)

    mHH = integral(m, H, H)
    tHH = integral(T, dH, dH)
    batch = np.broadcast_shapes(mHH.shape[:-3], tHH.shape[:-3], theta.shape[:-2],
                                np.shape(precone))
    Me = np.zeros(batch + (n_el, 4 * n_dir, 4 * n_dir))
    Ce = np.zeros_like(Me)
    Ke = np.zeros_like(Me)
    for i, di in enumerate(directions):
        bi = slice(4 * i, 4 * i + 4)
        Me[..., bi, bi] = mHH
        Ke[..., bi, bi] += tHH - (mHH if di == "lag" else 0.0)
        for j, dj in enumerate(directions):
            bj = slice(4 * j, 4 * j + 4)
            Ke[..., bi, bj] += integral(ei[(di, dj)], ddH, ddH)
            if di != dj:
                sign = -1.0 if di == "lag" else 1.0
                Ce[..., bi, bj] = sign * 2.0 * np.asarray(precone)[..., None, None, None] * mHH

    n_full = (n_el + 1) * 2 * n_dir
    idx = _element_dofs(n_el, n_dir)

    def glob(Ae):  # element matrices added into the global one at their dofs (neighbours share a node)
        out = np.zeros(Ae.shape[:-3] + (n_full, n_full))
        for e in range(n_el):
            out[..., idx[e][:, None], idx[e][None, :]] += Ae[..., e, :, :]
        return out

    M_full, C_full, K_full = glob(Me), glob(Ce), glob(Ke)

    if root == "cantilever":
        fixed = np.arange(2 * n_dir)
    elif root == "hinge":
        fixed = np.arange(0, 2 * n_dir, 2)
    else:
        raise ValueError(f"unknown root condition {root!r}")
    free = np.setdiff1d(np.arange(n_full), fixed)
    sel = np.ix_(free, free)
    M, C, K = M_full[..., sel[0], sel[1]], C_full[..., sel[0], sel[1]], K_full[..., sel[0], sel[1]]
    if root == "hinge":
        K = K.copy()
        springs = {"lag": root_springs[0], "flap": root_springs[1]}
        for d, name in enumerate(directions):
            k = int(np.flatnonzero(free == 2 * d + 1)[0])
            K[..., k, k] = K[..., k, k] + np.asarray(springs[name], dtype=float)
    return BeamSystem(nodes, directions, M_full, C_full, K_full, free, M, C, K, np.asarray(mass_scale, dtype=float))
