"""rotorabs.identify: recovery, non-identifiability, bounds, covariance, disjoint claim sets; the S2 worked example."""

from pathlib import Path

import numpy as np
import pytest

from rotorabs import linear
from rotorabs.claims import load_thesis_claims
from rotorabs.datasets import check_conventions, open_dataset, write_netcdf
from rotorabs.identify import (
    DIFFERS,
    FITTED,
    REPRODUCED_ON_VALIDATION,
    Identification,
    OverlapError,
    Parameter,
    Targets,
    batched,
    chi2_quantile,
    chi2_survival,
    identify,
    rounding_sigma,
    score_validation,
    tolerance_sigma,
)
from rotorabs.models import rigid_blade_radial
from rotorabs.studies import identify_s2, s2

CLAIMS = load_thesis_claims(Path(__file__).parents[1] / "data" / "thesis_claims.csv")
X = np.linspace(0.5, 2.0, 10)


def _names(n):
    return tuple(f"y{i}" for i in range(n))


def _check_units(ds):
    check_conventions(ds)
    cf_units = pytest.importorskip("cf_units")
    for var in {**ds.coords, **ds.data_vars}.values():
        cf_units.Unit(var.attrs["units"])


# ---- (1) recovery of known inputs of a rigid blade with radial absorber

AF = np.array([0.8, 0.9, 1.1, 1.25])  # absorber tuning of four "tests", a = 0.5


def _rigid_blade(theta):
    """Both modes' frequency (/rev) and damping ratio at each AF for (nu_zeta, alpha_m, zeta_a) rows."""
    nu, alpha_m, zeta_a = (theta[:, i:i + 1] for i in range(3))
    modes = linear.modal_analysis(*rigid_blade_radial.matrices(0.5, zeta_a, alpha_m, AF, nu))
    return np.concatenate([modes.frequency.reshape(len(theta), -1), modes.damping_ratio.reshape(len(theta), -1)], 1)


def test_recovers_rigid_blade_inputs_within_the_reported_uncertainty():
    true = np.array([0.7, 0.03, 0.3])
    clean = _rigid_blade(true[None])[0]
    sigma = 2e-3
    noisy = clean + sigma * np.random.default_rng(1).standard_normal(clean.size)
    params = [Parameter("nu_zeta", 0.6, 0.85), Parameter("alpha_m", 0.005, 0.08), Parameter("zeta_a", 0.1, 0.8)]
    result = identify(_rigid_blade, Targets(_names(clean.size), noisy, sigma), params, n_starts=8, profile_points=5,
                      absolute_sigma=True)
    assert result.identifiable, result.verdict
    assert np.all(np.isfinite(result.standard_error)) and np.all(result.standard_error > 0)
    assert np.all(np.abs(result.estimate - true) < 3 * result.standard_error)
    np.testing.assert_allclose(result.correlation.diagonal(), 1.0)
    # the profile's minimum over each grid is where the others are refitted: never below the best fit
    assert np.all(result.profile_delta_chi2 > -1e-6)
    ds = result.to_dataset()
    _check_units(ds)
    assert set(ds.dims) >= {"parameter", "target", "start", "profile_point"}
    assert ds.attrs["verdict"] == "identifiable"


# ---- (2) non-identifiability


def test_product_model_is_not_identifiable_and_names_the_flat_direction():
    def product(theta):
        return theta[:, :1] * theta[:, 1:2] * X

    clean = product(np.array([[1.5, 2.0]]))[0]
    params = [Parameter("p1", 0.5, 3.0), Parameter("p2", 0.5, 3.0)]
    result = identify(product, Targets(_names(X.size), clean, 0.01), params, profile_points=5)
    assert not result.identifiable
    assert "near-flat direction" in result.verdict and "p1" in result.verdict and "p2" in result.verdict
    # only p1 p2 is seen: the flat direction keeps it constant, d(p1 p2) = p2 dp1 + p1 dp2 = 0
    flat = result.singular_vectors[-1] * np.array([2.5, 2.5])  # back from bound widths to parameter units
    p1, p2 = result.estimate
    assert abs(p2 * flat[0] + p1 * flat[1]) < 1e-6 * np.linalg.norm(flat)
    assert np.all(result.standard_error > 2.5)  # each alone is uncertain by more than its bound range
    assert result.minima.shape[0] > 1  # the multistart lands at many points of the valley


def test_a_parameter_the_model_ignores_is_the_flat_direction():
    def ignores_p2(theta):
        return theta[:, :1] * X + 0.0 * theta[:, 1:2]

    params = [Parameter("p1", 0.0, 2.0), Parameter("p2", 0.0, 2.0)]
    result = identify(ignores_p2, Targets(_names(X.size), 0.7 * X, 0.01), params, n_starts=4, profile_points=0)
    assert "near-flat direction +1.000 p2 (in bound widths)" in result.verdict
    assert np.isinf(result.condition_number) and np.all(np.isinf(result.standard_error))


def test_symmetric_model_two_minima_found_by_multistart():
    def symmetric(theta):  # one vector at a time: exercises batched()
        p, q = theta
        return p**2 * X + q * X**2

    model = batched(symmetric)
    clean = model(np.array([[0.8, 0.3]]))[0]
    params = [Parameter("p", -2.0, 2.0), Parameter("q", -1.0, 1.0)]
    result = identify(model, Targets(_names(X.size), clean, 0.01), params, n_starts=16, sampler="sobol",
                      profile_points=21)
    assert not result.identifiable
    assert "2 distinct minima" in result.verdict
    np.testing.assert_allclose(np.sort(result.minima[:, 0]), [-0.8, 0.8], atol=1e-5)
    np.testing.assert_allclose(result.minima[:, 1], 0.3, atol=1e-5)
    # each minimum is well determined locally: the flat-direction rule does not fire
    assert "flat" not in result.verdict and np.all(np.isfinite(result.standard_error))
    # the profile of p dips to the best cost at both -0.8 and +0.8 and rises between them
    values, dchi2 = result.profile_values[0], result.profile_delta_chi2[0]
    at = [int(np.argmin(np.abs(values - v))) for v in (-0.8, 0.0, 0.8)]
    assert dchi2[at[0]] < 1e-6 and dchi2[at[2]] < 1e-6 and dchi2[at[1]] > 100


def test_data_too_uncertain_for_the_bounds_leave_a_poorly_constrained_direction():
    def line(theta):
        return theta[:, :1] * X + theta[:, 1:2]

    params = [Parameter("slope", -2.0, 2.0), Parameter("offset", 0.0, 1.0)]
    result = identify(line, Targets(_names(X.size), 0.8 * X + 0.5, 10.0), params, n_starts=4, profile_points=0)
    assert "poorly constrained direction" in result.verdict and "flat" not in result.verdict
    assert result.covariance_scale == 1.0 and "consistent with" in result.goodness_of_fit  # exact data


# ---- (3) a parameter on its bound


def test_parameter_on_its_bound_is_flagged():
    def line(theta):
        return theta[:, :1] * X + theta[:, 1:2]

    clean = line(np.array([[0.8, 1.5]]))[0]  # the offset's true value is outside its bounds
    params = [Parameter("slope", -2.0, 2.0), Parameter("offset", 0.0, 1.0)]
    result = identify(line, Targets(_names(X.size), clean, 0.01), params, profile_points=0)
    assert list(result.at_bound) == [False, True]
    assert result.estimate[1] == pytest.approx(1.0)
    assert "offset = 1 on its upper bound" in result.verdict and "slope" not in result.verdict
    # the line cannot pass through the data: chi2/dof > 1 inflates the covariance by it
    assert "larger than" in result.goodness_of_fit
    assert result.covariance_scale == pytest.approx(result.chi2_per_dof)


# ---- (4) covariance against a Monte Carlo of refits

W = np.linspace(0.5, 1.5, 15)


def _oscillator(theta):
    """Receptance magnitude of a damped oscillator, parameters (omega_n, zeta), at W."""
    wn, zeta = theta[:, :1], theta[:, 1:2]
    return 1.0 / np.sqrt((wn**2 - W**2) ** 2 + (2 * zeta * wn * W) ** 2)


def test_covariance_matches_a_monte_carlo_of_refits():
    true = np.array([1.0, 0.1])
    clean = _oscillator(true[None])[0]
    sigma = 0.05 * clean
    params = [Parameter("omega_n", 0.7, 1.3, initial=1.0), Parameter("zeta", 0.02, 0.5, initial=0.1)]
    rng = np.random.default_rng(2)
    targets = [Targets(_names(W.size), clean + sigma * rng.standard_normal(W.size), sigma) for _ in range(301)]
    reported = identify(_oscillator, targets[0], params, n_starts=4, profile_points=0, absolute_sigma=True)
    refits = np.array([identify(_oscillator, t, params, n_starts=1, profile_points=0).estimate for t in targets[1:]])
    mc = np.cov(refits.T)
    np.testing.assert_allclose(np.diag(mc), np.diag(reported.covariance), rtol=0.2)
    mc_corr = mc[0, 1] / np.sqrt(mc[0, 0] * mc[1, 1])
    assert abs(mc_corr - reported.correlation[0, 1]) < 0.1


# ---- (5) identification set / validation set


def test_overlapping_identification_and_validation_sets_raise():
    with pytest.raises(OverlapError, match="c2"):
        Identification(fitted={"nu": ("c1", "c2")}, validation={"nu": ("c2", "c3")})
    with pytest.raises(OverlapError, match="c1"):  # a claim fitting one input cannot validate another
        Identification(fitted={"nu": ("c1",), "zeta": ("c2",)}, validation={"nu": ("c3",), "zeta": ("c1",)})
    with pytest.raises(OverlapError):
        Identification(fitted={"nu": ("c1",)}, validation={"zeta": ("c2",)})
    Identification(fitted={"nu": ("c1",)}, validation={"nu": ("c2",)})


def test_validation_scores():
    spec = Identification(fitted={"nu": ("c1",)}, validation={"nu": ("c2", "c3")})
    printed = {"c1": "10.0", "c2": "10.0", "c3": "10.0"}  # default tolerance: 5 % of 10 = 0.5
    out = score_validation(spec, printed, {"c1": 13.0, "c2": 10.4, "c3": 10.6}).set_index("id")
    assert out.loc["c1", "status"] == FITTED
    assert out.loc["c2", "status"] == REPRODUCED_ON_VALIDATION
    assert out.loc["c3", "status"] == DIFFERS
    assert rounding_sigma("14.1") == pytest.approx(0.05 / np.sqrt(3))
    assert rounding_sigma("3") == pytest.approx(0.5 / np.sqrt(3))
    assert tolerance_sigma("14.1") == pytest.approx(0.705) and tolerance_sigma("0.2") == pytest.approx(0.05)
    assert tolerance_sigma("220") == pytest.approx(11.0) and tolerance_sigma("3") == pytest.approx(0.5)
    targets = Targets.from_printed(["a", "b"], ["14.1", "0.2"], scale=0.01, sigma="tolerance")
    np.testing.assert_allclose(targets.sigma, [0.00705, 0.0005])
    with pytest.raises(ValueError, match="sigma must be one of"):
        Targets.from_printed(["a"], ["1.0"], sigma="relative")


def test_weighted_fit_is_the_minimum_of_a_dense_scan():
    """The S2 identification's estimate minimises chi2 with its sigma model: a 4001-point scan of nu_zeta over
    the bounds (one batched model call, no optimiser) finds the same minimum, for both sigma models."""
    cases = s2.table_5_3_cases(CLAIMS)
    fitted = cases[cases["id"].isin(identify_s2.split(cases).fitted_ids)]
    printed = CLAIMS.set_index("id").loc[fitted["id"], "thesis_value"]
    grid = np.linspace(identify_s2.NU_ZETA.lower, identify_s2.NU_ZETA.upper, 4001)
    predicted = identify_s2.damping_model(fitted)(grid[:, None])
    for sigma in ("tolerance", "rounding"):
        targets = Targets.from_printed(fitted["id"], printed, scale=0.01, sigma=sigma)
        chi2 = (((predicted - targets.values) / targets.sigma) ** 2).sum(axis=1)
        estimate = float(identify_s2.study(CLAIMS, n_starts=2, profile_points=0, sigma=sigma)["estimate"][0])
        assert estimate == pytest.approx(grid[np.argmin(chi2)], abs=grid[1] - grid[0])


# ---- (6) the worked example: nu_zeta of the Table 5-3 rigid column


@pytest.fixture(scope="module")
def worked():
    return identify_s2.study(CLAIMS, n_starts=4, profile_points=11)


def test_s2_split_is_disjoint_and_spans_every_level():
    cases = s2.table_5_3_cases(CLAIMS)
    spec = identify_s2.split(cases)
    assert not spec.fitted_ids & spec.validation_ids
    assert spec.fitted_ids | spec.validation_ids == set(cases["id"])
    assert spec.fitted_ids == set(cases["id"].tolist()[0::2])  # the odd printed rows fit
    for ids in (spec.fitted_ids, spec.validation_ids):
        subset = cases[cases["id"].isin(ids)]
        for k in ("a", "zeta_a", "alpha_m"):
            assert set(subset[k]) == set(cases[k]), k
    other = identify_s2.split(cases, "even")  # the cross-validation: the same halves the other way round
    assert other.fitted_ids == spec.validation_ids and other.validation_ids == spec.fitted_ids
    with pytest.raises(ValueError, match="fold"):
        identify_s2.split(cases, "third")


def test_s2_worked_example(worked, tmp_path):
    fitted = set(worked["target"].values)
    validation = set(worked["claim"].values[worked["role"].values == "validation"])
    assert validation and not validation & fitted
    assert set(worked["claim"].values[worked["status"].values == FITTED]) == fitted
    assert set(worked["status"].values[worked["role"].values == "validation"]) <= {REPRODUCED_ON_VALIDATION, DIFFERS}
    nu, se = float(worked["estimate"].item()), float(worked["standard_error"].item())
    assert identify_s2.NU_ZETA.lower < nu < identify_s2.NU_ZETA.upper
    assert np.isfinite(se) and se > 0
    assert int(worked["at_bound"].item()) == 0
    # sigma is each value's claims tolerance by default (5 % of it, at least 0.05 points), fitted as fractions
    printed = CLAIMS.set_index("id").loc[list(worked["target"].values), "thesis_value"].astype(float).to_numpy()
    np.testing.assert_allclose(worked["sigma"], np.maximum(0.05 * printed, 0.05) / 100)
    np.testing.assert_allclose(worked["target_value"], printed / 100)
    # the predicted values are the S2 Table 5-3 model at the fitted nu_zeta (a dataset of damping ratios)
    cases = s2.table_5_3_cases(CLAIMS)
    table = s2.table_5_3(cases, {"identified": nu})
    assert table["computed"].attrs["units"] == "1"
    np.testing.assert_allclose(worked["predicted_lag_damping_ratio"].values, table["computed"].values[:, 0],
                               rtol=1e-12)
    np.testing.assert_allclose(worked["thesis_lag_damping_ratio"].values, table["thesis"].values, rtol=1e-12)
    _check_units(worked)
    back = open_dataset(write_netcdf(worked, tmp_path / "identify_s2.nc"))
    assert list(back["claim"].values) == list(worked["claim"].values)


def test_chi_square_functions_match_the_closed_form_and_scipy_stats():
    from scipy import stats

    x = np.array([0.1, 1.0, 3.84, 12.0])
    assert np.allclose(chi2_survival(x, 2), np.exp(-x / 2), rtol=1e-13)  # dof 2: exponential
    q = np.array([0.5, 0.9, 0.95, 0.99])
    assert np.allclose(chi2_quantile(q, 2), -2 * np.log1p(-q), rtol=1e-13)
    for dof in (1, 3, 7, 25):
        assert np.allclose(chi2_survival(x, dof), stats.chi2.sf(x, dof), rtol=1e-13)
        assert np.allclose(chi2_quantile(q, dof), stats.chi2.ppf(q, dof), rtol=1e-13)
    assert chi2_quantile(0.95, 1) == pytest.approx(1.959963984540054**2, rel=1e-12)  # z_0.975 squared
