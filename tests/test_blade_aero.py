"""Quasi-steady strip aerodynamics and linear inflow of the elastic blade (thesis Appendix B)."""

import numpy as np
import pytest

from rotorabs import rotors
from rotorabs.models.blade import absorber, aero, beam, inflow

PSI = np.linspace(0.0, 2.0 * np.pi, 24, endpoint=False)


def _blade(n_elements=6, twist_deg=0.0, cutout=0.0, airfoil=None):
    airfoil = aero.Airfoil() if airfoil is None else airfoil
    section = beam.Section.uniform(0.008345, 0.023198, twist_rate=np.radians(twist_deg))
    system = absorber.attach(beam.assemble(section, beam.mesh(n_elements)), None)
    params = aero.AeroParameters(airfoil, 6.34, 0.1, 4, cutout)
    return system, aero.strip(system, params, section)


def _nodal(system, fun, dfun, direction="flap"):
    """Constrained dof vector interpolating ``fun`` (with slope ``dfun``) in ``direction``."""
    b = system.beam
    full = np.zeros(b.M_full.shape[-1])
    full[b.dof(direction, 0)] = fun(b.nodes)
    full[b.dof(direction, 1)] = dfun(b.nodes)
    return np.concatenate([full[b.free], np.zeros(system.M.shape[-1] - len(b.free))])


def test_bo105_parameters_from_rotor_file():
    p = aero.AeroParameters.from_rotor(rotors.load("bo105"))
    assert p.airfoil == aero.Airfoil(0.0, 5.73, 0.0095, 0.2)
    # rho c R / m0 from the dimensional data of Table C-2 (rho = 0.002377 slug/ft^3)
    assert p.factor == pytest.approx(0.002377 * 0.08 * 16.2**2 / 0.135, rel=5e-3)


@pytest.mark.parametrize("twist_deg", [0.0, -8.0])
def test_hover_thrust_matches_blade_element_theory(twist_deg):
    """C_T = sigma a / 2 (theta_75 / 3 - lambda / 2) for uniform inflow, linear twist, no drag."""
    _, a = _blade(twist_deg=twist_deg, airfoil=aero.Airfoil(0.0, 5.73, 0.0, 0.0))
    lam, theta = 0.05, np.radians(8.0)
    ct = a.thrust(0.0, 0.0, PSI, aero.Controls(theta), aero.Flight(0.0, inflow.uniform_inflow(lam)))
    assert np.allclose(ct, 0.1 * 5.73 / 2 * (theta / 3 - lam / 2), rtol=1e-12)


def test_hover_thrust_with_profile_drag_and_cutout():
    """Drag tilts with the inflow angle: C_T = sigma/2 [c1 theta (1 - x_c^3)/3 - (c1 + d0) lam (1 - x_c^2)/2]."""
    xc = 0.22
    _, a = _blade(cutout=xc)
    lam, theta = 0.06, np.radians(9.0)
    ct = a.thrust(0.0, 0.0, PSI, aero.Controls(theta), aero.Flight(0.0, inflow.uniform_inflow(lam)))
    want = 0.05 * (5.73 * theta * (1 - xc**3) / 3 - (5.73 + 0.0095) * lam * (1 - xc**2) / 2)
    assert np.allclose(ct, want, rtol=1e-12)


def test_hover_matrices_are_constant():
    _, a = _blade(twist_deg=-8.0, cutout=0.22)
    fl = aero.Flight(0.0, inflow.linear_inflow(0.007, 0.0))
    F0, CA, KA = a.matrices(PSI, aero.Controls(np.radians(9.7)), fl)
    assert np.abs(F0).max() > 0 and np.abs(CA).max() > 0
    for X in (F0, CA, KA):
        assert np.allclose(X, X[:1], rtol=0, atol=1e-13 * np.abs(CA).max())
    # about the undeformed blade in hover the slopes meet no radial flow: no aerodynamic stiffness
    assert np.abs(KA).max() == 0
    fwd = aero.Flight(0.2, inflow.linear_inflow(0.007, 0.2))
    _, CA, KA = a.matrices(PSI, aero.Controls(np.radians(9.7)), fwd)
    for X in (CA, KA):  # periodic in forward flight
        assert np.ptp(X, axis=0).max() > 1e-2 * np.abs(X).max()


def test_hover_flap_damping_is_the_lock_number_damping():
    """q^T C_A q for w = x^2 (exact in the Hermite space) is F/2 (c1 + d0) int x w^2 dx, symmetric."""
    system, a = _blade()
    fl = aero.Flight(0.0, inflow.uniform_inflow(0.04))
    _, CA, _ = a.matrices(PSI[:1], aero.Controls(np.radians(8.0)), fl)
    q = _nodal(system, lambda x: x**2, lambda x: 2 * x)
    p = a.params
    assert q @ CA[0] @ q == pytest.approx(0.5 * p.factor * (p.airfoil.c1 + p.airfoil.d0) / 6, rel=1e-12)
    flap = system.groups()["flap"]
    block = CA[0][np.ix_(flap, flap)]
    assert np.allclose(block, block.T, atol=1e-15)
    assert np.linalg.eigvalsh(block).min() > 0


def test_forcing_is_fore_aft_symmetric_without_lateral_terms():
    """At zero deflection with uniform inflow and no lateral cyclic, the loads at psi and pi - psi agree."""
    _, a = _blade(twist_deg=-8.0, cutout=0.22)
    fl = aero.Flight(0.3, inflow.uniform_inflow(0.03))
    c = aero.Controls(np.radians(9.0), 0.0, np.radians(-6.0))
    F0 = a.loads(0.0, 0.0, PSI, c, fl, jacobian=False)
    F1 = a.loads(0.0, 0.0, np.pi - PSI, c, fl, jacobian=False)
    assert np.allclose(F0, F1, atol=1e-14)
    # the radial-flow terms break it once the blade deflects (w' mu cos psi)
    q = np.full(a.Nv.shape[1], 1e-2)
    G0 = a.loads(q, 0.0, PSI, c, fl, jacobian=False)
    G1 = a.loads(q, 0.0, np.pi - PSI, c, fl, jacobian=False)
    assert np.abs(G0 - G1).max() > 1e-5


def test_linear_split_is_exact_to_second_order_and_jacobians_match():
    _, a = _blade(twist_deg=-8.0, cutout=0.22)
    fl = aero.Flight(0.35, inflow.linear_inflow(0.007, 0.35, np.radians(4.7)))
    c = aero.Controls(*np.radians([9.7, 2.0, -7.9]))
    rng = np.random.default_rng(1)
    n = a.Nv.shape[1]
    q, qd = rng.normal(size=(2, len(PSI), n)) * 1e-2
    F0, CA, KA = a.matrices(PSI, c, fl)

    def remainder(eps):
        Q = a.loads(eps * q, eps * qd, PSI, c, fl, jacobian=False)
        lin = F0 - eps * np.einsum("sij,sj->si", CA, qd) - eps * np.einsum("sij,sj->si", KA, q)
        return np.abs(Q - lin).max()

    assert remainder(1.0) > 0
    assert remainder(0.01) == pytest.approx(remainder(0.02) / 4, rel=2e-2)  # second order
    Q, dq, dqd = a.loads(q, qd, PSI, c, fl)
    e = 1e-7
    for j in (0, 7, n - 1):
        dj = np.eye(n)[j]
        fd = (a.loads(q + e * dj, qd, PSI, c, fl, jacobian=False) - Q) / e
        assert np.allclose(fd, dq[..., j], atol=1e-6 * np.abs(dq).max())
        fd = (a.loads(q, qd + e * dj, PSI, c, fl, jacobian=False) - Q) / e
        assert np.allclose(fd, dqd[..., j], atol=1e-6 * np.abs(dqd).max())


def test_section_loads_reduce_to_eq_b8_at_zero_pitch():
    rng = np.random.default_rng(2)
    U = rng.uniform(0.1, 1.0, size=(5, 3))
    s = np.zeros((5, 6))
    f = aero.Airfoil(0.1, 5.7, 0.01, 0.3)
    L, _ = aero.section_loads(U, s, 0.0, f, 2.0, gradient=False)
    UR, UT, UP = U.T
    assert np.allclose(L[:, 2], f.c0 * UT**2 - (f.c1 + f.d0) * UP * UT)
    assert np.allclose(L[:, 1], -f.d0 * UT**2 - f.c0 * UP * UT + (f.c1 - f.d2) * UP**2)
    assert np.allclose(L[:, 0], -f.d0 * UT * UR)


def test_drees_and_momentum_inflow():
    kx, ky = inflow.drees(0.0, 0.05)
    assert kx == 0 and ky == 0
    lam, lam0 = inflow.momentum_inflow(0.008, 0.0)
    assert lam == pytest.approx(np.sqrt(0.004), rel=1e-12) and lam0 == lam
    mu, a_s = 0.35, np.radians(4.7)
    lam, lam0 = inflow.momentum_inflow(0.007, mu, a_s)
    assert lam0 == pytest.approx(0.007 / (2 * np.hypot(mu, lam)), rel=1e-12)
    kx, ky = inflow.drees(mu, lam)
    chi = np.arctan2(mu, lam)
    assert kx == pytest.approx(4 / 3 * (1 - np.cos(chi) - 1.8 * mu**2) / np.sin(chi), rel=1e-12)
    assert ky == -0.7
    f = inflow.linear_inflow(0.007, mu, a_s)
    assert f(0.0, 0.3) == pytest.approx(lam)
    assert f(1.0, 0.0) - f(1.0, np.pi) == pytest.approx(2 * lam0 * kx)
