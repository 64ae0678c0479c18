"""Issue #13: identification of the S3 and S4 inputs, the S6 and S7 thesis inconsistencies."""

from pathlib import Path

import numpy as np
import pytest

from rotorabs import rotors
from rotorabs.claims import load_thesis_claims
from rotorabs.datasets import check_conventions
from rotorabs.identify import FITTED, Identification, OverlapError, Parameter, Targets, check_disjoint, identify
from rotorabs.models import nonlinear_spring as ns
from rotorabs.studies import identify_s3, identify_s4, identify_s6_s7, s6

CLAIMS = load_thesis_claims(Path(__file__).parents[1] / "data" / "thesis_claims.csv")


# ---- disjoint fitted and validation sets


def test_split_sets_are_disjoint_and_cover_the_claims():
    spec = identify_s3.split()
    check_disjoint(spec)
    assert spec.fitted_ids == {"S3.alpha_f.at_540rpm", "S3.alpha_f.at_830rpm"}
    assert spec.validation_ids == {"S3.cases_stabilized", "S3.unstabilized_case"}
    for name in identify_s4.CANDIDATES:
        s = identify_s4.split(name)
        check_disjoint(s)
        assert s.fitted_ids | s.validation_ids == set(identify_s4.CLAIM_IDS)
        assert not s.fitted_ids & s.validation_ids
    with pytest.raises(OverlapError):  # the check can fail: a fitted claim reused for validation
        Identification(fitted={"e": ("S4.chordwise_max.a=0.5",)},
                       validation={"e": ("S4.chordwise_max.a=0.5", "S4.chordwise_max.a=0.3")})


# ---- S3: Eq. 3.84 by hand, recovery from synthetic alpha_f, the exact solution


def _alpha_f_by_hand(w0_hz, s_star, rpm, tuning_rpm=750.0):
    """Eq. 3.84 written out from the AFDD rotor file's e and R (independent of the package's code)."""
    e = 0.0851 / (0.811 - 0.0851)
    w0 = 2 * np.pi * w0_hz
    W, Wt = np.asarray(rpm) * np.pi / 30, tuning_rpm * np.pi / 30
    ka = w0**2 + e * s_star * Wt**2 + Wt**2
    return np.sqrt((ka - W**2) / (w0**2 + e * s_star * W**2))


def test_s3_alpha_f_model_is_eq_3_84():
    model = identify_s3.alpha_f_model(free=("lag_frequency_factor", "s_beta_star"))
    got = model(np.array([[1.0, 1.5], [1.2, 1.1]]))
    rpm = np.array(identify_s3.TARGET_RPM)
    np.testing.assert_allclose(got[0], _alpha_f_by_hand(6.70, 1.5, rpm), rtol=1e-10)
    np.testing.assert_allclose(got[1], _alpha_f_by_hand(6.70 * 1.2, 1.1, rpm), rtol=1e-10)


def test_s3_recovers_a_known_lag_frequency_from_noisy_alpha_f():
    rpm = (540.0, 640.0, 830.0, 900.0)
    true = 1.15
    clean = _alpha_f_by_hand(6.70 * true, 1.5, rpm)
    sigma = 0.003
    noisy = clean + sigma * np.random.default_rng(3).standard_normal(clean.size)
    model = identify_s3.alpha_f_model(rpm=rpm, free=("lag_frequency_factor",))
    result = identify(model, Targets(tuple(f"r{r:g}" for r in rpm), noisy, sigma),
                      [identify_s3.LAG_FREQUENCY_FACTOR], n_starts=4, profile_points=0, absolute_sigma=True)
    assert result.identifiable, result.verdict
    assert abs(result.estimate[0] - true) < 3 * result.standard_error[0]
    assert result.standard_error[0] < 0.05


def test_s3_exact_solution_solves_both_statements_and_needs_a_negative_first_moment():
    sol = identify_s3.exact_solution()
    e = 0.0851 / (0.811 - 0.0851)
    w0 = np.sqrt(sol["omega_zeta0_squared"])
    W, Wt = np.array([540.0, 830.0]) * np.pi / 30, 750 * np.pi / 30
    b = sol["e_s_star"]
    alpha = np.sqrt((w0**2 + (1 + b) * Wt**2 - W**2) / (w0**2 + b * W**2))
    np.testing.assert_allclose(alpha, [1.5, 0.5], rtol=1e-9)
    assert b < 0 < e  # no blade with its mass between hinge and tip (S* >= 1)
    assert sol["s_beta_star"] == pytest.approx(b / e)


def test_s3_alpha_f_counterexample_explains_only_an_impossible_pair():
    """The thesis' pair needs S* < 1 and is explained; a pair the model itself produces (at S* = 1.5 and a
    10 % stiffer blade) is not: its claims are reproduced or, moved out of tolerance, differ."""
    ds = identify_s3.alpha_f_counterexample(CLAIMS)
    check_conventions(ds)
    assert float(ds["required_s_beta_star"]) < float(ds["minimum_s_beta_star"]) == 1.0
    assert list(ds["status"].values) == ["explained: thesis inconsistency"] * 2
    assert (np.abs(ds["model_value"] - ds["thesis_value"]) > ds["tolerance"]).all()  # as stated, both differ
    model = identify_s3.alpha_f_model(free=("lag_frequency_factor",))
    own = model(np.array([[1.1]]))[0]
    joint = identify_s3.exact_solution(alpha_f=own)
    assert joint["s_beta_star"] == pytest.approx(identify_s3.DEFAULT_S_BETA_STAR, rel=1e-9)  # a real blade
    frame = CLAIMS.copy()
    for cid, value in zip(identify_s3.FITTED_IDS, (own[0], 1.05 * own[1])):
        frame.loc[frame["id"] == cid, "thesis_value"] = f"{value:.4f}"
    consistent = identify_s3.alpha_f_counterexample(frame)
    assert float(consistent["required_s_beta_star"]) >= 1.0
    assert "explained: thesis inconsistency" not in set(consistent["status"].values)


@pytest.fixture(scope="module")
def s3_one_parameter():
    return identify_s3.study(CLAIMS, free=("lag_frequency_factor",), n_starts=2, profile_points=0,
                             rpm=np.linspace(400.0, 1000.0, 121))


def test_s3_study_dataset(s3_one_parameter):
    ds = s3_one_parameter
    check_conventions(ds)
    roles = dict(zip(ds["claim"].values, ds["role"].values))
    assert {c for c, r in roles.items() if r == "fitted"} == set(ds["target"].values)
    assert set(ds["status"].values[ds["role"].values == "fitted"]) == {FITTED}
    assert ds.sizes["case"] == 18
    assert int(ds["cases_stabilized"]) == int(ds["case_instability_removed"].sum())
    # the estimate is inside the bounds and the dataset's Hz value is the factor times 6.70 Hz
    f = float(ds["estimate"].item())
    assert identify_s3.LAG_FREQUENCY_FACTOR.lower < f < identify_s3.LAG_FREQUENCY_FACTOR.upper
    assert float(ds["lag_frequency_nonrotating"]) == pytest.approx(6.70 * f)
    assert float(ds["s_beta_star_used"]) == 1.5
    frame = identify_s3.validation_frame(ds)
    assert list(frame["claim"]) == list(ds["claim"].values)


# ---- S4: recovery of a known hinge offset, the split


def test_s4_recovers_a_known_hinge_offset_from_noisy_maxima():
    true = 0.02
    model = identify_s4.maxima_model("e", n_alpha_f=301)
    clean = model(np.array([[true]]))[0]
    sigma = 2e-4
    noisy = clean + sigma * np.random.default_rng(4).standard_normal(clean.size)
    result = identify(model, Targets(("a3", "a5", "a7"), noisy, sigma), [Parameter("e", 0.0, 0.1)], n_starts=2,
                      profile_points=0, absolute_sigma=True)
    assert result.identifiable, result.verdict
    assert abs(result.estimate[0] - true) < 3 * result.standard_error[0]


def test_s4_peak_refinement_finds_the_vertex_of_a_parabola():
    x = np.linspace(0.5, 1.5, 11)
    y = 2.0 - 3.0 * (x - 0.93) ** 2
    peak, at = identify_s4._peak(y[None], x)
    assert peak[0] == pytest.approx(2.0) and at[0] == pytest.approx(0.93)


def test_s4_study_hinge_offset_only(tmp_path):
    ds = identify_s4.study(CLAIMS, candidates=("e",), n_alpha_f=301, n_starts=2, profile_points=0)
    check_conventions(ds)
    assert ds.attrs["fitted_claims"] == "S4.chordwise_max.a=0.5"
    d = ds.sel(candidate="e")
    k = list(ds["claim"].values).index("S4.chordwise_max.a=0.5")
    # the fitted claim is reproduced by construction and carries the status "fitted"
    assert float(d["predicted_lag_damping_ratio"][k]) == pytest.approx(0.033, abs=1e-4)
    assert str(d["status"].values[k]) == FITTED
    assert 0.0 < float(d["estimate"]) < 0.1 and float(d["standard_error"]) > 0
    # the baseline (e = 0) is not what the thesis prints: the ratio the issue is about
    assert np.all(ds["ratio_thesis_to_baseline"].values < 0.97)


# ---- S6: the log decrement against an independent linear response


def _linear_lag_response(system, k_absorber, t, t_impulse, impulse):
    """Lag angle after an ideal impulse of the linear system with absorber spring ``k_absorber``, by modal
    superposition of the eigen-decomposition (no ODE solver): about the static equilibrium."""
    K = system.with_absorber_stiffness(k_absorber)
    A = np.block([[np.zeros((2, 2)), np.eye(2)], [-np.linalg.solve(system.M, K), -np.linalg.solve(system.M, system.C)]])
    s, V = np.linalg.eig(A)
    y0 = np.concatenate([[0.0, 0.0], np.linalg.solve(system.M, [impulse, 0.0])])
    c = np.linalg.solve(V, y0)
    tau = np.clip(t - t_impulse, 0.0, None)
    return np.real((V[0] * c) @ np.exp(np.outer(s, tau))) * (t >= t_impulse)


@pytest.fixture(scope="module")
def s6_curve():
    return identify_s6_s7.kink_curve(CLAIMS, kink_fractions=(0.5, 1.0, 1.1), t_end=6.5, n_out=2001)


def test_s6_log_decrement_matches_the_linear_eigen_response(s6_curve):
    system, _ = s6.rotor_system("bo105", 0.3, 0.05, 0.3, 0.7)
    H = system.M[0, 0] * system.omega_zeta * np.radians(1.0)
    t = np.linspace(0.0, 6.5, 2001)
    # kink well inboard: the motion stays on the tuned branch, i.e. the constant tuned spring
    tuned = ns.log_decrement(t, _linear_lag_response(system, system.k_a, t, 5.0, H), 5.0, 3)[0]
    curve = s6_curve.sel(kink_fraction=[0.5, 1.1])["log_decrement_damping"].values
    assert curve[0] == pytest.approx(tuned, rel=2e-3)
    assert float(s6_curve["constant_spring_log_decrement_damping"]) == pytest.approx(tuned, rel=2e-3)
    # kink outboard: the stiff branch of Eq. 6.4 alone, a detuned absorber
    k_s = system.m_a * system.Omega**2 * (system.a + 0.017 * system.R) / (0.017 * system.R)
    stiff = ns.log_decrement(t, _linear_lag_response(system, k_s, t, 5.0, H), 5.0, 3)[0]
    assert curve[1] == pytest.approx(stiff, rel=0.05, abs=2e-4)
    # the eigen-analysis of the constant tuned spring, independently
    A = np.block([[np.zeros((2, 2)), np.eye(2)],
                  [-np.linalg.solve(system.M, system.K), -np.linalg.solve(system.M, system.C)]])
    s = np.linalg.eigvals(A)
    zetas = np.sort(-s.real / np.abs(s))[::2]
    computed = [float(s6_curve["eigen_lag_damping"]), float(s6_curve["eigen_absorber_damping"])]
    np.testing.assert_allclose(np.sort(computed), zetas, rtol=1e-9)


def test_s6_printed_kink_is_the_inconsistency(s6_curve):
    ds = s6_curve
    check_conventions(ds)
    at_kink = float(ds["log_decrement_damping"].sel(kink_fraction=1.0))
    assert at_kink == pytest.approx(float(ds["printed_kink_damping"]))
    assert at_kink < 0.06 < 0.11 < float(ds["constant_spring_log_decrement_damping"])
    # inboard kink: damping as claimed but the static offset far from the printed 0.017 R
    assert float(ds["static_equilibrium"].sel(kink_fraction=0.5)) > 3 * 0.017
    assert float(ds["static_equilibrium"].sel(kink_fraction=1.0)) == pytest.approx(0.017)
    assert not ds["reproduces_both"].values.any()
    assert str(ds["status"].values[0]) == identify_s6_s7.EXPLAINED


# ---- S7: Eq. 7.1 by hand for both damper constants


def test_s7_energy_by_hand_for_both_damper_constants():
    ds = identify_s6_s7.damper_constant_alternatives(CLAIMS, simulate=True)
    check_conventions(ds)
    bo = rotors.load("bo105")
    m, R, Om = (float(bo.value(k)) for k in ("mass_per_length", "radius", "rotor_speed"))
    m_a = 0.05 * m * R
    omega_a = 1.0 * 0.7 * Om
    c_abs, c_rot = 2 * 0.3 * m_a * omega_a, 2 * 0.3 * m_a * Om
    np.testing.assert_allclose(ds["damper_constant"].values, [c_abs, c_rot, c_rot], rtol=1e-12)
    X = ds["absorber_amplitude"].values
    np.testing.assert_allclose(ds["energy_per_cycle"].values,
                               [np.pi * c_abs * Om * X[0] ** 2, np.pi * c_rot * Om * X[1] ** 2,
                                np.pi * c_rot * Om * X[0] ** 2], rtol=1e-12)
    # the two self-consistent variants against the damper work of the time integration
    sim = ds["energy_per_cycle_simulated"].values
    np.testing.assert_allclose(sim[:2], ds["energy_per_cycle"].values[:2], rtol=1e-3)
    assert np.isnan(sim[2])
    # only the mixed evaluation reaches the thesis' ~120 ft-lb
    e = ds["energy_per_cycle"].values
    assert abs(e[2] - 120) < 6 and abs(e[0] - 120) > 30 and abs(e[1] - 120) > 30
    np.testing.assert_allclose(ds["power"].values, e * 6.6 * 1.3558179483314004, rtol=1e-12)
    assert list(ds["status"].values) == [identify_s6_s7.EXPLAINED, identify_s6_s7.DEPENDENT]
    frame = identify_s6_s7.validation_frame(damper=ds)
    assert list(frame["claim"]) == ["S7.energy_per_cycle", "S7.power"]


def test_constant_spring_counterexample_explains_the_statement_the_balance_misses():
    """The balance x = a R / nu^2 (by hand, R = 16.2 ft) gives Section 6.2.1's 9.9 ft; Section 5.8.1.2's 5 ft of
    the same quantity is then a thesis inconsistency; with a consistent pair neither is explained."""
    ds = identify_s6_s7.constant_spring_counterexample(CLAIMS)
    check_conventions(ds)
    assert float(ds["model_value"][0]) == pytest.approx(0.3 * 16.2 / 0.7**2, rel=1e-12)
    assert list(ds["status"].values) == ["explained: thesis inconsistency", "reproduced"]
    assert float(ds["lag_frequency_for_statement"][0]) == pytest.approx(np.sqrt(0.3 * 16.2 / 5.0), rel=1e-12)
    consistent = CLAIMS.copy()
    consistent.loc[consistent["id"] == identify_s6_s7.CONSTANT_SPRING_CLAIMS[0], "thesis_value"] = "9.9"
    assert set(identify_s6_s7.constant_spring_counterexample(consistent)["status"].values) == {"reproduced"}
