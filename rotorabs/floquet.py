"""Floquet analysis of periodic linear systems ``x' = A(psi) x``, batched.

The fundamental matrix ``Phi`` (``Phi(0) = I``) is integrated over one period ``P``
with the classical fixed-step fourth-order Runge-Kutta scheme, vectorised over the
batch and the columns of ``Phi``; the monodromy matrix is ``Phi(P)``. Its
eigenvalues are the characteristic multipliers ``mu``; the Floquet exponents are
``s = log(mu) / P``, whose imaginary parts are defined modulo ``2 pi / P`` (for a
rotor with ``P = 2 pi`` in ``psi = Omega t``: modulo integer multiples of 1/rev).
Time and exponents are in the units of ``psi`` (for rotors: rad and 1/rev).

RK4 advances ``Phi`` itself, ``Phi_{k+1} = Phi_k + h/6 (k1 + 2 k2 + 2 k3 + k4)`` with
``k1 = A(psi_k) Phi_k`` etc., from ``A`` at ``psi_k``, ``psi_k + h/2`` and ``psi_k + h``;
``A`` is evaluated on a block of these nodes at once (``vectorised=True``). For the
first-order form of a second-order system, ``A = [[0, I], [A_21, A_22]]`` (state ``[q, q']``),
only the lower rows need to be given and multiplied (``second_order=True``, half the cost of a
product). The RK4 error of ``Phi`` falls as ``h^4``; :func:`richardson` combines two step
sizes into an ``O(h^5)`` result with an error estimate (step doubling), and
:func:`fundamental_pair` integrates both step sizes from one evaluation of ``A`` (the nodes
of ``n`` steps are every second node of ``2 n`` steps).

Fixed-frame exponents (:func:`fixed_frame_exponents`): a Floquet solution is
``x(psi) = e^{s psi} p(psi)`` with ``p`` of period ``P``; written in fixed-frame
coordinates ``z = F(psi) x`` (for a rotor: the multiblade transformation of the state)
its periodic part ``F p = sum_k Q_k e^{i k w psi}`` (``w = 2 pi / P``) is dominated by
one harmonic ``k``; the exponent of that harmonic, ``s + i k w``, is the fixed-frame
exponent (the frequency one sees in the fixed frame). For a rotor of identical blades
the multiblade system is constant, ``F p`` is constant, and this gives exactly the
multiblade eigenvalues.
"""

from __future__ import annotations

import numpy as np

__all__ = ["monodromy", "floquet_exponents", "fundamental_matrix", "fundamental_pair", "richardson",
           "fixed_frame_exponents"]


def _rk4_step(phi, a0, a1, a2, h, second_order):
    """One classical RK4 step of ``Phi' = A Phi`` from ``A`` at the start, middle and end of the step.

    ``second_order``: the ``a`` are the lower rows ``[A_21, A_22]`` of ``A = [[0, I], [A_21, A_22]]``;
    the upper rows of each stage derivative are the lower rows of its stage value (``q' = v``), so
    only the lower rows are multiplied.
    """
    if not second_order:
        k1 = a0 @ phi
        k2 = a1 @ (phi + h / 2 * k1)
        k3 = a1 @ (phi + h / 2 * k2)
        k4 = a2 @ (phi + h * k3)
        return phi + h / 6 * (k1 + 2 * (k2 + k3) + k4)
    half = a0.shape[-2]
    q, v = phi[..., :half, :], phi[..., half:, :]
    f1 = a0 @ phi
    v2 = v + h / 2 * f1
    f2 = a1 @ np.concatenate([q + h / 2 * v, v2], axis=-2)
    v3 = v + h / 2 * f2
    f3 = a1 @ np.concatenate([q + h / 2 * v2, v3], axis=-2)
    v4 = v + h * f3
    f4 = a2 @ np.concatenate([q + h * v3, v4], axis=-2)
    return np.concatenate([q + h / 6 * (v + 2 * (v2 + v3) + v4), v + h / 6 * (f1 + 2 * (f2 + f3) + f4)], axis=-2)


def _integrate(A, period, n_steps, n_samples, vectorised, chunk, second_order, levels):
    """RK4 fundamental matrices with ``n_steps * 2^l`` steps for ``l < levels``, from one evaluation of ``A``.

    The nodes of the finest integration (half steps) contain those of the coarser ones, so ``A``
    is evaluated once per node for all levels. Returns a list of arrays ``(..., n_samples + 1, n, n)``.
    """
    if n_steps % n_samples:
        raise ValueError(f"n_steps = {n_steps} is not a multiple of n_samples = {n_samples}")
    spacing = period / (n_steps * 2**levels)  # node spacing: half the finest step

    def nodes(psi):
        if vectorised:
            return A(psi)
        return np.stack([np.asarray(A(p), dtype=float) for p in psi], axis=-3)

    phis, samples = [None] * levels, [[] for _ in range(levels)]
    for start in range(0, n_steps, chunk):
        count = min(chunk, n_steps - start)
        first = start * 2**levels
        a = nodes(spacing * (first + np.arange(count * 2**levels + 1)))
        if phis[0] is None:
            eye = np.broadcast_to(np.eye(a.shape[-1]), a.shape[:-3] + (a.shape[-1],) * 2).copy()
            phis = [eye] * levels
            for level in samples:
                level.append(eye)
        for level in range(levels):
            node = 2 ** (levels - 1 - level)  # node stride of this level's half step
            h, stride = 2 * node * spacing, (n_steps * 2**level) // n_samples
            for j in range(count * 2**level):
                phis[level] = _rk4_step(phis[level], a[..., 2 * j * node, :, :], a[..., (2 * j + 1) * node, :, :],
                                        a[..., (2 * j + 2) * node, :, :], h, second_order)
                if (start * 2**level + j + 1) % stride == 0:
                    samples[level].append(phis[level])
    return [np.stack(level, axis=-3) for level in samples]


def fundamental_matrix(A, period: float, n_steps: int = 1024, n_samples: int = 1, *,
                       vectorised: bool = False, chunk: int = 32, second_order: bool = False):
    """Fundamental matrix of ``x' = A(psi) x`` at ``n_samples + 1`` equally spaced azimuths.

    Parameters
    ----------
    A : callable
        ``A(psi) -> array (..., n, n)`` for a scalar ``psi``; with ``vectorised=True``,
        ``A(psi)`` for a 1-D array of ``m`` azimuths returns ``(..., m, n, n)``.
    period : float
        Period of ``A`` (or any multiple of it).
    n_steps : int
        Number of RK4 steps, a multiple of ``n_samples``.
    n_samples : int
        ``Phi`` is returned at ``psi_j = j period / n_samples``, ``j = 0 ... n_samples``.
    chunk : int
        Steps whose nodes ``A`` is evaluated at together (memory ``~ 2 chunk`` copies of ``A``).
    second_order : bool
        ``A`` has the first-order form of a second-order system, ``[[0, I], [A_21, A_22]]`` (state
        ``[q, q']``), and the callable returns only its lower rows ``[A_21, A_22]``, ``(..., n/2, n)``;
        each product ``A Phi`` then costs half.

    Returns
    -------
    array ``(..., n_samples + 1, n, n)``; the last sample is the monodromy matrix.
    """
    return _integrate(A, period, n_steps, n_samples, vectorised, chunk, second_order, 1)[0]


def fundamental_pair(A, period: float, n_steps: int, n_samples: int = 1, *, vectorised: bool = False,
                     chunk: int = 32, second_order: bool = False):
    """:func:`fundamental_matrix` with ``n_steps`` and ``2 n_steps`` RK4 steps (step doubling), ``A`` evaluated once.

    The nodes of the ``n_steps`` integration are every second node of the ``2 n_steps`` one, so
    the pair costs the ``A`` evaluations of the finer integration alone. Arguments as in
    :func:`fundamental_matrix` (``chunk`` counts coarse steps). Returns ``(coarse, fine)``, each
    ``(..., n_samples + 1, n, n)``, for :func:`richardson`.
    """
    return tuple(_integrate(A, period, n_steps, n_samples, vectorised, chunk, second_order, 2))


def monodromy(A, period: float, n_steps: int = 1024):
    """Monodromy matrix of ``x' = A(psi) x`` over ``[0, period]``.

    Parameters
    ----------
    A : callable
        ``A(psi) -> array (..., n, n)`` for a scalar ``psi``.
    period : float
        Period of ``A`` (or any multiple of it).
    n_steps : int
        Number of RK4 steps; the error in the multipliers falls as ``n_steps^-4``.

    Returns
    -------
    array ``(..., n, n)``.
    """
    return fundamental_matrix(A, period, n_steps)[..., -1, :, :]


def floquet_exponents(A, period: float, n_steps: int = 1024):
    """Characteristic multipliers and Floquet exponents of ``x' = A(psi) x``.

    Returns
    -------
    (multipliers, exponents): complex arrays ``(..., n)``; ``exponents`` use the
    principal logarithm, ``Im(s)`` in ``(-pi/period, pi/period]``.
    """
    mu = np.linalg.eigvals(monodromy(A, period, n_steps))
    return mu, np.log(mu.astype(complex)) / period


def richardson(coarse, fine, order: int = 4):
    """Richardson extrapolation of a result computed with ``n`` (``coarse``) and ``2 n`` steps (``fine``).

    Returns ``(extrapolated, error)``: ``fine + (fine - coarse) / (2^order - 1)`` and the
    elementwise estimate ``|fine - coarse| / (2^order - 1)`` of the error of ``fine``.
    """
    delta = (np.asarray(fine) - np.asarray(coarse)) / (2**order - 1)
    return fine + delta, np.abs(delta)


def fixed_frame_exponents(phi, period: float, to_fixed=None):
    """Floquet exponents shifted to the harmonic that dominates each mode in the fixed frame.

    Parameters
    ----------
    phi : array ``(..., m + 1, n, n)``
        The fundamental matrix at ``psi_j = j period / m`` (:func:`fundamental_matrix`);
        ``m`` must exceed twice the highest harmonic of the modes (no aliasing).
    period : float
        The period over which ``phi[..., -1, :, :]`` is the monodromy matrix.
    to_fixed : callable or None
        ``to_fixed(psi)`` for the 1-D array of the ``m`` azimuths returns the state
        transformation ``F`` (``z = F x``) broadcastable to ``(..., m, n, n)``;
        ``None``: the state is already in the frame of interest.

    Returns
    -------
    (exponents, multipliers, dominance): complex ``(..., n)`` exponents ``s + i k 2 pi /
    period`` (``s`` the principal exponent, ``k`` the dominant harmonic of the mode's
    periodic part in the fixed frame), complex multipliers, and the share ``(0, 1]`` of
    the mode's fixed-frame energy in that harmonic (1 for a constant fixed-frame system).
    """
    phi = np.asarray(phi, dtype=float)
    m = phi.shape[-3] - 1
    mu, vectors = np.linalg.eig(phi[..., -1, :, :])
    s = np.log(mu.astype(complex)) / period
    psi = period * np.arange(m) / m
    samples = phi[..., :m, :, :]
    if to_fixed is not None:
        samples = to_fixed(psi) @ samples  # real: F (Phi V) = (F Phi) V
    # real (m n, n) x (n, n) products, one per batch point and part of the eigenvectors: the samples' rows stacked
    stacked = samples.reshape(samples.shape[:-3] + (m * samples.shape[-2], samples.shape[-1]))
    trajectories = np.empty(stacked.shape, dtype=complex)  # (..., m n, mode)
    trajectories.real, trajectories.imag = stacked @ vectors.real, stacked @ vectors.imag
    trajectories = trajectories.reshape(samples.shape)  # (..., m, n, mode)
    periodic = trajectories * np.exp(-s[..., None, None, :] * psi[:, None, None])
    power = np.sum(np.abs(np.fft.fft(periodic, axis=-3)) ** 2, axis=-2)  # (..., harmonic, mode)
    dominant = np.argmax(power, axis=-2)
    harmonic = np.fft.fftfreq(m, 1.0 / m)[dominant]
    share = np.take_along_axis(power, dominant[..., None, :], axis=-2)[..., 0, :] / power.sum(axis=-2)
    return s + 2j * np.pi * harmonic / period, mu, share
