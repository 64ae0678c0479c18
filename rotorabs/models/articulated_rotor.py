"""Articulated lag-only rotor of dissimilar blades on a translating hub (Hammond 1974): batched stability.

The equations are those of :mod:`rotorabs.derivations.articulated_rotor` (evaluated by the
generated :mod:`rotorabs.models.generated.articulated_rotor`): ``N_b`` rigid blades, each
with its own mass ``m_b``, first and second mass moments ``S_b``, ``I_b`` about its lag
hinge at offset ``e``, lag spring ``k_zeta`` and damper ``c_zeta``; a hub translating in
``x, y`` with its own mass, spring and damper in each direction. Dimensional SI units
throughout (kg, m, s, rad); rotor speed ``Omega`` in rad/s.

Coordinates and time
--------------------
Rotating-frame (individual blade) coordinates ``q = [zeta_0 ... zeta_{N_b - 1}, x, y]``
(lag angles in rad, hub displacements in m), blade ``i`` at azimuth ``psi + 2 pi i /
N_b``. The dimensional ``M q.. + C q. + K q = 0`` (:func:`second_order`, ``. = d/dt``)
is periodic in ``psi = Omega t`` with period ``2 pi``. The stability analyses use the
azimuth as time: ``d/dt = Omega d/dpsi``, state ``[q, dq/dpsi]``, ``x' = A(psi) x``
(:func:`state_matrix`, ``A`` in 1/rev); exponents in 1/rev times ``Omega`` are in 1/s.
With the period ``2 pi`` for every rotor speed, a whole speed grid is one stacked
Runge-Kutta integration.

Multiblade coordinates ``[zeta_0, zeta_1c, zeta_1s, ..., (zeta_d), x, y]``
(:mod:`rotorabs.mbc`, :func:`multiblade`) make the system of identical blades
constant; with dissimilar blades it stays periodic (period ``2 pi``). The stability
results are the *fixed-frame* exponents: Floquet exponents shifted by the harmonic that
dominates each mode in multiblade coordinates (:func:`rotorabs.floquet.fixed_frame_exponents`,
:func:`floquet_exponents`), or the central-harmonic Hill eigenvalues of the multiblade
system (:func:`hill_exponents`); for identical blades both equal the eigenvalues of the
constant multiblade system (:func:`multiblade_eigenvalues`).

Hub mass
--------
``hub_mass_includes_blades=False`` (the default): ``hub_mass_x, hub_mass_y`` are the hub's
own masses and the blades' masses add to them (total translating mass ``m_x + sum m_b``).
``True``: the given masses already contain the blades, whose mass is subtracted from the
hub's own.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rotorabs import floquet, hill, linear, mbc
from rotorabs.models.generated import articulated_rotor as generated

BLADE_FIELDS = ("blade_mass", "blade_first_moment", "blade_inertia", "hinge_offset", "lag_stiffness",
                "lag_damping")
"""Per-blade parameters of :class:`ArticulatedRotor`, in the order of the generated blade function."""

HUB_FIELDS = ("hub_mass_x", "hub_mass_y", "hub_stiffness_x", "hub_stiffness_y", "hub_damping_x",
              "hub_damping_y")
"""Hub parameters of :class:`ArticulatedRotor`, in the order of the generated hub function."""


@dataclass(frozen=True)
class ArticulatedRotor:
    """Rotor and hub parameters (SI), arrays that broadcast to a batch ``(...)``.

    Blade parameters broadcast to ``(..., n_blades)`` (a scalar: the same for every blade):
    ``blade_mass`` (kg), ``blade_first_moment`` ``S_b`` (kg m), ``blade_inertia`` ``I_b``
    (kg m^2), all about the lag hinge; ``hinge_offset`` (m); ``lag_stiffness`` (N m/rad);
    ``lag_damping`` (N m s/rad). Hub parameters broadcast to ``(...)``: masses (kg),
    stiffnesses (N/m), dampers (N s/m) in ``x`` and ``y``. ``hub_mass_includes_blades``: see
    the module docstring.
    """

    n_blades: int
    blade_mass: object
    blade_first_moment: object
    blade_inertia: object
    hinge_offset: object
    lag_stiffness: object
    lag_damping: object
    hub_mass_x: object
    hub_mass_y: object
    hub_stiffness_x: object
    hub_stiffness_y: object
    hub_damping_x: object
    hub_damping_y: object
    hub_mass_includes_blades: bool = False

    def blade(self, name):
        """Blade parameter ``name`` as a float array ``(..., n_blades)``."""
        value = np.asarray(getattr(self, name), dtype=float)
        return np.broadcast_to(value, value.shape[:-1] + (self.n_blades,)) if value.ndim else \
            np.full(self.n_blades, float(value))

    def hub(self, name):
        """Hub parameter ``name`` as a float array ``(...)``."""
        return np.asarray(getattr(self, name), dtype=float)

    @property
    def batch_shape(self):
        """Broadcast batch shape of all parameters (without the blade axis)."""
        return np.broadcast_shapes(*(self.blade(n).shape[:-1] for n in BLADE_FIELDS),
                                   *(self.hub(n).shape for n in HUB_FIELDS))

    def expanded(self, count: int = 1):
        """The same rotor with ``count`` new trailing batch axes (for grids of azimuths)."""
        extra = (None,) * count
        blades = {n: self.blade(n)[(..., *extra, slice(None))] for n in BLADE_FIELDS}
        hubs = {n: self.hub(n)[(..., *extra)] for n in HUB_FIELDS}
        return ArticulatedRotor(self.n_blades, **blades, **hubs,
                                hub_mass_includes_blades=self.hub_mass_includes_blades)

    def flattened(self, shape):
        """The rotor broadcast to the batch ``shape`` and flattened to one batch axis."""
        size = int(np.prod(shape, dtype=int))
        blades = {n: np.broadcast_to(self.blade(n), tuple(shape) + (self.n_blades,)).reshape(size, -1)
                  for n in BLADE_FIELDS}
        hubs = {n: np.broadcast_to(self.hub(n), shape).reshape(size) for n in HUB_FIELDS}
        return ArticulatedRotor(self.n_blades, **blades, **hubs,
                                hub_mass_includes_blades=self.hub_mass_includes_blades)

    def subset(self, index):
        """Batch points ``index`` of a :meth:`flattened` rotor."""
        return ArticulatedRotor(self.n_blades, **{n: self.blade(n)[index] for n in BLADE_FIELDS},
                                **{n: self.hub(n)[index] for n in HUB_FIELDS},
                                hub_mass_includes_blades=self.hub_mass_includes_blades)


def second_order(rotor: ArticulatedRotor, rotor_speed, psi=0.0):
    """Dimensional rotating-frame ``M, C, K`` (SI, ``d/dt``) at azimuth ``psi`` of blade 0.

    Shapes ``(..., N_b + 2, N_b + 2)`` in ``[zeta_0 ... zeta_{N_b-1}, x, y]``; the batch is
    the broadcast of the rotor's, ``rotor_speed`` (rad/s) and ``psi`` (rad).
    """
    nb = rotor.n_blades
    omega = np.asarray(rotor_speed, dtype=float)
    azimuth = np.asarray(psi, dtype=float)[..., None] + 2 * np.pi * np.arange(nb) / nb
    blades = generated.evaluate_blade(*(rotor.blade(n) for n in BLADE_FIELDS), omega[..., None], azimuth)
    hub_args = [rotor.hub(n) for n in HUB_FIELDS]
    if rotor.hub_mass_includes_blades:
        total = rotor.blade("blade_mass").sum(axis=-1)
        hub_args[0], hub_args[1] = hub_args[0] - total, hub_args[1] - total
    hub = generated.evaluate_hub(*hub_args)
    shape = np.broadcast_shapes(blades["M"].shape[:-3], hub["M"].shape[:-2])
    out = []
    blade_index = np.arange(nb)
    for key in ("M", "C", "K"):
        b = np.broadcast_to(blades[key], shape + (nb, 3, 3))
        mat = np.zeros(shape + (nb + 2, nb + 2))
        mat[..., blade_index, blade_index] = b[..., 0, 0]
        mat[..., :nb, nb:] = b[..., 0, 1:]
        mat[..., nb:, :nb] = np.swapaxes(b[..., 1:, 0], -1, -2)
        mat[..., nb:, nb:] = hub[key]
        for i in blade_index:  # the blades' loads on the hub add up (a loop over N_b, not the batch)
            mat[..., nb:, nb:] += b[..., i, 1:, 1:]
        out.append(mat)
    return tuple(out)


def _positive(rotor_speed):
    """``rotor_speed`` as floats; azimuth time needs ``Omega > 0``."""
    omega = np.asarray(rotor_speed, dtype=float)
    if np.any(~(omega > 0)):
        raise ValueError("the stability analyses use psi = Omega t as time and need rotor speeds > 0 (rad/s)")
    return omega


def _azimuth_time(M, C, K, omega):
    """``M, C, K`` for ``d/dpsi`` (``psi = Omega t``): ``Omega^2 M, Omega C, K``."""
    omega = np.asarray(omega, dtype=float)[..., None, None]
    return omega**2 * M, omega * C, K


def _solve_mass(M, rhs, n_blades):
    """``M^-1 rhs`` for the rotating-frame mass matrix, by its arrow structure (no LAPACK call).

    The blades couple inertially only through the hub: ``M = [[D, B], [B^T, H]]`` with ``D``
    diagonal (the lag inertias), ``B`` (``N_b x 2``) and ``H`` (``2 x 2``). With ``G = D^-1 B``
    and the Schur complement ``S = H - B^T G``: ``X_h = S^-1 (R_h - G^T R_b)``, ``X_b = D^-1
    R_b - G X_h``.
    """
    nb = n_blades
    d = np.diagonal(M[..., :nb, :nb], axis1=-2, axis2=-1)
    G = M[..., :nb, nb:] / d[..., None]
    S = M[..., nb:, nb:] - np.swapaxes(M[..., :nb, nb:], -1, -2) @ G
    det = S[..., 0, 0] * S[..., 1, 1] - S[..., 0, 1] * S[..., 1, 0]
    S_inv = np.stack([np.stack([S[..., 1, 1], -S[..., 0, 1]], -1),
                      np.stack([-S[..., 1, 0], S[..., 0, 0]], -1)], -2) / det[..., None, None]
    x_h = S_inv @ (rhs[..., nb:, :] - np.swapaxes(G, -1, -2) @ rhs[..., :nb, :])
    return np.concatenate([rhs[..., :nb, :] / d[..., None] - G @ x_h, x_h], axis=-2)


def state_matrix(rotor: ArticulatedRotor, rotor_speed, psi=0.0):
    """Rotating-frame ``A(psi)`` (1/rev) of the state ``[q, dq/dpsi]``, shape ``(..., 2 N_b + 4, 2 N_b + 4)``.

    ``A = [[0, I], [-M^-1 K, -M^-1 C]]`` with the matrices for ``d/dpsi``.
    """
    M, C, K = _azimuth_time(*second_order(rotor, rotor_speed, psi), rotor_speed)
    n = M.shape[-1]
    A = np.zeros(M.shape[:-2] + (2 * n, 2 * n))
    A[..., :n, n:] = np.eye(n)
    A[..., n:, :] = -_solve_mass(M, np.concatenate([K, C], axis=-1), rotor.n_blades)
    return A


def fixed_frame_transform(psi, n_blades: int):
    """``F(psi)`` taking the rotating state ``[q, dq/dpsi]`` to the multiblade state ``[z, dz/dpsi]``.

    ``q = T z`` with ``T`` the multiblade transformation of the lag angles
    (:func:`rotorabs.mbc.transform`) and the identity on ``x, y``; ``dq/dpsi = T dz/dpsi +
    T' z``, so ``F = [[T^-1, 0], [-T^-1 T' T^-1, T^-1]]``. Shape ``psi.shape + (2 N_b + 4,) * 2``.
    """
    return mbc.state_transform(psi, n_blades, 1, 2)


def multiblade(rotor: ArticulatedRotor, rotor_speed, psi=0.0):
    """Multiblade ``M, C, K`` for ``d/dpsi`` (coefficients in SI times ``Omega^k``) at azimuth ``psi``.

    Coordinates ``[zeta_<name> for name in mbc.fixed_names(N_b)] + [x, y]``. Independent of
    ``psi`` for identical blades; periodic (period ``2 pi``) otherwise.
    """
    M, C, K = _azimuth_time(*second_order(rotor, rotor_speed, psi), rotor_speed)
    return mbc.to_fixed_frame(M, C, K, psi, rotor.n_blades, 1)


def multiblade_state_matrix(rotor: ArticulatedRotor, rotor_speed, psi=0.0):
    """State matrix (1/rev) of the multiblade system at ``psi``, state ``[z, dz/dpsi]``."""
    return linear.state_matrix(*multiblade(rotor, rotor_speed, psi))


def multiblade_eigenvalues(rotor: ArticulatedRotor, rotor_speed):
    """Eigenvalues (1/s) of the constant multiblade system of identical blades, ``(..., 2 N_b + 4)``.

    Sorted by decreasing real part. Only meaningful when all blades are alike (the
    multiblade matrices are then independent of the azimuth; the caller's responsibility).
    """
    omega = _positive(rotor_speed)
    s = np.linalg.eigvals(multiblade_state_matrix(rotor, omega)) * omega[..., None]
    return np.take_along_axis(s, np.argsort(-s.real, axis=-1, kind="stable"), axis=-1)


class _SpeedSweep:
    """``A(psi)`` of a flattened batch of rotors, each at its own speed, from few distinct rotors.

    A rotor in a steadily turning frame has ``M`` independent of ``Omega``, ``C = C_0 + Omega
    C_1`` and ``K = K_0 + Omega^2 K_2`` (gyroscopic and centrifugal terms); in azimuth time
    ``A = [[0, I], [-M^-1 (K_0 / Omega^2 + K_2), -M^-1 (C_0 / Omega + C_1)]]``. The four
    products with ``M^-1`` are formed once per distinct rotor (a speed sweep has one per case)
    and combined per batch point, so the cost per azimuth hardly grows with the number of speeds.
    """

    def __init__(self, rotor: ArticulatedRotor, rotor_speed):
        rows = np.column_stack([rotor.blade(n) for n in BLADE_FIELDS] + [rotor.hub(n) for n in HUB_FIELDS])
        _, first, which = np.unique(rows, axis=0, return_index=True, return_inverse=True)
        self.rotors, self.which = rotor.subset(first).expanded(), which.reshape(-1)
        self.inverse_speed = (1 / np.asarray(rotor_speed, dtype=float))[:, None, None, None]

    def lower_rows(self, psi):
        """Lower rows ``-M^-1 [K, C]`` of ``A`` at the azimuths ``psi`` (1-D, ``m``), ``(P, m, n, 2 n)``."""
        M, C0, K0 = second_order(self.rotors, 0.0, psi)
        _, C1, K1 = second_order(self.rotors, 1.0, psi)
        n = M.shape[-1]
        X = _solve_mass(M, np.concatenate([K0, K1 - K0, C0, C1 - C0], axis=-1), self.rotors.n_blades)[self.which]
        k0, k2, c0, c1 = (X[..., i * n:(i + 1) * n] for i in range(4))
        u = self.inverse_speed
        return -np.concatenate([k0 * u**2 + k2, c0 * u + c1], axis=-1)

    def __call__(self, psi):
        rows = self.lower_rows(psi)
        n = rows.shape[-2]
        A = np.zeros(rows.shape[:-2] + (2 * n, 2 * n))
        A[..., :n, n:] = np.eye(n)
        A[..., n:, :] = rows
        return A


def _spectral_radius(rotor: ArticulatedRotor, rotor_speed):
    """Largest ``|eigenvalue|`` (1/rev) of ``A`` at ``psi = 0``: the fastest rate RK4 must resolve."""
    return np.abs(np.linalg.eigvals(state_matrix(rotor, rotor_speed))).max(axis=-1)


def _power_of_two(x):
    return (2 ** np.ceil(np.log2(x))).astype(int)


def floquet_exponents(rotor: ArticulatedRotor, rotor_speed, step_rate: float = 0.05, min_steps: int = 64):
    """Fixed-frame Floquet exponents (1/s) of the periodic rotating-frame system, batched.

    The monodromy over one revolution (``2 pi`` in ``psi``) is integrated by RK4 with, at
    each batch point, the power of two ``>= max(min_steps, 2 pi |lambda| / step_rate)``
    steps, ``|lambda|`` the spectral radius (1/rev) of ``A(0)``, i.e. ``h |lambda| <=
    step_rate``; the RK4 error of an exponent is then about ``|lambda| step_rate^4 / 120``
    (1/rev), ``5e-8 |lambda|`` for the default. The count grows at low rotor speed, where
    the hub oscillates many times per revolution. Batch points with the same count are
    integrated together (one stacked integration per power of two, not per point). The
    exponents are mapped to the fixed frame by the dominant multiblade harmonic of each
    mode (:func:`rotorabs.floquet.fixed_frame_exponents` with ``F`` =
    :func:`fixed_frame_transform`), sampled at the power of two ``>= 4 |lambda| + 16``
    azimuths per revolution.

    Returns
    -------
    (exponents, dominance, n_steps): complex ``(..., 2 N_b + 4)`` in 1/s sorted by decreasing
    real part; the share of each mode's multiblade energy in its dominant harmonic; the
    step count used at each batch point.
    """
    omega = _positive(rotor_speed)
    shape = np.broadcast_shapes(rotor.batch_shape, omega.shape)
    flat = rotor.flattened(shape)
    omega = np.broadcast_to(omega, shape).reshape(-1)
    radius = _spectral_radius(flat, omega)
    steps = _power_of_two(np.maximum(min_steps, 2 * np.pi * radius / step_rate))
    n = 2 * rotor.n_blades + 4
    exponents = np.zeros((omega.size, n), dtype=complex)
    dominance = np.zeros((omega.size, n))
    for count in np.unique(steps):
        index = np.flatnonzero(steps == count)
        n_samples = int(min(count, _power_of_two(4 * radius[index].max() + 16)))
        chunk = int(np.clip(8192 // index.size, 16, 1024))  # ~8192 azimuth-points per block of steps
        phi = floquet.fundamental_matrix(_SpeedSweep(flat.subset(index), omega[index]).lower_rows, 2 * np.pi,
                                         int(count), n_samples, vectorised=True, chunk=chunk, second_order=True)
        s, _, share = floquet.fixed_frame_exponents(
            phi, 2 * np.pi, lambda psi: fixed_frame_transform(psi, rotor.n_blades))
        exponents[index], dominance[index] = s * omega[index, None], share
    order = np.argsort(-exponents.real, axis=-1, kind="stable")
    exponents, dominance = (np.take_along_axis(v, order, axis=-1) for v in (exponents, dominance))
    return exponents.reshape(shape + (n,)), dominance.reshape(shape + (n,)), steps.reshape(shape)


def hill_exponents(rotor: ArticulatedRotor, rotor_speed, n_harmonics: int = 4):
    """Fixed-frame exponents (1/s) by Hill's method on the multiblade system, batched.

    The multiblade state matrix (periodic for dissimilar blades) is sampled over one
    revolution, its Fourier coefficients taken by FFT, and the ``2 N_b + 4`` central-harmonic
    eigenvalues of the Hill matrix truncated at ``n_harmonics`` kept
    (:func:`rotorabs.hill.hill_exponents`). Returns ``(exponents, central_share)``, the
    exponents sorted by decreasing real part.
    """
    omega = _positive(rotor_speed)
    part = rotor.expanded()
    s, share = hill.hill_exponents(lambda psi: multiblade_state_matrix(part, omega[..., None], psi),
                                   2 * np.pi, n_harmonics, vectorised=True)
    return s * omega[..., None], share
