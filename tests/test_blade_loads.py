"""Blade loads by the three methods of thesis Section 5.6 (force summation, reaction force, finite-element
constraint), their agreement and convergence in elements, and the hub loads."""

import numpy as np
import pytest

from rotorabs import rotors
from rotorabs.models.blade import absorber, aero, beam, inflow, loads, modes
from rotorabs.models.blade import harmonic_balance as hb
from rotorabs.models.blade.aero import hermite_interpolation as aero_interpolation

ROTOR = rotors.load("bo105")
DATA = rotors.blade_section(ROTOR)
PARAMS = aero.AeroParameters.from_rotor(ROTOR)
CONTROLS = aero.Controls(*np.radians([9.7, 2.0, -7.9]))
FLIGHT = aero.Flight(0.35, inflow.linear_inflow(0.007, 0.35, np.radians(4.7)))
PSI = 2 * np.pi * np.arange(48) / 48
N_H = 6


def _system(with_absorber, n_elements=6, nu_lag=0.6527):
    if with_absorber:
        return absorber.blade_with_absorber(DATA.section, n_elements, 0.7, 0.3, 0.05, 1.0, nu_lag,
                                            static_offset=0.025, collective=DATA.collective)
    return absorber.attach(beam.assemble(DATA.section, beam.mesh(n_elements), collective=DATA.collective), None)


def _case(with_absorber, n_modes=None):
    system = _system(with_absorber)
    a = aero.strip(system, PARAMS, DATA.section)
    red = modes.reduce(system, n_modes or system.M.shape[-1])  # all modes: the free rows hold exactly
    prob = hb.modal_problem(red, a.modal(red.phi), CONTROLS, FLIGHT, hb.dynamic_load(system))
    return system, a, hb.solve(prob, red.phi, N_H)


@pytest.fixture(scope="module", params=[False, True], ids=["bare", "absorber"])
def case(request):
    return _case(request.param)


def _coef(x):
    return loads.fourier(x, PSI, N_H)


def test_root_shears_agree_with_reaction_method(case):
    system, a, res = case
    fs = loads.force_summation(system, a, DATA.section, res, CONTROLS, FLIGHT, PSI, static_offset=0.025)
    rr = loads.root_reaction(system, a, res, CONTROLS, FLIGHT, PSI)
    for k in ("v", "w"):
        ref = _coef(fs.shear[k][:, 0])
        assert np.abs(ref).max() > 1e-3
        assert np.allclose(_coef(rr[k]), ref, rtol=0, atol=1e-12)


def test_root_moments_agree_with_reaction_method(case):
    """Exact with the radial loads the structural model carries (centrifugal tension); the
    full force summation adds second-order radial loads (Coriolis, drag, tilted lift, the
    absorber's dynamic radial force) df_u times their lateral arms. Second method for that
    difference: with dS_u(x) = int_x^1 df_u (+ the absorber's dF_a inboard of it) the radial
    shear difference, integration by parts (v - v0 = 0 at the root, dS_u = 0 at the tip) gives

        dM_lag(0) = -int_0^1 (v - v0) df_u - (v_a - v0) dF_a = -int_0^1 v' dS_u dxi,

    and the same with w' for the flap moment: Gauss quadrature of the shear distribution times the
    slope, on the pieces between the nodes and the cut-out (where dS_u has a kink), to round-off."""
    system, a, res = case
    rr = loads.root_reaction(system, a, res, CONTROLS, FLIGHT, PSI)
    cf = loads.force_summation(system, a, DATA.section, res, CONTROLS, FLIGHT, PSI,
                               static_offset=0.025, centrifugal_only=True)
    full = loads.force_summation(system, a, DATA.section, res, CONTROLS, FLIGHT, PSI, static_offset=0.025)
    nodes = np.asarray(system.beam.nodes)
    cuts = np.unique(np.append(nodes, PARAMS.root_cutout))
    g, gw = np.polynomial.legendre.leggauss(10)
    lo, hi = cuts[:-1, None], cuts[1:, None]
    xq = (lo + 0.5 * (hi - lo) * (g + 1)).ravel()
    wq = (0.5 * (hi - lo) * gw).ravel()
    kw = dict(r=xq, static_offset=0.025)
    dSu = (loads.force_summation(system, a, DATA.section, res, CONTROLS, FLIGHT, PSI, **kw).shear["u"]
           - loads.force_summation(system, a, DATA.section, res, CONTROLS, FLIGHT, PSI, centrifugal_only=True,
                                   **kw).shear["u"])  # (psi, stations)
    el = np.clip(np.searchsorted(nodes, xq, side="right") - 1, 0, len(nodes) - 2)
    N = aero_interpolation(system, xq, el)
    q = res.physical(PSI)
    for k in ("lag", "flap"):
        ref = _coef(rr[k])
        assert np.allclose(_coef(cf.moment[k][:, 0]), ref, rtol=0, atol=1e-12)
        diff = _coef(full.moment[k][:, 0]) - ref
        slope = q @ N[(k, 1)].T  # (psi, stations)
        by_parts = _coef(-(slope * dSu) @ wq)
        assert np.abs(diff).max() > 1e-6 * np.abs(ref).max()  # the second-order loads are really there
        assert np.allclose(diff, by_parts, rtol=0, atol=1e-9 * np.abs(diff).max()), k


def _three_methods(system, a, res):
    f = hb.dynamic_load(system)
    fs = loads.force_summation(system, a, DATA.section, res, CONTROLS, FLIGHT, PSI, static_offset=0.025)
    cf = loads.force_summation(system, a, DATA.section, res, CONTROLS, FLIGHT, PSI, static_offset=0.025,
                               centrifugal_only=True)
    rf = loads.reaction_loads(system, a, DATA.section, res, CONTROLS, FLIGHT, PSI, collective=DATA.collective,
                              load=f)
    fe = loads.constraint_loads(system, a, res, CONTROLS, FLIGHT, PSI, load=f)
    return fs, cf, rf, fe


def test_three_methods_agree_where_they_overlap(case):
    """All modes kept (the free equations hold harmonic by harmonic): the FE constraint rows, the
    element reactions at every node and the force summation give the same in-plane and vertical
    shears and, with the radial loads the linear structure carries (centrifugal), the same lag and
    flap moments, to round-off (1e-12 absolute on Fourier coefficients of size 1e-3...1e-2)."""
    system, a, res = case
    fs, cf, rf, fe = _three_methods(system, a, res)
    assert np.array_equal(rf.r, system.beam.nodes) and np.array_equal(fs.r, rf.r)
    for kind, ref_loads in (("shear", fs.shear), ("moment", cf.moment)):
        for k, v in getattr(rf, kind).items():
            ref = _coef(ref_loads[k])  # (2N + 1, nodes)
            assert np.abs(ref[:, 0]).max() > 1e-3
            assert np.allclose(_coef(v), ref, rtol=0, atol=1e-12), (kind, k)
            assert np.allclose(_coef(fe[k]), _coef(v[:, 0]), rtol=0, atol=1e-14), (kind, k)
    assert set(fe) == {"v", "w", "lag", "flap"}
    assert fe.keys() == loads.root_reaction(system, a, res, CONTROLS, FLIGHT, PSI).keys()
    # the absorber's node: the loads there are those of the blade outboard of it (absorber inboard)
    if system.absorber is not None:
        k = int(np.flatnonzero(np.isclose(system.beam.nodes, 0.7))[0])
        assert loads.element_matrices(system, DATA.section, DATA.collective).absorber_element == k - 1


def test_methods_differ_by_the_modal_truncation():
    """8 modes as in the study: the free equations hold in the modal subspace only, and the reaction
    methods differ from the force summation at the root by more than round-off; the difference is
    the truncation's, so it shrinks when the modal basis is doubled to 16 modes (and vanishes to
    round-off with all modes, test_three_methods_agree_where_they_overlap). The FE constraint rows
    and the element reactions are the same equations and agree at any truncation."""
    rel = {}
    for n_modes in (8, 16):
        system, a, res = _case(True, n_modes=n_modes)
        fs, cf, rf, fe = _three_methods(system, a, res)
        for kind, ref_loads in (("shear", fs.shear), ("moment", cf.moment)):
            for k, v in getattr(rf, kind).items():
                scale = np.ptp(ref_loads[k][:, 0])
                rel[n_modes, k] = np.abs(v[:, 0] - ref_loads[k][:, 0]).max() / scale
                assert np.allclose(fe[k], v[:, 0], rtol=0, atol=1e-14)
    for k in ("v", "w", "lag", "flap"):
        assert 1e-9 < rel[16, k] < rel[8, k], (k, rel[8, k], rel[16, k])  # far above round-off


def test_element_matrices_sum_to_the_assembly():
    system = _system(True)
    em = loads.element_matrices(system, DATA.section, DATA.collective)
    assert em.M.shape == (6, 8, 8) and em.dofs[1, 0] == 4
    assert np.allclose(em.K[2], em.K[2].T) and np.all(np.linalg.eigvalsh(em.M[2]) > 0)
    with pytest.raises(ValueError, match="collective"):
        loads.element_matrices(system, DATA.section, collective=0.0)


@pytest.mark.parametrize("with_absorber", [False, True], ids=["bare", "absorber"])
def test_convergence_in_elements(with_absorber):
    """Root loads (force summation) and tip/absorber response at fixed controls, 8 blade modes, 5
    harmonics, on 4, 6 and 10 equal elements against 20: the differences fall monotonically at the
    Hermite-cubic rate h^4. The observed order over 4...10 elements exceeds 3 and, on the finer
    pair 6...10 (closer to the asymptotic range), lies within 4 +- 0.5; the reference's own error,
    about (10/20)^4 = 1/16 of the 10-element one, shifts that order by less than 0.15."""

    def run(n):
        nu = 0.6527
        if with_absorber:  # tuned to the first lag frequency of the same mesh, as in the study
            nu = float(modes.analyse(_system(False, n)).take("lag")[0][0])
        system = _system(with_absorber, n, nu)
        a = aero.strip(system, PARAMS, DATA.section)
        red = modes.reduce(system, 8 + with_absorber)
        res = hb.solve(hb.modal_problem(red, a.modal(red.phi), CONTROLS, FLIGHT, hb.dynamic_load(system)),
                       red.phi, 5)
        fs = loads.force_summation(system, a, DATA.section, res, CONTROLS, FLIGHT, PSI, r=np.zeros(1),
                                   static_offset=0.025)
        b, q = system.beam, res.physical(PSI)
        out = {f"root_{k}": v[:, 0] for k, v in {**fs.shear, **fs.moment}.items() if k != "torsion"}
        out["tip_lag"] = q[:, np.flatnonzero(b.free == b.dof("lag", 0, -1))[0]]
        out["tip_flap"] = q[:, np.flatnonzero(b.free == b.dof("flap", 0, -1))[0]]
        if with_absorber:
            out["absorber"] = q[:, -1]
        return out

    ref = run(20)
    err = {n: {k: np.abs(v - ref[k]).max() / np.ptp(ref[k]) for k, v in run(n).items()} for n in (4, 6, 10)}
    for k in ref:
        e4, e6, e10 = (err[n][k] for n in (4, 6, 10))
        assert e4 > e6 > e10, k
        assert np.log(e4 / e10) / np.log(10 / 4) > 3.0, k  # observed order
        assert 3.5 < np.log(e6 / e10) / np.log(10 / 6) < 4.5, k


def test_distributions_end_at_the_tip(case):
    system, a, res = case
    fs = loads.force_summation(system, a, DATA.section, res, CONTROLS, FLIGHT, PSI, static_offset=0.025)
    assert fs.r[0] == 0 and fs.r[-1] == 1
    for d in (fs.shear, fs.moment):
        for v in d.values():
            assert np.abs(v[:, -1]).max() < 1e-14
    # centrifugal radial shear: int m x dx (+ absorber m_a (a + x_s)), dynamic parts average out
    # the distributed-mass factor, recovered from the consistent mass matrix against an unscaled assembly
    ref = beam.assemble(DATA.section, system.beam.nodes, directions=system.beam.directions)
    scale = float(np.trace(system.beam.M_full) / np.trace(ref.M_full))
    assert loads.mass_scale(system) == pytest.approx(scale, rel=1e-12)
    want = scale * 0.5
    if system.absorber is not None:
        want += float(system.absorber.mass) * (0.7 + 0.025)
    assert fs.shear["u"][:, 0].mean() == pytest.approx(want, rel=5e-3)


def test_hub_loads_filter_harmonics_and_carry_the_thrust(case):
    system, a, res = case
    fs = loads.force_summation(system, a, DATA.section, res, CONTROLS, FLIGHT, PSI, static_offset=0.025)
    F, M = loads.hub_loads(fs, PSI, 4)
    cF, cM = loads.fourier(F, PSI, 8), loads.fourier(M, PSI, 8)
    keep = np.zeros(17, bool)
    keep[[0, 7, 8, 15, 16]] = True  # steady, 4/rev, 8/rev
    for c in (cF, cM):
        assert np.abs(c[~keep]).max() < 1e-13 * np.abs(c[keep]).max()
        assert np.abs(c[7:9]).max() > 1e-5
    # steady thrust = N_b x mean blade vertical shear = the strip-theory thrust (inertia averages out)
    ct = loads.hub_coefficient(cF[0, 2], PARAMS)
    ct_aero = a.thrust(res.physical(PSI), res.physical(PSI, 1), PSI, CONTROLS, FLIGHT).mean()
    assert ct == pytest.approx(ct_aero, rel=1e-10)
    assert 0.005 < ct < 0.009


def test_hub_sum_of_a_pure_radial_force_vanishes():
    """Identical steady radial forces of four blades cancel at the hub; steady lag moments add
    up to the rotor torque N_b M_lag about Z."""
    psi = 2 * np.pi * np.arange(8) / 8
    one, zero = np.ones(8), np.zeros(8)
    F, M = loads.hub_loads({"u": one, "v": zero, "w": zero, "flap": zero, "lag": 2 * one,
                            "torsion": zero}, psi, 4)
    assert np.allclose(F, 0, atol=1e-14)
    assert np.allclose(M[:, :2], 0, atol=1e-14) and np.allclose(M[:, 2], 8.0)
