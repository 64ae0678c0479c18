"""Articulated rotor with a radial absorber in every blade, on a translating hub: batched stability.

The equations are those of :mod:`rotorabs.derivations.articulated_absorber` (evaluated by the
generated :mod:`rotorabs.models.generated.articulated_absorber`) for the blades and their
absorbers, and of :func:`rotorabs.derivations.articulated_rotor.derive_hub` for the hub: the
articulated rotor of :mod:`rotorabs.models.articulated_rotor` (Hammond 1974) plus, in each
blade ``i``, a point mass ``m_a`` sliding along the blade at the distance ``a + x_s + x_a``
from the lag hinge on a spring ``k_a`` (unstretched at ``a``) and a damper ``c_a``. Dimensional
SI units throughout (kg, m, s, rad); rotor speed ``Omega`` in rad/s. Every blade may have its
own blade and absorber parameters.

Coordinates and time
--------------------
Rotating-frame coordinates ``q = [zeta_0 ... zeta_{N_b-1}, x_a0 ... x_a{N_b-1}, x, y]`` (lag
angles in rad, absorber slides from their static offsets in m, hub displacements in m), grouped
by degree of freedom as :func:`rotorabs.mbc.to_fixed_frame` expects; blade ``i`` at the azimuth
``psi + 2 pi i / N_b``. :func:`second_order` gives the dimensional ``M q.. + C q. + K q = f``
(``. = d/dt``) for any rotor speed, acceleration and jerk (the varying-speed form of the
derivation, for spin-up studies); the stability analyses take a constant speed, use the
azimuth as time (``d/dt = Omega d/dpsi``, state ``[q, dq/dpsi]``, :func:`state_matrix`, 1/rev)
and return exponents in 1/s.

Static offset: each absorber is linearised about ``x_s = m_a (e + a) Omega^2 / (k_a - m_a
Omega^2)`` (:func:`static_offset`); where ``k_a <= m_a Omega^2`` (static divergence) ``x_s``
and everything computed from it is ``NaN``.

Stability: for identical blades the multiblade system (:func:`multiblade`) is constant and its
eigenvalues are the exponents (:func:`multiblade_eigenvalues`); for dissimilar blades the
fixed-frame Floquet exponents (:func:`floquet_exponents`, RK4 monodromy stacked over the batch)
and the Hill exponents of the multiblade system (:func:`hill_exponents`) as in
:mod:`rotorabs.models.articulated_rotor`.

Hub mass: ``hub_mass_includes_blades=False`` (the default): the hub masses of the
:class:`~rotorabs.models.articulated_rotor.ArticulatedRotor` are the hub's own and the blades'
and absorbers' masses add to them; ``True``: both are subtracted from the given masses.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rotorabs import floquet, hill, linear, mbc
from rotorabs.models import articulated_rotor as ar
from rotorabs.models.generated import articulated_absorber as generated
from rotorabs.models.generated import articulated_rotor as generated_hub

ABSORBER_FIELDS = ("absorber_mass", "absorber_station", "absorber_stiffness", "absorber_damping")
"""Per-blade absorber parameters of :class:`AbsorberRotor`: ``m_a`` (kg), ``a`` (m from the lag hinge,
the unstretched position), ``k_a`` (N/m), ``c_a`` (N s/m)."""


@dataclass(frozen=True)
class AbsorberRotor:
    """An articulated rotor (SI) and one radial absorber per blade; arrays broadcast to a batch ``(...)``.

    ``rotor``: the blades and the hub (:class:`rotorabs.models.articulated_rotor.ArticulatedRotor`).
    Absorber parameters broadcast to ``(..., n_blades)`` (a scalar: the same in every blade):
    ``absorber_mass`` (kg), ``absorber_station`` (m, distance of the unstretched spring's mass position
    from the lag hinge), ``absorber_stiffness`` (N/m), ``absorber_damping`` (N s/m).
    """

    rotor: ar.ArticulatedRotor
    absorber_mass: object
    absorber_station: object
    absorber_stiffness: object
    absorber_damping: object

    @property
    def n_blades(self) -> int:
        return self.rotor.n_blades

    def blade(self, name):
        """Blade or absorber parameter ``name`` as a float array ``(..., n_blades)``."""
        if name not in ABSORBER_FIELDS:
            return self.rotor.blade(name)
        value = np.asarray(getattr(self, name), dtype=float)
        return np.broadcast_to(value, value.shape[:-1] + (self.n_blades,)) if value.ndim else \
            np.full(self.n_blades, float(value))

    def hub(self, name):
        """Hub parameter ``name`` as a float array ``(...)``."""
        return self.rotor.hub(name)

    @property
    def batch_shape(self):
        """Broadcast batch shape of all parameters (without the blade axis)."""
        return np.broadcast_shapes(self.rotor.batch_shape, *(self.blade(n).shape[:-1] for n in ABSORBER_FIELDS))

    def _map(self, rotor, absorber):
        return AbsorberRotor(rotor, **{n: absorber(self.blade(n)) for n in ABSORBER_FIELDS})

    def expanded(self, count: int = 1):
        """The same rotor with ``count`` new trailing batch axes (for grids of azimuths)."""
        extra = (None,) * count
        return self._map(self.rotor.expanded(count), lambda v: v[(..., *extra, slice(None))])

    def flattened(self, shape):
        """The rotor broadcast to the batch ``shape`` and flattened to one batch axis."""
        size = int(np.prod(shape, dtype=int))
        return self._map(self.rotor.flattened(shape),
                         lambda v: np.broadcast_to(v, tuple(shape) + (self.n_blades,)).reshape(size, -1))

    def subset(self, index):
        """Batch points ``index`` of a :meth:`flattened` rotor."""
        return self._map(self.rotor.subset(index), lambda v: v[index])


def static_offset(model: AbsorberRotor, rotor_speed, rotor_acceleration=0.0, rotor_jerk=0.0):
    """Static slide ``x_s`` (m) of each absorber under centrifugal load and its time derivatives.

    ``x_s = (e + a) g`` with ``g = m_a Omega^2 / (k_a - m_a Omega^2)``; ``x_s. = (e + a) g' Omega.``
    and ``x_s.. = (e + a) (g'' Omega.^2 + g' Omega..)`` with ``g' = 2 m_a k_a Omega / D^2``, ``g'' =
    2 m_a k_a (k_a + 3 m_a Omega^2) / D^3``, ``D = k_a - m_a Omega^2``. Rotor speed (rad/s), acceleration
    (rad/s^2) and jerk (rad/s^3) broadcast against the batch; returns ``(x_s, x_s_dot, x_s_ddot)`` in
    m, m/s, m/s^2, each ``(..., n_blades)``, ``NaN`` where ``k_a <= m_a Omega^2`` (static divergence).
    """
    omega, alpha, jerk = (np.asarray(v, dtype=float)[..., None] for v in (rotor_speed, rotor_acceleration, rotor_jerk))
    m_a, k_a = model.blade("absorber_mass"), model.blade("absorber_stiffness")
    radius = model.blade("hinge_offset") + model.blade("absorber_station")
    margin = k_a - m_a * omega**2
    D = np.where(margin > 0, margin, np.nan)
    g1 = 2 * m_a * k_a * omega / D**2
    g2 = 2 * m_a * k_a * (k_a + 3 * m_a * omega**2) / D**3
    return radius * m_a * omega**2 / D, radius * g1 * alpha, radius * (g2 * alpha**2 + g1 * jerk)


def _hub(model: AbsorberRotor):
    """The hub's own ``M, C, K`` (2 x 2, SI), the blades and absorbers removed when the masses include them."""
    args = [model.hub(n) for n in ar.HUB_FIELDS]
    if model.rotor.hub_mass_includes_blades:
        total = (model.blade("blade_mass") + model.blade("absorber_mass")).sum(axis=-1)
        args[0], args[1] = args[0] - total, args[1] - total
    return generated_hub.evaluate_hub(*args)


def second_order(model: AbsorberRotor, rotor_speed, psi=0.0, rotor_acceleration=0.0, rotor_jerk=0.0):
    """Dimensional rotating-frame ``M, C, K, f`` (SI, ``d/dt``) at the azimuth ``psi`` (rad) of blade 0.

    Linearised about zero lag and hub motion and the static offsets :func:`static_offset` at the
    current rotor speed (rad/s), acceleration (rad/s^2) and jerk (rad/s^3). Shapes ``(..., 2 N_b + 2,
    2 N_b + 2)`` and ``(..., 2 N_b + 2)`` in ``[zeta_0.., x_a0.., x, y]``; the batch is the broadcast of
    the rotor's, the speeds' and ``psi``. ``f`` is the load of the reference motion (N m, N; see
    :mod:`rotorabs.derivations.articulated_absorber`): zero in the absorber rows at constant speed.
    """
    nb = model.n_blades
    omega, alpha = (np.asarray(v, dtype=float)[..., None] for v in (rotor_speed, rotor_acceleration))
    azimuth = np.asarray(psi, dtype=float)[..., None] + 2 * np.pi * np.arange(nb) / nb
    offset = static_offset(model, rotor_speed, rotor_acceleration, rotor_jerk)
    fields = (*ar.BLADE_FIELDS, *ABSORBER_FIELDS)
    blades = generated.evaluate_blade(*(model.blade(n) for n in fields), omega, alpha, *offset, azimuth)
    hub = _hub(model)
    shape = np.broadcast_shapes(blades["M"].shape[:-3], hub["M"].shape[:-2])
    n = 2 * nb + 2
    out = []
    for key in ("M", "C", "K", "f"):
        b = np.broadcast_to(blades[key], shape + blades[key].shape[-3:])
        mat = np.zeros(shape + (n, b.shape[-1] if key == "f" else n))
        for i in range(nb):  # each blade's rows and columns: its lag, its absorber, the hub
            rows = np.array([i, nb + i, n - 2, n - 1])
            if key == "f":
                mat[..., rows, :] += b[..., i, :, :]
            else:
                mat[..., rows[:, None], rows] += b[..., i, :, :]
        if key != "f":
            mat[..., n - 2:, n - 2:] += hub[key]
        out.append(mat[..., 0] if key == "f" else mat)
    return tuple(out)


def _constant_speed(model: AbsorberRotor, rotor_speed, psi):
    """``M, C, K`` at a constant speed for ``d/dpsi`` (``Omega^2 M, Omega C, K``, SI times ``Omega^k``)."""
    M, C, K, _ = second_order(model, rotor_speed, psi)
    return ar._azimuth_time(M, C, K, rotor_speed)


def state_matrix(model: AbsorberRotor, rotor_speed, psi=0.0):
    """Rotating-frame ``A(psi)`` (1/rev) of the state ``[q, dq/dpsi]`` at a constant speed.

    Shape ``(..., 4 N_b + 4, 4 N_b + 4)``; ``M^-1`` by the arrow structure of the mass matrix
    (lag and absorber coordinates couple inertially only through the hub).
    """
    rows = _state_rows(model, rotor_speed, psi)
    n = rows.shape[-2]
    A = np.zeros(rows.shape[:-2] + (2 * n, 2 * n))
    A[..., :n, n:] = np.eye(n)
    A[..., n:, :] = rows
    return A


def _state_rows(model: AbsorberRotor, rotor_speed, psi=0.0):
    """Lower rows ``-M^-1 [K, C]`` of :func:`state_matrix`, ``(..., 2 N_b + 2, 4 N_b + 4)``."""
    M, C, K = _constant_speed(model, rotor_speed, psi)
    return -ar._solve_mass(M, np.concatenate([K, C], axis=-1), 2 * model.n_blades)


def multiblade(model: AbsorberRotor, rotor_speed, psi=0.0):
    """Multiblade ``M, C, K`` for ``d/dpsi`` at the azimuth ``psi``, constant speed.

    Coordinates ``[zeta_<k>.., x_a<k>.., x, y]`` with ``k`` in :func:`rotorabs.mbc.fixed_names`.
    Independent of ``psi`` for identical blades; periodic (period ``2 pi``) otherwise.
    """
    return mbc.to_fixed_frame(*_constant_speed(model, rotor_speed, psi), psi, model.n_blades, 2)


def multiblade_state_matrix(model: AbsorberRotor, rotor_speed, psi=0.0):
    """State matrix (1/rev) of the multiblade system at ``psi``, state ``[z, dz/dpsi]``."""
    return linear.state_matrix(*multiblade(model, rotor_speed, psi))


def diverged(model: AbsorberRotor, rotor_speed):
    """``True`` (batch shape) where some absorber has no static equilibrium, ``k_a <= m_a Omega^2``."""
    omega = np.asarray(rotor_speed, dtype=float)[..., None]
    k_a, m_a = model.blade("absorber_stiffness"), model.blade("absorber_mass")
    return np.any(k_a <= m_a * omega**2, axis=-1)


def _batch(model: AbsorberRotor, rotor_speed):
    """The model and speeds broadcast and flattened: ``(flat model, speeds, statically stable, shape)``."""
    omega = ar._positive(rotor_speed)
    shape = np.broadcast_shapes(model.batch_shape, omega.shape)
    flat, omega = model.flattened(shape), np.broadcast_to(omega, shape).reshape(-1)
    return flat, omega, ~diverged(flat, omega), shape


def _by_real_part(s):
    """Indices sorting ``s`` by decreasing real part along the last axis, ``NaN`` last."""
    return np.argsort(-np.nan_to_num(s.real, nan=-np.inf), axis=-1, kind="stable")


def harmonic_groups(n_blades: int):
    """Index arrays of the uncoupled groups of the multiblade coordinates ``[zeta_<k>.., x_a<k>.., x, y]``.

    For identical blades (``N_b >= 3``) the multiblade system separates by harmonic: the cyclic
    ``1c, 1s`` coordinates with the hub, and the collective, each higher cyclic pair and the
    differential on their own (they meet the hub only through harmonic 1 of the azimuth).
    """
    if n_blades < 3:
        raise ValueError("the multiblade system of identical blades is constant only for N_b >= 3")
    harmonic = [name.rstrip("cs") for name in mbc.fixed_names(n_blades)]
    groups = []
    for h in dict.fromkeys(harmonic):
        where = [i for i, k in enumerate(harmonic) if k == h]
        index = where + [n_blades + i for i in where] + ([2 * n_blades, 2 * n_blades + 1] if h == "1" else [])
        groups.append(np.array(index))
    return groups


def multiblade_eigenvalues(model: AbsorberRotor, rotor_speed):
    """Eigenvalues (1/s) of the constant multiblade system of identical blades, ``(..., 4 N_b + 4)``.

    Solved group by group (:func:`harmonic_groups`); sorted by decreasing real part; ``NaN`` where
    an absorber diverges statically. Only meaningful when all blades (and absorbers) are alike (the
    caller's responsibility).
    """
    flat, omega, ok, shape = _batch(model, rotor_speed)
    s = np.full((omega.size, 4 * model.n_blades + 4), np.nan, dtype=complex)
    if ok.any():
        M, C, K = multiblade(flat.subset(ok), omega[ok])
        parts = [np.linalg.eigvals(linear.state_matrix(*(X[..., g[:, None], g] for X in (M, C, K))))
                 for g in harmonic_groups(model.n_blades)]
        s[ok] = np.concatenate(parts, axis=-1) * omega[ok, None]
    return np.take_along_axis(s, _by_real_part(s), axis=-1).reshape(shape + (s.shape[-1],))


def multiblade_modes(model: AbsorberRotor, rotor_speed):
    """Eigenvalues (1/s) and displacement vectors of the constant multiblade system of identical blades.

    Returns ``(eigenvalues, vectors)``: ``(..., 4 N_b + 4)`` sorted by decreasing real part and
    ``(..., 2 N_b + 2, 4 N_b + 4)``, rows the multiblade coordinates ``[zeta_<k>.., x_a<k>.., x, y]``
    (rad, m), columns the modes (the displacement part of unit state vectors ``[z, dz/dpsi]``);
    ``NaN`` where an absorber diverges statically.
    """
    flat, omega, ok, shape = _batch(model, rotor_speed)
    n = 4 * model.n_blades + 4
    s = np.full((omega.size, n), np.nan, dtype=complex)
    v = np.full((omega.size, n // 2, n), np.nan, dtype=complex)
    if ok.any():
        s[ok], full = np.linalg.eig(multiblade_state_matrix(flat.subset(ok), omega[ok]))
        s[ok] *= omega[ok, None]
        v[ok] = full[..., : n // 2, :]
    order = _by_real_part(s)
    s, v = np.take_along_axis(s, order, axis=-1), np.take_along_axis(v, order[:, None, :], axis=-1)
    return s.reshape(shape + (n,)), v.reshape(shape + (n // 2, n))


def fixed_frame_transform(psi, n_blades: int):
    """``F(psi)``: rotating state ``[q, dq/dpsi]`` to multiblade state ``[z, dz/dpsi]``, ``(..., 4 N_b + 4)^2``.

    ``q = T z`` with the multiblade transformation of the lag angles and of the absorber slides
    (:func:`rotorabs.mbc.transform`) and the identity on ``x, y``; ``F = [[T^-1, 0], [-T^-1 T' T^-1,
    T^-1]]`` (:func:`rotorabs.mbc.state_transform`).
    """
    return mbc.state_transform(psi, n_blades, 2, 2)


def floquet_exponents(model: AbsorberRotor, rotor_speed, step_rate: float = 0.05, min_steps: int = 64):
    """Fixed-frame Floquet exponents (1/s) of the periodic rotating-frame system, batched.

    As :func:`rotorabs.models.articulated_rotor.floquet_exponents`: RK4 over one revolution with the
    power of two ``>= max(min_steps, 2 pi |lambda| / step_rate)`` steps (``|lambda|`` the spectral
    radius of ``A(0)``, 1/rev), batch points with the same count integrated together, exponents
    mapped to the fixed frame by the dominant multiblade harmonic (:func:`fixed_frame_transform`).
    Batch points where an absorber diverges statically are ``NaN``.

    Returns
    -------
    (exponents, dominance, n_steps): complex ``(..., 4 N_b + 4)`` (1/s) sorted by decreasing real
    part; the share of each mode's multiblade energy in its dominant harmonic; steps per revolution
    (0 where diverged).
    """
    flat, omega, ok, shape = _batch(model, rotor_speed)
    n = 4 * model.n_blades + 4
    exponents = np.full((omega.size, n), np.nan, dtype=complex)
    dominance = np.full((omega.size, n), np.nan)
    steps = np.zeros(omega.size, dtype=int)
    ok = np.flatnonzero(ok)
    radius = np.abs(np.linalg.eigvals(state_matrix(flat.subset(ok), omega[ok]))).max(axis=-1)
    steps[ok] = ar._power_of_two(np.maximum(min_steps, 2 * np.pi * radius / step_rate))
    for count in np.unique(steps[ok]):
        index = ok[steps[ok] == count]
        part, speed = flat.subset(index).expanded(), omega[index, None]
        n_samples = int(min(count, ar._power_of_two(4 * radius[steps[ok] == count].max() + 16)))
        chunk = int(np.clip(8192 // index.size, 16, 1024))
        phi = floquet.fundamental_matrix(lambda psi, part=part, speed=speed: _state_rows(part, speed, psi),
                                         2 * np.pi, int(count), n_samples, vectorised=True, chunk=chunk,
                                         second_order=True)
        s, _, share = floquet.fixed_frame_exponents(phi, 2 * np.pi,
                                                    lambda psi: fixed_frame_transform(psi, model.n_blades))
        exponents[index], dominance[index] = s * omega[index, None], share
    order = _by_real_part(exponents)
    exponents, dominance = (np.take_along_axis(v, order, axis=-1) for v in (exponents, dominance))
    return exponents.reshape(shape + (n,)), dominance.reshape(shape + (n,)), steps.reshape(shape)


def hill_exponents(model: AbsorberRotor, rotor_speed, n_harmonics: int = 4):
    """Fixed-frame exponents (1/s) by Hill's method on the multiblade system, batched.

    As :func:`rotorabs.models.articulated_rotor.hill_exponents`; returns ``(exponents,
    central_share)``, the exponents sorted by decreasing real part. The rotor speeds must keep every
    absorber statically stable.
    """
    omega = ar._positive(rotor_speed)
    part = model.expanded()
    s, share = hill.hill_exponents(lambda psi: multiblade_state_matrix(part, omega[..., None], psi),
                                   2 * np.pi, n_harmonics, vectorised=True)
    return s * omega[..., None], share
