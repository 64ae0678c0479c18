"""S6: fluid-elastic absorber (Eq. 6.2), piecewise nonlinear spring (Eqs. 6.3-6.5), Euler spring (Eq. 6.6)."""

import dataclasses

import numpy as np
import pytest
import scipy.integrate
import scipy.linalg
import scipy.optimize

from rotorabs import linear, rotors
from rotorabs.claims import load_thesis_claims
from rotorabs.derivations import fluid_elastic as fe_derivation
from rotorabs.models import euler_spring as euler
from rotorabs.models import fluid_elastic as fe
from rotorabs.models import nonlinear_spring as ns
from rotorabs.models import rigid_blade_radial
from rotorabs.studies import s6
from rotorabs.studies.two_dof import labelled_modes

CH2 = dict(a=0.7, zeta_a=0.3, alpha_m=0.05, alpha_f=1.1, nu_zeta=0.7, zeta_L=0.01)


@pytest.mark.parametrize("spring", fe.SPRING_CONVENTIONS)
def test_no_tuning_mass_is_chapter_2(spring):
    ref = rigid_blade_radial.matrices(*CH2.values())
    got = fe.matrices(*CH2.values(), mu_t=0.0, G=7.0, spring=spring)
    for r, g in zip(ref, got, strict=True):
        np.testing.assert_allclose(g, r, rtol=1e-14, atol=1e-14)


def test_G_one_is_chapter_2_with_a_fixed_point_mass():
    mu = 0.4
    ref = list(rigid_blade_radial.matrices(*CH2.values()))
    got = fe.matrices(*CH2.values(), mu_t=mu, G=1.0)
    ref[0] = ref[0].copy()
    ref[0][0, 0] = 1 + 3 * CH2["alpha_m"] * (1 + mu) * CH2["a"] ** 2
    for r, g in zip(ref, got, strict=True):
        np.testing.assert_allclose(g, r, rtol=1e-14)


def test_eq_6_2_structure():
    """Inertia m_ap + (G-1)^2 m_at, coupling and static load m_ap - (G-1) m_at (retuned spring)."""
    a, mu, G = 0.5, 0.05, 9.0
    M, C, K = fe.matrices(a, 0.3, 0.05, 1.0, 0.7, 0.0, mu, G)
    me, mc = 1 + (G - 1) ** 2 * mu, 1 - (G - 1) * mu
    assert M[1, 1] == pytest.approx(me)
    assert C[1, 0] == pytest.approx(2 * a * mc)
    assert C[0, 1] == pytest.approx(-6 * 0.05 * a * mc)
    assert K[1, 1] == pytest.approx(me * 0.49)
    assert fe.static_offset(a, 1.0, 0.7, mu, G) == pytest.approx(a * mc / (me * 0.49))
    f = fe_derivation.derive("retuned")["f"]
    names = {p.name: p for p in fe_derivation.PARAMETERS}
    assert float(f[1].subs({names["a"]: a, names["mu_t"]: mu, names["G"]: G})) == pytest.approx(a * mc)


def test_fluid_elastic_study_and_best():
    ds = s6.fluid_elastic([0.3, 0.7], 0.3, 0.05, 1.0, s6.default_mu_t(21), s6.default_G(25))
    assert set(ds["spring"].values) == {"retuned", "chapter2"}
    for name in ds.variables:
        assert {"units", "long_name"} <= set(ds[name].attrs)
    best = s6.fluid_elastic_best(ds)
    # unconstrained optimum: the Chapter-2 limit (small or motionless tuning mass)
    M, C, K = rigid_blade_radial.matrices(0.3, 0.3, 0.05, 1.0, 0.7)
    ch2 = labelled_modes(M, C, K, rigid_blade_radial.energy_weights(0.3, 0.3, 0.05, 1.0, 0.7))[0]
    assert best["best"] == pytest.approx(100 * ch2.damping_ratio[0], abs=0.05)
    assert best["best_constrained"] < 5.0
    # cancelling the coupling (G - 1) mu_t = 1 removes the lag damping
    lag = ds["damping_ratio"].sel(spring="retuned", mode="lag", a=0.7)
    cancel = np.abs(ds["coupling_factor"]) < 0.05
    assert float(lag.where(cancel).max()) < 0.005


# ---------------------------------------------------------------- nonlinear spring

@pytest.fixture(scope="module")
def nonlinear():
    return s6.nonlinear_spring(t_end=8.0, t_impulse=5.0, n_out=3201)


# Table C-2 (BO-105 type): mass per length, radius, rotor speed; Section 6.2.1: a, alpha_m, nu_zeta
M_BLADE, RADIUS, OMEGA = 0.135, 16.2, 40.12
A_ABS, ALPHA_M, NU_ZETA = 0.3, 0.05, 0.7


def test_static_equilibrium_closed_form(nonlinear):
    """Static balance of the absorber, ``F_s(x) = m_a Omega^2 (a R + x)``, solved by hand and by root finding."""
    m_a = ALPHA_M * M_BLADE * RADIUS
    w2 = m_a * OMEGA**2
    x_s = 0.017 * RADIUS
    k_s = w2 * (A_ABS * RADIUS + x_s) / x_s  # Eq. 6.4
    k_d = m_a * ((NU_ZETA * OMEGA) ** 2 + OMEGA**2)  # Eq. 6.5
    got = nonlinear["static_displacement"]
    # thesis spring: on the stiff branch k_s x = w2 (a R + x) gives x = w2 a R / (k_s - w2), the kink itself
    assert float(got.sel(case="piecewise")) == pytest.approx(w2 * A_ABS * RADIUS / (k_s - w2), rel=1e-12)
    # kink inboard (0.9 x_s): the stiff branch would need x_s > kink, so the balance is on the tuned branch
    x_k = 0.9 * x_s
    x_tuned = (w2 * A_ABS * RADIUS - (k_s - k_d) * x_k) / (k_d - w2)
    assert x_tuned > x_k
    assert float(got.sel(case="piecewise_inboard_kink")) == pytest.approx(x_tuned, rel=1e-12)
    spring = ns.PiecewiseSpring(k_s, k_d, x_k)
    root = scipy.optimize.brentq(lambda x: float(spring.force(x)) - w2 * (A_ABS * RADIUS + x), 0.0, RADIUS,
                                 xtol=1e-14)
    assert root == pytest.approx(x_tuned, rel=1e-10)
    # constant tuned spring: x = a R / nu_zeta^2 (alpha_f = 1), the thesis' 9.9 ft to its printed digit
    assert float(got.sel(case="constant_tuned")) == pytest.approx(A_ABS * RADIUS / NU_ZETA**2, rel=1e-12)
    assert abs(float(got.sel(case="constant_tuned")) - 9.9) <= 0.05


def test_constant_spring_static_displacement_over_the_stations(nonlinear):
    """Section 5.8.1.2's three stations: x = a R / nu_zeta^2 at alpha_f = 1 (by hand, Table C-2 radius); at the
    simulated station the dimensional system's static balance gives the same."""
    got = nonlinear["constant_spring_static_displacement"]
    assert got.dims == ("station",) and got.attrs["units"] == "ft"
    np.testing.assert_array_equal(got["station"], [0.3, 0.5, 0.7])
    np.testing.assert_allclose(got, np.array([0.3, 0.5, 0.7]) * RADIUS / NU_ZETA**2, rtol=1e-12)
    assert float(got.sel(station=A_ABS)) == pytest.approx(float(nonlinear["static_displacement"]
                                                                .sel(case="constant_tuned")), rel=1e-12)
    other = s6.nonlinear_spring(t_end=1.0, t_impulse=0.5, n_out=11, stations=(0.4,), nu_zeta=0.5)
    np.testing.assert_allclose(other["constant_spring_static_displacement"], [0.4 * RADIUS / 0.25], rtol=1e-12)


def test_simulation_settles_at_the_static_equilibrium(nonlinear):
    """Before the impulse the simulated start-up from rest sits at the closed-form equilibrium."""
    static, settled = nonlinear["static_displacement"], nonlinear["settled_displacement"]
    # linear about the equilibrium (tuned branch): the transient (zeta_a = 0.3) has decayed by 4 s
    for case in ("piecewise_inboard_kink", "constant_tuned"):
        assert float(settled.sel(case=case)) == pytest.approx(float(static.sel(case=case)), rel=1e-4)
    # thesis spring: the bilinear transient about the kink decays slowly; it brackets the kink
    t = nonlinear["elapsed_time"].values
    x = nonlinear["absorber"].sel(case="piecewise").values[(t > 4.0) & (t < 5.0)]
    x_s = float(static.sel(case="piecewise"))
    assert x.min() < x_s < x.max()
    assert abs(float(settled.sel(case="piecewise")) - x_s) < 0.05 * x_s


def test_rotor_argument_is_used():
    """A loaded Rotor in place of the name: half the rotor speed quarters both stiffnesses (Eqs. 6.4, 6.5)."""
    base = rotors.load("bo105")
    slow = dataclasses.replace(base, parameters={**base.parameters, "rotor_speed": dataclasses.replace(
        base.parameters["rotor_speed"], value=0.5 * OMEGA)})
    kw = dict(t_end=1.0, t_impulse=0.5, n_out=201)
    ref, got = s6.nonlinear_spring(**kw), s6.nonlinear_spring(rotor=slow, **kw)
    for k in ("k_static", "k_dynamic"):
        assert float(got[k]) == pytest.approx(0.25 * float(ref[k]), rel=1e-12)
    # the static displacements do not depend on the rotor speed
    np.testing.assert_allclose(got["static_displacement"], ref["static_displacement"], rtol=1e-12)
    e_ref, e_got = s6.euler_spring(rpm_fraction=[1.0]), s6.euler_spring(rotor=slow, rpm_fraction=[1.0])
    assert float(e_got["k_tuned"]) == pytest.approx(0.25 * float(e_ref["k_tuned"]), rel=1e-12)


def test_spring_matches_eqs_6_4_6_5(nonlinear):
    m_a = float(nonlinear["absorber_mass"])
    Om, R = 40.12, float(nonlinear["radius"])
    xs = float(nonlinear["x_static"])
    assert float(nonlinear["k_static"]) * xs == pytest.approx(m_a * Om**2 * (0.3 * R + xs))
    assert float(nonlinear["k_dynamic"]) == pytest.approx(m_a * ((0.7 * Om) ** 2 + Om**2))


def test_tuned_branch_decay_equals_linear(nonlinear):
    """Kink inboard of the equilibrium: small motion is linear, the log decrement equals the constant spring's."""
    d = nonlinear["log_decrement_damping"]
    assert float(d.sel(case="piecewise_inboard_kink")) == pytest.approx(float(d.sel(case="constant_tuned")),
                                                                        abs=2e-4)
    # the thesis' Eqs. 6.4/6.5: the absorber hits the stiff branch and the decay is much slower
    assert float(d.sel(case="piecewise")) < 0.5 * float(d.sel(case="constant_tuned"))


def _system(**kw):
    args = dict(m=0.135, R=16.2, Omega=40.12, a=0.3, alpha_m=0.05, zeta_a=0.3) | kw
    return ns.two_dof(**args)


def test_time_integration_matches_eigen_solution():
    """Linear constant spring: integrated free response after the impulse = matrix-exponential solution."""
    sys = _system()
    H = 10.0
    t, q, v = ns.simulate(sys, None, 1.2, 0.2, H, n_out=601)
    x_eq = sys.f_static[1] / sys.K[1, 1]
    A = linear.state_matrix(sys.M, sys.C, sys.K)
    # state at the impulse: the start-up transient from rest, solved exactly
    y_rest = np.array([0.0, -x_eq, 0.0, 0.0])
    y_imp = scipy.linalg.expm(A * 0.2) @ y_rest
    y_imp[2:] += np.linalg.solve(sys.M, [H, 0.0])
    after = t >= 0.2
    exact = np.array([scipy.linalg.expm(A * (s - 0.2)) @ y_imp for s in t[after]])
    np.testing.assert_allclose(q[after, 0], exact[:, 0], atol=1e-8)
    np.testing.assert_allclose(q[after, 1] - x_eq, exact[:, 1], atol=1e-7)


@pytest.mark.parametrize("kink_fraction", [1.0, 0.95, 1.05])
def test_piecewise_time_history_against_runge_kutta(kink_fraction):
    """Eq. 6.3 with the piecewise spring, kink as printed (the absorber crosses it twice a cycle, and grazes
    it), inboard and outboard of the equilibrium: the branch-by-branch closed form against an independent
    adaptive Runge-Kutta integration of the same equation (DOP853, tolerances far below the comparison)."""
    sys = _system()
    spring = ns.PiecewiseSpring.thesis(sys, 0.017 * sys.R, kink_fraction)
    H = sys.M[0, 0] * sys.omega_zeta * np.radians(1.0)
    t_end, t_impulse, n_out = 3.0, 1.5, 1201
    t, q, v = ns.simulate(sys, spring, t_end, t_impulse, H, n_out=n_out)
    K = sys.K.copy()
    K[1, 1] -= sys.k_a
    Minv = np.linalg.inv(sys.M)

    def rhs(_t, y):
        force = np.array([0.0, float(spring.force(y[1]))])
        return np.concatenate([y[2:], Minv @ (sys.f_static - sys.C @ y[2:] - K @ y[:2] - force)])

    kw = dict(method="DOP853", rtol=1e-12, atol=1e-15, dense_output=True)
    first = scipy.integrate.solve_ivp(rhs, (0.0, t_impulse), np.zeros(4), **kw)
    kicked = first.y[:, -1] + np.concatenate([[0.0, 0.0], Minv @ [H, 0.0]])
    second = scipy.integrate.solve_ivp(rhs, (t_impulse, t_end), kicked, **kw)
    ref = np.where(t < t_impulse, first.sol(np.minimum(t, t_impulse)), second.sol(np.maximum(t, t_impulse))).T
    assert np.abs(q - ref[:, :2]).max(axis=0) == pytest.approx([0, 0], abs=1e-9 * np.abs(ref[:, :2]).max())
    assert np.abs(v - ref[:, 2:]).max(axis=0) == pytest.approx([0, 0], abs=1e-8 * np.abs(ref[:, 2:]).max())
    crossings = np.count_nonzero(np.diff(np.sign(q[:, 1] - spring.x_kink)))
    assert crossings >= (10 if kink_fraction == 1.0 else 1)  # each case exercises the branch switching


def test_log_decrement_against_eigenvalue_single_mode():
    """A nearly uncoupled blade with structural damping: log decrement = lag-mode damping ratio."""
    sys = _system(alpha_m=1e-5, zeta_L=0.05, alpha_f=1.6)
    t, q, _ = ns.simulate(sys, None, 4.0, 0.5, 50.0, n_out=8001)
    zeta, _, _ = ns.log_decrement(t, q[:, 0], 0.5, n_cycles=5)
    lag = linear.modal_analysis(sys.M, sys.C, sys.K).damping_ratio[0]
    assert zeta == pytest.approx(lag, rel=2e-3)
    assert lag == pytest.approx(0.05, rel=1e-3)


# ---------------------------------------------------------------- Euler spring

def test_elastica_first_order_slope():
    p, d = euler.elastica(np.array([0.02, 0.05]))
    np.testing.assert_allclose((p - 1) / d, 0.5, rtol=3e-3)
    assert euler.critical_load(2.0, 1.0, "clamped") == pytest.approx(4 * np.pi**2 * 2.0)


def test_euler_spinup():
    ds = s6.euler_spring(rpm_fraction=[0.5, 0.8, 1.0])
    lag = ds["damping_ratio"].sel(mode="lag")
    M, C, K = rigid_blade_radial.matrices(0.3, 0.3, 0.05, 1.0, 0.7)
    ch2 = labelled_modes(M, C, K, rigid_blade_radial.energy_weights(0.3, 0.3, 0.05, 1.0, 0.7))[0]
    # at full speed every design is the tuned Chapter-2 absorber
    np.testing.assert_allclose(lag.sel(rpm_fraction=1.0), ch2.damping_ratio[0], rtol=1e-3)
    # the fixed column is not buckled at lower speed: the absorber is locked
    assert float(lag.sel(design="euler_fixed_length", rpm_fraction=0.8)) < 1e-3
    assert float(lag.sel(design="linear", rpm_fraction=0.8)) > 0.01
    # variable length below ~2/3 speed: post-buckled slope under m_a Omega^2, static divergence
    assert np.isnan(float(ds["alpha_f"].sel(design="euler_variable_length", rpm_fraction=0.5)))


def test_claims(nonlinear):
    fluid = s6.fluid_elastic([0.3, 0.5, 0.7], 0.3, 0.05, 1.0, s6.default_mu_t(31), s6.default_G(50))
    table = s6.claims(fluid, nonlinear, load_thesis_claims("data/thesis_claims.csv"))
    assert list(table["id"]) == ["S6.fluid_elastic.max_damping", "S6.nonlinear_spring.lag_damping",
                                 "S6.nonlinear_spring.static", "S6.constant_spring.static"]
    by = table.set_index("id")
    # Eq. 6.4 defines the spring by the static displacement: an input, never scored as reproduced
    static = by.loc["S6.nonlinear_spring.static"]
    assert static["status"] == "not covered" and static["computed_value"] == ""
    assert "input" in static["note"]
    # constant tuned spring: a R / nu_zeta^2 by hand, within the claims tolerance of the thesis' 9.9 ft
    const = by.loc["S6.constant_spring.static"]
    assert float(const["computed_value"]) == pytest.approx(A_ABS * RADIUS / NU_ZETA**2, rel=1e-3)
    assert abs(A_ABS * RADIUS / NU_ZETA**2 - 9.9) <= float(const["tolerance"])
    assert const["status"] == "reproduced"
    # the log-decrement row carries the simulated value
    lag = by.loc["S6.nonlinear_spring.lag_damping"]
    want = 100 * float(nonlinear["log_decrement_damping"].sel(case="piecewise"))
    assert float(lag["computed_value"]) == pytest.approx(want, rel=1e-3)
