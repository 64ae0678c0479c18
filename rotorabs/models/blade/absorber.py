"""Radial absorber embedded in the elastic blade (thesis Section 5.4, Eqs. 5.25-5.30).

The absorber's contributions are evaluated by :mod:`rotorabs.models.generated.blade_absorber`,
numpy code generated from the sympy derivation :mod:`rotorabs.derivations.blade_absorber`
(the single source of its terms):
in the local coordinates ``[v, w, x]`` (blade lag and flap deflection at the
absorber station, absorber slide)

* mass ``m_a`` on ``v, w`` and ``x``;
* Coriolis coupling ``+2 m_a x*`` in the lag equation and ``-2 m_a v*`` in the
  absorber equation (Eq. 5.29); precone Coriolis ``-/+ 2 beta_p m_a`` between
  ``v`` and ``w`` (Eq. 5.26);
* centrifugal softening ``-m_a v`` (lag) and ``-m_a x`` (absorber), spring
  ``k_a x``, damper ``c_a x*`` (Eq. 5.28), precone term ``beta_p m_a`` between
  ``w`` and ``x``;
* constant loads ``m_a (a + x_s)`` on ``x`` (its centrifugal load) and
  ``-beta_p m_a (a + x_s)`` on ``w`` (Eq. 5.30);
* the centrifugal force ``m_a (a + x_s)`` added to the blade tension inboard of
  the station (Eqs. 5.23, 5.27), passed to :func:`rotorabs.models.blade.beam.assemble`.

The local ``v, w`` rows and columns are spread onto the blade's nodal dofs with
the Hermite shape functions at the absorber station (exactly the nodal ``v_k,
w_k`` when the station is a node, as in thesis Fig. 5-2), and the absorber adds
one row and column at the end of the blade matrices.

Units: nondimensional as the beam (lengths by R, time by 1/Omega, masses by
``m0 R``): ``m_a`` = absorber mass / (m0 R), ``k_a`` = k_a / (m0 R Omega^2),
``c_a`` = c_a / (m0 R Omega), ``x`` = x_r / R.

Tuning (thesis Sections 2.2, 5.5.1, 5.8.1): the absorber's rotating frequency
is ``omega_a^2 = k_a / m_a - Omega^2``; ``alpha_f = omega_a / omega_L1`` with
``omega_L1`` the first rotating lag frequency of the baseline blade (no
absorber, full blade mass); ``zeta_a = c_a / (2 m_a omega_a)``. The static
spring holds the centrifugal load ``m_a Omega^2 a`` at the static offset
``x_s``: ``(k_static - m_a Omega^2) x_s = m_a Omega^2 a``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rotorabs.models.blade import beam
from rotorabs.models.generated import blade_absorber as generated

__all__ = [
    "Absorber",
    "BladeSystem",
    "tuned",
    "static_stiffness",
    "attach",
    "blade_with_absorber",
]


@dataclass(frozen=True)
class Absorber:
    """A radial absorber; every field an array broadcast over cases, nondimensional.

    station : a = absorber station / R (its node, or any point of the blade).
    mass : m_a / (m0 R).
    stiffness : dynamic spring k_a / (m0 R Omega^2).
    damping : c_a / (m0 R Omega).
    static_offset : x_s / R, static slide under the centrifugal load (enters the tension
        share and the constant loads only).
    """

    station: np.ndarray
    mass: np.ndarray
    stiffness: np.ndarray
    damping: np.ndarray
    static_offset: np.ndarray = 0.0

    def parameters(self, precone=0.0):
        """Arguments of the generated derivation, in the order of
        :data:`rotorabs.models.generated.blade_absorber.PARAMETERS`."""
        return (self.mass, self.station, self.static_offset, self.stiffness, self.damping,
                precone)

    def tension_share(self):
        """``(station, force)`` for :func:`rotorabs.models.blade.beam.assemble`."""
        return self.station, generated.evaluate(*self.parameters())["tension"]

    @property
    def frequency(self):
        """Rotating natural frequency ``omega_a / Omega = sqrt(k_a / m_a - 1)``, /rev."""
        return np.sqrt(np.asarray(self.stiffness) / np.asarray(self.mass) - 1.0)


def tuned(station, mass, zeta_a, alpha_f, nu_lag, static_offset=0.0):
    """Absorber with the dynamic spring tuned to ``alpha_f`` times the lag frequency.

    ``omega_a = alpha_f nu_lag`` (/rev), ``k_a = m_a (1 + omega_a^2)``,
    ``c_a = 2 zeta_a m_a omega_a`` (nondimensional, see the module docstring).
    """
    omega_a = np.asarray(alpha_f, dtype=float) * np.asarray(nu_lag, dtype=float)
    mass = np.asarray(mass, dtype=float)
    return Absorber(np.asarray(station, dtype=float), mass, mass * (1.0 + omega_a**2),
                    2.0 * np.asarray(zeta_a) * mass * omega_a,
                    np.asarray(static_offset, dtype=float))


def static_stiffness(station, mass, static_offset):
    """Static spring ``k_static / (m0 R Omega^2) = m_a (a + x_s) / x_s`` giving the offset ``x_s``
    (infinite for ``x_s = 0``)."""
    with np.errstate(divide="ignore"):
        return np.asarray(mass) * (np.asarray(station) + np.asarray(static_offset)) / np.asarray(
            static_offset)


@dataclass(frozen=True)
class BladeSystem:
    """Blade-absorber matrices (thesis Eq. 5.25): blade dofs, then the absorber ``x_r / R``.

    beam : the blade's BeamSystem (assembled with the absorber's tension share).
    absorber : the Absorber, or ``None`` for the bare blade.
    M, C, K : ``(..., n, n)`` constrained matrices (``n`` = free blade dofs + absorber).
    f : ``(..., n)`` constant loads (absorber centrifugal load; precone component).
    M_full, C_full, K_full, f_full : the same before the root boundary conditions.
    coupling : ``(..., n_full_blade, 2)`` shape-function vectors of the absorber station on
        the unconstrained lag (column 0) and flap (column 1) dofs.
    """

    beam: beam.BeamSystem
    absorber: Absorber | None
    M: np.ndarray
    C: np.ndarray
    K: np.ndarray
    f: np.ndarray
    M_full: np.ndarray
    C_full: np.ndarray
    K_full: np.ndarray
    f_full: np.ndarray
    coupling: np.ndarray | None

    def groups(self):
        """Indices in the constrained system of the ``"lag"``, ``"flap"`` and ``"absorber"`` dofs."""
        b = self.beam
        out = {}
        for name in beam.DIRECTIONS:
            if name in b.directions:
                both = np.concatenate([b.dof(name, 0), b.dof(name, 1)])
                out[name] = np.flatnonzero(np.isin(b.free, both))
        if self.absorber is not None:
            out["absorber"] = np.array([len(b.free)])
        return out


def _station_vectors(nodes, station, directions, n_full):
    """Shape-function vectors ``(..., n_full, len(directions))`` of ``station`` on the
    unconstrained dofs."""
    nodes = np.asarray(nodes, dtype=float)
    station = np.asarray(station, dtype=float)
    batch = np.broadcast_shapes(nodes.shape[:-1], station.shape)
    nodes = np.broadcast_to(nodes, batch + nodes.shape[-1:])
    station = np.broadcast_to(station, batch)
    n_el = nodes.shape[-1] - 1
    e = np.clip(np.sum(nodes[..., 1:-1] <= station[..., None], axis=-1), 0, n_el - 1)
    x1 = np.take_along_axis(nodes, e[..., None], axis=-1)[..., 0]
    x2 = np.take_along_axis(nodes, e[..., None] + 1, axis=-1)[..., 0]
    H, _, _ = beam.hermite((station - x1) / (x2 - x1), x2 - x1)  # (..., 4)
    n_dir = len(directions)
    out = np.zeros(batch + (n_full, len(directions)))
    for d in range(n_dir):
        for i in range(4):
            idx = (e + i // 2) * (2 * n_dir) + 2 * d + i % 2
            np.put_along_axis(out[..., d], idx[..., None], H[..., i : i + 1], axis=-1)
    return out


def attach(system, absorber, precone=0.0):
    """Add the absorber's row, column and station terms to an assembled blade.

    Parameters
    ----------
    system : BeamSystem, assembled with ``point_forces=[absorber.tension_share()]`` so that
        the tension inboard of the absorber includes its centrifugal force.
    absorber : Absorber or ``None`` (returns the bare blade as a BladeSystem).
    precone : rad.
    """
    if absorber is None:
        return BladeSystem(system, None, system.M, system.C, system.K,
                           np.zeros(system.M.shape[:-1]), system.M_full, system.C_full,
                           system.K_full, np.zeros(system.M_full.shape[:-1]), None)
    local = generated.evaluate(*absorber.parameters(precone))  # M, C, K (..., 3, 3), f (..., 3, 1)
    load = local["f"][..., 0]  # (..., 3)
    n_full = system.M_full.shape[-1]
    dirs = system.directions
    # local coordinate order [v, w, x]; keep the directions the blade has
    cols = [beam.DIRECTIONS.index(d) for d in dirs] + [2]
    Hs = _station_vectors(system.nodes, absorber.station, dirs, n_full)  # (..., n_full, nd)
    batch = np.broadcast_shapes(Hs.shape[:-2], local["M"].shape[:-2], system.M_full.shape[:-2])
    nd = len(dirs)
    T = np.zeros(batch + (n_full + 1, nd + 1))  # maps local [dirs..., x] to full dofs
    T[..., :n_full, :nd] = Hs
    T[..., n_full, nd] = 1.0

    def full(blade_matrix, key):
        out = np.zeros(batch + (n_full + 1, n_full + 1))
        out[..., :n_full, :n_full] = blade_matrix
        loc = local[key][..., cols, :][..., :, cols]
        return out + np.einsum("...ia,...ab,...jb->...ij", T, loc, T)

    M_full = full(system.M_full, "M")
    C_full = full(system.C_full, "C")
    K_full = full(system.K_full, "K")
    f_full = np.einsum("...ia,...a->...i", T, load[..., cols])
    keep = np.concatenate([system.free, [n_full]])
    sel = np.ix_(keep, keep)
    M = M_full[..., sel[0], sel[1]]
    C = C_full[..., sel[0], sel[1]]
    K = K_full[..., sel[0], sel[1]].copy()
    # root springs of a hinged root exist only in the constrained blade matrices
    n_free = len(system.free)
    K[..., :n_free, :n_free] += system.K - system.K_full[..., system.free[:, None], system.free]
    return BladeSystem(system, absorber, M, C, K, f_full[..., keep], M_full, C_full, K_full,
                       f_full, Hs)


def blade_with_absorber(section, n_elements, a, zeta_a, alpha_m, alpha_f, nu_lag, *,
                        static_offset=0.0, directions=beam.DIRECTIONS, collective=0.0,
                        precone=0.0, root="cantilever", root_springs=(0.0, 0.0),
                        keep_mass=True, n_gauss=6, root_station=None):
    """Blade with an absorber at ``a`` tuned to ``alpha_f nu_lag``, batched over the parameters.

    The mesh has ``n_elements`` equal elements with the node nearest to ``a`` moved onto it.
    ``alpha_m`` is the absorber mass over the baseline blade mass ``int m dx`` (in ``m0 R``);
    with ``keep_mass`` the blade mass is scaled by ``1 - alpha_m`` so that blade plus
    absorber keep the baseline total mass (thesis Section 5.8.1). ``nu_lag`` is the baseline
    blade's first rotating lag frequency (/rev) to which ``alpha_f`` refers.
    ``root_station`` (r/R, array allowed) is the cantilever or hinge station, default the
    section's first station; the beam, and the blade mass to which ``alpha_m`` refers, start
    there (the section must cover it).
    All of ``a, zeta_a, alpha_m, alpha_f, nu_lag, collective, root_station`` broadcast
    against each other.
    """
    a, zeta_a, alpha_m, alpha_f, nu_lag = np.broadcast_arrays(
        *(np.asarray(p, dtype=float) for p in (a, zeta_a, alpha_m, alpha_f, nu_lag)))
    root_station = section.x[0] if root_station is None else np.asarray(root_station, dtype=float)
    blade_mass = section.mass_moment(0, lower=root_station)
    absorber = tuned(a, alpha_m * blade_mass, zeta_a, alpha_f, nu_lag, static_offset)
    nodes = beam.mesh(n_elements, root=root_station, stations=[a])
    scale = 1.0 - alpha_m if keep_mass else np.ones_like(alpha_m)
    system = beam.assemble(section, nodes, directions=directions, collective=collective,
                           precone=precone, mass_scale=scale,
                           point_forces=[absorber.tension_share()], root=root,
                           root_springs=root_springs, n_gauss=n_gauss)
    return attach(system, absorber, precone)
