"""The Chapter-2 model: derivation, limiting cases and an independent time-domain check."""

import numpy as np
import pytest
import sympy as sp
from scipy.integrate import solve_ivp

from rotorabs import linear
from rotorabs.derivations.rigid_blade_radial import PARAMETERS, derive
from rotorabs.models import rigid_blade_radial as model

a, zeta_a, alpha_m, alpha_f, nu, zeta_L = PARAMETERS


def test_derivation_gives_thesis_eq_2_16():
    d = derive()
    expected_M = sp.Matrix([[1 + 3 * alpha_m * a**2, 0], [0, 1]])
    expected_C = sp.Matrix([[2 * zeta_L * nu, -6 * alpha_m * a], [2 * a, 2 * zeta_a * alpha_f * nu]])
    expected_K = sp.Matrix([[nu**2, 0], [0, (alpha_f * nu) ** 2]])
    for got, want in ((d["M"], expected_M), (d["C"], expected_C), (d["K"], expected_K)):
        assert sp.simplify(got - want) == sp.zeros(2, 2)
    assert sp.simplify(d["f"] - sp.Matrix([0, a])) == sp.zeros(2, 1)  # static centrifugal load


def test_matrices_broadcast_like_numpy():
    M, C, K = model.matrices(np.array([0.3, 0.7])[:, None], 0.3, np.array([0.01, 0.05]), 1.0, 0.7)
    assert M.shape == C.shape == K.shape == (2, 2, 2, 2)
    np.testing.assert_allclose(M[1, 1, 0, 0], 1 + 3 * 0.05 * 0.49)
    np.testing.assert_allclose(C[1, 0, 0, 1], -6 * 0.01 * 0.7)
    np.testing.assert_allclose(C[1, 0, 1, 0], 2 * 0.7)


def test_no_absorber_mass_leaves_the_lag_mode_untouched():
    M, C, K = model.matrices(0.7, 0.3, 0.0, np.linspace(0.5, 1.5, 11), 0.7, 0.02)
    w = model.energy_weights(0.7, 0.3, 1e-12, np.linspace(0.5, 1.5, 11), 0.7, 0.02)
    res = linear.label_modes(linear.modal_analysis(M, C, K), w, [[0], [1]])
    np.testing.assert_allclose(res.frequency[:, 0], 0.7, rtol=1e-9)
    np.testing.assert_allclose(res.damping_ratio[:, 0], 0.02, rtol=1e-9)


def test_undamped_coupled_system_is_conservative():
    """Coriolis coupling is gyroscopic: with no damper, every eigenvalue is on the imaginary axis."""
    M, C, K = model.matrices(0.7, 0.0, 0.05, np.linspace(0.5, 1.5, 21), 0.7, 0.0)
    res = linear.modal_analysis(M, C, K)
    assert np.max(np.abs(res.eigenvalues.real)) < 1e-9
    # rows scaled to energy units (absorber row by 3 alpha_m = m_a R^2 / I_b): the Coriolis
    # coupling becomes skew-symmetric (gyroscopic, does no work) and the mass matrix is the energy weight
    S = np.diag([1.0, 3 * 0.05])
    SC = S @ C[10]
    np.testing.assert_allclose(SC, -SC.T, atol=1e-15)
    np.testing.assert_allclose(np.diag(S @ M[10]), model.energy_weights(0.7, 0.0, 0.05, 1.0, 0.7))


def test_static_offset_with_the_tuned_spring():
    # BO-105-type rotor, a = 0.3: x = a / (alpha_f nu)^2 -> about 9.9 ft on R = 16.2 ft at nu ~ 0.7
    x = model.static_offset(0.3, 1.0, 0.7)
    assert x * 16.2 == pytest.approx(0.3 / 0.49 * 16.2)
    assert 9.5 < x * 16.2 < 10.5


def test_free_decay_in_time_matches_the_eigenvalue():
    """Independent formulation: integrate the free response and fit the lag-mode decay."""
    params = (0.5, 0.3, 0.01, 0.8, 0.7, 0.0)
    M, C, K = model.matrices(*params)
    res = linear.label_modes(linear.modal_analysis(M, C, K), model.energy_weights(*params), [[0], [1]])
    A = linear.state_matrix(M, C, K)
    # start on the lag mode's real part only: the solution is a decaying oscillation of that mode
    phi = res.eigenvectors[:, 0]
    y0 = np.concatenate([phi, res.eigenvalues[0] * phi]).real
    sol = solve_ivp(lambda t, y: A @ y, (0, 60), y0, rtol=1e-10, atol=1e-12, dense_output=True)
    t = np.linspace(0, 60, 6001)
    energy = np.linalg.norm(sol.sol(t), axis=0)
    # envelope decays as exp(Re(s) t): fit log of the local maxima
    peaks = np.flatnonzero((energy[1:-1] > energy[:-2]) & (energy[1:-1] > energy[2:])) + 1
    slope = np.polyfit(t[peaks], np.log(energy[peaks]), 1)[0]
    assert slope == pytest.approx(res.eigenvalues[0].real, rel=0.02)


def test_frequency_response_matches_time_integration_at_1rev():
    """Steady 1/rev response by time integration against the harmonic solution."""
    params = (0.7, 0.3, 0.03, 1.0, 0.7, 0.0)
    M, C, K = model.matrices(*params)
    q = linear.frequency_response(M, C, K, [1.0], [1.0, 0.0])[0]
    A = linear.state_matrix(M, C, K)
    Minv = np.linalg.inv(M)

    def rhs(t, y):
        f = Minv @ np.array([np.cos(t), 0.0])
        return A @ y + np.concatenate([np.zeros(2), f])

    T = 2 * np.pi
    sol = solve_ivp(rhs, (0, 40 * T), np.zeros(4), rtol=1e-9, atol=1e-11, dense_output=True)
    t = np.linspace(39 * T, 40 * T, 400, endpoint=False)
    y = sol.sol(t)[:2]
    amplitude = np.sqrt(2 * np.mean(y**2, axis=1))
    np.testing.assert_allclose(amplitude, np.abs(q), rtol=5e-3)
