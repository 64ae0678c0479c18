"""Floquet exponents against systems with known multipliers."""

import numpy as np
from scipy.linalg import expm

from rotorabs import floquet


def test_scalar_periodic_coefficient():
    # x' = (alpha + beta cos psi) x: multiplier exp(2 pi alpha) exactly
    alphas = np.array([-0.2, 0.0, 0.15])

    def A(psi):
        return (alphas + 0.8 * np.cos(psi))[:, None, None]

    mu, s = floquet.floquet_exponents(A, 2 * np.pi, 400)
    np.testing.assert_allclose(mu[:, 0].real, np.exp(2 * np.pi * alphas), rtol=1e-8)
    np.testing.assert_allclose(s[:, 0].real, alphas, atol=1e-9)


def test_constant_system_seen_in_a_rotating_frame():
    # y = R(psi) x with x' = A0 x: A(psi) = R A0 R^T + R' R^T; exponents = eig(A0) mod i
    A0 = np.array([[-0.05, 1.7], [-1.7, -0.05]])

    def R(psi):
        return np.array([[np.cos(psi), -np.sin(psi)], [np.sin(psi), np.cos(psi)]])

    def A(psi):
        Rd = np.array([[-np.sin(psi), -np.cos(psi)], [np.cos(psi), -np.sin(psi)]])
        return R(psi) @ A0 @ R(psi).T + Rd @ R(psi).T

    mu, s = floquet.floquet_exponents(A, 2 * np.pi, 800)
    expected = np.exp(2 * np.pi * np.linalg.eigvals(A0))
    d = np.abs(mu[:, None] - expected[None, :]).min(axis=0)
    assert d.max() < 1e-7
    # the exponents' imaginary parts differ from those of A0 by integers
    frac = np.sort(np.mod(s.imag, 1.0))
    np.testing.assert_allclose(frac, np.sort(np.mod(np.linalg.eigvals(A0).imag, 1.0)), atol=1e-7)


def test_rk4_convergence_order():
    def A(psi):
        return np.array([[0.0, 1.0], [-(1.3 + 0.4 * np.cos(psi)), -0.02]])

    ref = np.linalg.eigvals(floquet.monodromy(A, 2 * np.pi, 4000))
    errs = []
    for n in (100, 200):
        mu = np.linalg.eigvals(floquet.monodromy(A, 2 * np.pi, n))
        errs.append(np.abs(np.sort_complex(mu) - np.sort_complex(ref)).max())
    assert errs[0] / errs[1] > 12  # fourth order: ~16


def _oscillators(psi):
    """Lower rows ``[-K, -C]`` of two coupled damped Mathieu oscillators, ``q'' + C q' + K(psi) q = 0``, (m, 2, 4)."""
    c = np.cos(np.atleast_1d(psi))[:, None, None]
    K = np.array([[1.3, 0.2], [0.2, 2.9]]) + 0.4 * c * np.array([[1.0, 0.3], [0.3, -0.5]])
    C = np.broadcast_to(np.array([[0.05, 0.01], [0.0, 0.08]]), K.shape)
    return -np.concatenate([K, C], axis=-1)


def _full(rows):
    n = rows.shape[-2]
    A = np.zeros(rows.shape[:-2] + (2 * n, 2 * n))
    A[..., :n, n:] = np.eye(n)
    A[..., n:, :] = rows
    return A


def test_second_order_form_of_a_constant_system_is_expm():
    # constant coefficients: the monodromy is expm(A P) exactly; the RK4 error at 512 steps is ~1e-8
    rows = _oscillators(0.0)[0]
    A = _full(rows)
    for second_order, a in ((True, rows), (False, A)):
        phi = floquet.fundamental_matrix(lambda psi, a=a: np.broadcast_to(a, psi.shape + a.shape), 2 * np.pi, 512, 8,
                                         vectorised=True, second_order=second_order)
        for j in range(9):
            np.testing.assert_allclose(phi[j], expm(A * 2 * np.pi * j / 8), atol=5e-8)


def test_second_order_form_equals_the_full_matrix_for_a_mathieu_system():
    full = floquet.fundamental_matrix(lambda psi: _full(_oscillators(psi)), 2 * np.pi, 128, 4, vectorised=True)
    half = floquet.fundamental_matrix(_oscillators, 2 * np.pi, 128, 4, vectorised=True, second_order=True)
    np.testing.assert_allclose(half, full, rtol=0, atol=1e-12)
    # the scalar (non-vectorised) path, as in floquet.monodromy
    np.testing.assert_allclose(floquet.monodromy(lambda psi: _full(_oscillators(psi))[0], 2 * np.pi, 128), full[-1],
                               rtol=0, atol=1e-12)


def test_fundamental_pair_is_step_doubling_with_a_true_error_estimate():
    coarse, fine = floquet.fundamental_pair(_oscillators, 2 * np.pi, 64, 8, vectorised=True, chunk=5,
                                            second_order=True)
    for n, phi in ((64, coarse), (128, fine)):
        alone = floquet.fundamental_matrix(_oscillators, 2 * np.pi, n, 8, vectorised=True, second_order=True)
        np.testing.assert_allclose(phi, alone, rtol=0, atol=1e-12)
    exact = floquet.fundamental_matrix(_oscillators, 2 * np.pi, 4096, 8, vectorised=True, second_order=True)
    better, error = floquet.richardson(coarse, fine)
    assert np.abs(better - exact).max() < 0.1 * np.abs(fine - exact).max()
    assert 0.5 < np.abs(fine - exact).max() / error.max() < 2.0
