"""Harmonic balance of the periodic aeroelastic blade response against direct time integration."""

from dataclasses import replace

import numpy as np
import pytest

from rotorabs import rotors
from rotorabs.models.blade import absorber, aero, beam, inflow, loads, modes
from rotorabs.models.blade import harmonic_balance as hb
from rotorabs.studies import s2

ROTOR = rotors.load("bo105")
DATA = rotors.blade_section(ROTOR)
PARAMS = aero.AeroParameters.from_rotor(ROTOR)
CONTROLS = aero.Controls(*np.radians([9.7, 2.0, -7.9]))
FLIGHT = aero.Flight(0.35, inflow.linear_inflow(0.007, 0.35, np.radians(4.7)))


def _problem(system, n_modes, added_damping=0.0):
    red = modes.reduce(system, n_modes)
    if added_damping:
        red = replace(red, C=red.C + np.diag(2.0 * added_damping * red.frequency))
    a = aero.strip(system, PARAMS, DATA.section)
    return hb.modal_problem(red, a.modal(red.phi), CONTROLS, FLIGHT, hb.dynamic_load(system)), red


@pytest.fixture(scope="module")
def bare():
    return absorber.attach(beam.assemble(DATA.section, beam.mesh(6), collective=DATA.collective), None)


def test_basis_derivatives():
    psi = np.linspace(0, 2 * np.pi, 7)
    B, dB, ddB = hb.basis(3, psi)
    e = 1e-6
    Bp, _, _ = hb.basis(3, psi + e)
    assert np.allclose((Bp - B) / e, dB, atol=1e-5)
    assert np.allclose(ddB[:, 5], -9 * B[:, 5])
    assert hb.harmonic_labels(2) == ["0", "1c", "1s", "2c", "2s"]


def test_harmonic_balance_matches_time_integration(bare):
    """Same periodic equations (5 modes, 20 % added modal damping so that the transient dies in
    16 revolutions): the settled last revolution of solve_ivp equals the 8-harmonic solution."""
    prob, red = _problem(bare, 5, added_damping=0.2)
    res = hb.solve(prob, red.phi, n_harmonics=8)
    assert res.iterations <= 8 and res.residual < 1e-12
    psi, p, pd = hb.integrate(prob, 16, points_per_rev=36)
    scale = np.abs(p).max(axis=0)
    assert np.all(np.abs(p - res.modal(psi)).max(axis=0) < 2e-5 * scale)
    assert np.all(np.abs(pd - res.modal(psi, 1)).max(axis=0) < 1e-4 * np.abs(pd).max(axis=0))
    # the response is really periodic and nonlinear-forced: several harmonics present
    amp = res.amplitude()
    assert amp[4, 0] > 1e-4 * amp[0, 0]


def test_steady_state_integration(bare):
    """Revolution-by-revolution integration stops when the response repeats; with 20 % added modal
    damping the transient decays by exp(-2 pi 0.2 0.65) = 0.44 per revolution: about 20 revolutions
    to 1e-7; the result is the harmonic-balance solution."""
    prob, red = _problem(bare, 5, added_damping=0.2)
    psi, p, pd, revs = hb.steady_state(prob, tol=1e-7, points_per_rev=24)
    assert 10 < revs < 40 and len(psi) == 24 and psi[0] == 0
    res = hb.solve(prob, red.phi, n_harmonics=8)
    assert np.all(np.abs(p - res.modal(psi)).max(axis=0) < 2e-5 * np.abs(p).max(axis=0))
    with pytest.raises(RuntimeError, match="repeat"):
        hb.steady_state(prob, tol=1e-7, max_revolutions=3)


def test_convergence_in_harmonics(bare):
    """Undamped structure (aerodynamic damping only), 8 modes: differences to the
    12-harmonic solution shrink with N. The N-harmonic solution has no content above N, so by
    Parseval its RMS difference to the reference (per dof) is at least the RMS of the reference's
    harmonics N + 1 ... 12 (the best approximation error); the Galerkin solution is quasi-optimal:
    its error in the retained harmonics is below that omitted content, i.e. the RMS difference over
    all dofs is below sqrt(2) times it. (72 azimuths: exact RMS for these degree-12 trigonometric polynomials.)"""
    prob, red = _problem(bare, 8)
    psi = 2 * np.pi * np.arange(72) / 72
    ref = hb.solve(prob, red.phi, 12).physical(psi)
    c = hb.basis(12, psi)[0]
    coef = np.linalg.lstsq(c, ref, rcond=None)[0]  # (25, n) Fourier coefficients of the reference
    err = []
    for n in (2, 3, 4, 5, 6, 8):
        d = hb.solve(prob, red.phi, n).physical(psi) - ref
        err.append(np.abs(d).max())
        rms = np.sqrt((d**2).mean(axis=0))
        tail = np.sqrt(0.5 * (coef[2 * n + 1:] ** 2).sum(axis=0))
        live = tail > 1e-12 * tail.max()
        assert np.all(rms[live] >= tail[live] * (1 - 1e-9)), n
        assert np.linalg.norm(rms) < np.sqrt(2) * np.linalg.norm(tail), n  # all dofs together
    assert np.all(np.diff(err) < 0)


def test_loads_converge_in_harmonics_and_n_psi(bare):
    """Root loads (force summation) and the 4/rev hub loads against 12 harmonics (8 modes).

    The root loads converge monotonically and geometrically, at the rate at which the reference
    response's harmonics decay (both fitted as log-linear in the harmonic number; they agree within
    a factor 1.5). The 4/rev hub loads need N >= N_b + 1 = 5 (they come from the 3, 4 and 5/rev
    blade root loads): the step from N = 4 to 5 gives by far the largest gain of the hub loads, more
    than ten times the gain of the root loads over the same step and more than any other per-harmonic
    gain of the hub loads, which decrease monotonically beyond. The collocation count does not
    matter once alias-free (8 (N + 1) default)."""
    prob, red = _problem(bare, 8)
    a = aero.strip(bare, PARAMS, DATA.section)
    psi = 2 * np.pi * np.arange(48) / 48

    def root_and_hub(res):
        fs = loads.force_summation(bare, a, DATA.section, res, CONTROLS, FLIGHT, psi, r=np.zeros(1))
        F, M = loads.hub_loads(fs, psi, 4)
        c = loads.fourier(np.hstack([F, M]), psi, 4)
        root = np.stack([v[:, 0] for k, v in {**fs.shear, **fs.moment}.items() if k != "torsion"], axis=-1)
        return root, np.hypot(c[7], c[8])

    ref = hb.solve(prob, red.phi, 12)
    ref_root, ref_hub = root_and_hub(ref)
    scale = np.ptp(ref_root, axis=0)
    ns = np.array([3, 4, 5, 6, 8])
    e_root, e_hub = [], []
    for n in ns:
        root, hub = root_and_hub(hb.solve(prob, red.phi, n))
        e_root.append((np.abs(root - ref_root).max(axis=0) / scale).max())
        e_hub.append((np.abs(hub - ref_hub) / ref_hub).max())
    e_root, e_hub = np.array(e_root), np.array(e_hub)
    assert np.all(np.diff(e_root) < 0) and np.all(np.diff(e_hub) < 0)
    # geometric rate of the root-load error vs the decay of the response harmonics N + 1 = 4 ... 9
    rate_err = -np.polyfit(ns, np.log(e_root), 1)[0]
    k = np.arange(4, 10)
    rate_spec = -np.polyfit(k, np.log(ref.amplitude()[k].max(axis=1)), 1)[0]
    assert 1 / 1.5 < rate_err / rate_spec < 1.5, (rate_err, rate_spec)
    # per-harmonic gains: the jump at N = N_b + 1
    gain_hub = (e_hub[:-1] / e_hub[1:]) ** (1 / np.diff(ns))
    gain_root = (e_root[:-1] / e_root[1:]) ** (1 / np.diff(ns))
    step = int(np.flatnonzero(ns == 4)[0])  # N = 4 -> 5
    assert np.argmax(gain_hub) == step
    assert gain_hub[step] > 10 * gain_root[step]
    assert gain_hub[step] > 10 * np.delete(gain_hub, step).max()
    coarse = hb.solve(prob, red.phi, 5)
    fine = hb.solve(prob, red.phi, 5, n_psi=96)
    assert np.abs(fine.coefficients - coarse.coefficients).max() < 1e-12 * np.abs(coarse.coefficients).max()


def test_absorber_blade_response_and_dynamic_load():
    """Blade + absorber (a = 0.7, zeta_a = 0.3, alpha_m = 0.05): the absorber's centrifugal load
    is dropped for the dynamic response; the absorber moves mainly at 1/rev (its tuning).

    The absorber's row is linear with constant coefficients and driven by the Coriolis force of the
    blade's lag velocity at its station only, so each harmonic of the stroke is that of the rigid
    2-dof model (thesis Eq. 2.16, an independent derivation) for the lag angle zeta = -v_a / a
    (v positive lead, zeta positive lag). It holds in the modal basis too: mass and stiffness do not
    couple the absorber to the blade (only the Coriolis damping does), so the undamped modes are
    blade modes plus the pure absorber mode, kept among the 9, whose equation is the absorber row."""
    nu = 0.6527  # first lag frequency of the 6-element baseline, /rev (tested in S5 part 1)
    system = absorber.blade_with_absorber(DATA.section, 6, 0.7, 0.3, 0.05, 1.0, nu,
                                          static_offset=0.025, collective=DATA.collective)
    f = hb.dynamic_load(system)
    assert system.f[-1] > 0 and f[-1] == 0
    prob, red = _problem(system, 9)
    res = hb.solve(prob, red.phi, 6)
    assert res.residual < 1e-12
    assert np.all(system.M[-1, :-1] == 0) and np.all(system.K[-1, :-1] == 0)
    coef = res.coefficients @ red.phi.T
    amp = np.hypot(coef[1::2, -1], coef[2::2, -1])
    assert np.argmax(amp) == 0
    b = system.beam
    node = int(np.flatnonzero(np.isclose(b.nodes, 0.7))[0])
    iv = int(np.flatnonzero(b.free == b.dof("lag", 0, node))[0])
    X = coef[1::2, -1] - 1j * coef[2::2, -1]  # x = Re(X_n e^{i n psi})
    zeta = -(coef[1::2, iv] - 1j * coef[2::2, iv]) / 0.7
    # 1/rev: stroke per degree of lag and phase of the rigid model
    one = s2.absorber_amplitude_1rev(0.7, 0.3, 0.05, 1.0, nu_zeta=nu)
    assert 100 * abs(X[0]) / np.degrees(abs(zeta[0])) == pytest.approx(float(one.absorber_per_lag), rel=1e-9)
    assert np.degrees(np.angle(X[0] / zeta[0])) == pytest.approx(float(one.phase), abs=1e-7)
    # every harmonic: the rigid model's transfer absorber / lag at n/rev
    fr = s2.frequency_response(0.7, 0.3, 0.05, 1.0, np.arange(1, 7), nu_zeta=nu)
    ratio = np.ravel((fr.absorber_response_real + 1j * fr.absorber_response_imag)
                     / (fr.lag_response_real + 1j * fr.lag_response_imag))
    assert np.allclose(X, ratio * zeta, rtol=0, atol=1e-9 * abs(X[0]))
