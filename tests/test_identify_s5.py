"""S5 identifications: the BO-105-type structural root offset (Table 5-3) and the trim inputs (Table 5-2)."""

from dataclasses import replace
from decimal import Decimal
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from rotorabs import rotors
from rotorabs.claims import load_thesis_claims
from rotorabs.datasets import check_conventions
from rotorabs.identify import (
    DIFFERS,
    FITTED,
    REPRODUCED_ON_VALIDATION,
    Identification,
    OverlapError,
    Parameter,
    Targets,
    check_disjoint,
    identify,
    score_validation,
)
from rotorabs.models.blade import trim
from rotorabs.studies import identify_s5_root as root
from rotorabs.studies import identify_s5_trim as trim_id
from rotorabs.studies import s5_modes

CLAIMS = load_thesis_claims(Path(__file__).parents[1] / "data" / "thesis_claims.csv")
TABLE = root.cases(CLAIMS)


def _check_units(ds):
    check_conventions(ds)
    cf_units = pytest.importorskip("cf_units")
    for var in {**ds.coords, **ds.data_vars}.values():
        cf_units.Unit(var.attrs["units"])


# ---- recovery of a known root offset from the model's own (noisy) output


@pytest.mark.parametrize("column, true", [("elastic", 0.055), ("rigid", 0.07)])
def test_recovers_a_known_root_offset_from_noisy_synthetic_targets(column, true):
    rows = TABLE[(TABLE["column"] == column) & (TABLE["alpha_m"] == 0.03)]  # 9 cases, every a and zeta_a
    model = root.model(rows)
    clean = model(np.array([[true]]))[0]
    sigma = 1e-3  # 0.1 points of damping
    noisy = clean + sigma * np.random.default_rng(5).standard_normal(clean.size)
    result = identify(model, Targets(tuple(rows["id"]), noisy, sigma), [root.ROOT_OFFSET], n_starts=2,
                      profile_points=0, absolute_sigma=True)
    assert result.identifiable, result.verdict
    se = float(result.standard_error[0])
    assert 0 < se < 0.01
    assert abs(float(result.estimate[0]) - true) < 3 * se
    # the rigid path goes through the first lag frequency alone: nu_L1 rises with the root offset
    nu = root.lag_frequency([0.0, true])
    assert nu[1] > nu[0]


def test_model_matches_a_rotor_file_with_that_structural_root():
    """The identification's batched model and a variant rotor file through table_5_3_elastic agree."""
    r0 = 0.042
    elastic = TABLE[TABLE["column"] == "elastic"]
    predicted = root.model(elastic)(np.array([[r0]]))[0]
    variant = root.rotor_variant(r0)
    assert variant.value("structural_root") == r0 and rotors.load("bo105").value("structural_root") == 0.0
    ds = s5_modes.table_5_3_elastic(rotor=variant)
    at = {k: xr.DataArray(elastic[k].to_numpy(), dims="case") for k in ("a", "zeta_a", "alpha_m")}
    expected = ds["lag_damping_ratio"].sel(at, method="nearest").values
    np.testing.assert_allclose(predicted, expected, rtol=1e-9)
    assert float(ds["nu_lag"]) == pytest.approx(root.lag_frequency([r0])[0], rel=1e-12)
    # a root sweep on the variant rotor cuts the same uniform blade: it does not depend on the file's own root
    sweep = {"a": (0.3, 0.7), "zeta_a": (0.5,), "alpha_m": (0.03,)}
    on_variant = s5_modes.root_offset_sensitivity([0.0, r0, 0.08], rotor=variant, **sweep)
    on_file = s5_modes.root_offset_sensitivity([0.0, r0, 0.08], **sweep)
    xr.testing.assert_allclose(on_variant, on_file, rtol=1e-12)


# ---- identification and validation sets


@pytest.mark.parametrize("name", sorted(root.SPLITS))
def test_root_splits_are_disjoint(name):
    spec = root.split(TABLE, name)
    check_disjoint(spec)
    assert spec.fitted_ids and spec.validation_ids and not spec.fitted_ids & spec.validation_ids
    rigid = {c for c in TABLE["id"] if c.startswith("S2.")}
    left_out = {"rigid_odd": rigid - spec.fitted_ids, "elastic_odd": rigid, "elastic_even": rigid}.get(name, set())
    assert spec.fitted_ids | spec.validation_ids == set(TABLE["id"]) - left_out
    elastic = TABLE.loc[TABLE["column"] == "elastic", "id"].tolist()
    if name == "elastic_odd":  # the scenario's: odd elastic rows fit, even elastic rows test
        assert spec.fitted_ids == set(elastic[0::2]) and spec.validation_ids == set(elastic[1::2])
    if name == "elastic_even":  # its cross-validation: the same two halves, the other way round
        odd = root.split(TABLE, "elastic_odd")
        assert spec.fitted_ids == odd.validation_ids and spec.validation_ids == odd.fitted_ids
    if name == "rigid":
        assert all(c.startswith("S2.") for c in spec.fitted_ids)
        assert all(c.startswith("S5.table5-3.elastic.") for c in spec.validation_ids)


def test_root_on_the_reconciled_rows_gives_the_reconciled_lag_frequency():
    """Fitted on the rigid rows that identify the reconciled nu_zeta (rotorabs.studies.identify_s2), r0 must
    give the elastic blade that same first lag frequency: two fits through different models (the S2 rigid
    blade at nu_zeta directly; the S5 elastic blade's nu_L1(r0) fed to it) of the same 14 numbers."""
    from rotorabs.studies import identify_s2, s2

    spec = root.split(TABLE, "rigid_odd")
    assert spec.fitted_ids == identify_s2.split(s2.table_5_3_cases(CLAIMS)).fitted_ids
    ds = root.study(CLAIMS, "rigid_odd", n_starts=2, profile_points=0, sigma="tolerance")
    nu = identify_s2.study(CLAIMS, n_starts=2, profile_points=0, sigma="tolerance")
    assert float(ds["lag_frequency_at_estimate"]) == pytest.approx(float(nu["estimate"][0]), abs=2e-5)
    assert set(ds["claim"].values) == spec.fitted_ids | spec.validation_ids


def test_all_s5_identifications_together_are_disjoint():
    """r0 and the trim inputs used in one reconciled scenario: no claim fits one and validates another."""
    r0, tr = root.split(TABLE, root.SCENARIO_SPLIT), trim_id.bo105_split()
    combined = Identification(fitted={**r0.fitted, **tr.fitted}, validation={**r0.validation, **tr.validation})
    assert not combined.fitted_ids & combined.validation_ids
    assert {"S5.table5-2.alpha_s", "S5.table5-2.theta_tr"} == tr.fitted_ids
    with pytest.raises(OverlapError):
        Identification(fitted={**r0.fitted, **tr.fitted},
                       validation={**r0.validation, "flat_plate": ("S5.table5-2.alpha_s",)})


def _tolerance_by_hand(printed):
    """5 % of the value or half a unit of its last printed digit."""
    decimals = -Decimal(printed).as_tuple().exponent
    return max(0.05 * abs(float(printed)), 0.5 * 10.0 ** -decimals)


def test_validation_counts_on_a_constructed_case():
    spec = root.split(TABLE, "rigid")
    printed = dict(zip(TABLE["id"], TABLE["printed"]))
    validation = sorted(spec.validation_ids)
    inside = set(validation[:11])  # predicted within 0.9 tolerance of the thesis, the rest 1.2 tolerances off
    predicted = {c: float(v) + (0.9 if c in inside else -1.2) * _tolerance_by_hand(v) for c, v in printed.items()}
    scores = score_validation(spec, printed, predicted).set_index("id")
    assert (scores["status"] == REPRODUCED_ON_VALIDATION).sum() == 11
    assert (scores["status"] == DIFFERS).sum() == 27 - 11
    assert set(scores.index[scores["status"] == FITTED]) == spec.fitted_ids


# ---- the thesis identification of r0 (rigid split)


@pytest.fixture(scope="module")
def identified():
    return root.study(CLAIMS, n_starts=2, profile_points=7)


def test_root_offset_study(identified):
    ds = identified
    _check_units(ds)
    r0, se = float(ds["estimate"].item()), float(ds["standard_error"].item())
    assert root.ROOT_OFFSET.lower < r0 < root.ROOT_OFFSET.upper and 0 < se < 0.01
    assert set(ds["target"].values) == root.split(TABLE, "rigid").fitted_ids
    # the claim counts are the statuses of the claim rows, recomputed from the scored differences
    validation = ds["role"].values == "validation"
    within = np.abs(ds["difference"].values) <= ds["tolerance"].values + 1e-14
    assert int(ds["n_validation"]) == validation.sum() == 27
    assert int(ds["n_reproduced_on_validation"]) == int((within & validation).sum())
    assert set(ds["status"].values[validation]) <= {REPRODUCED_ON_VALIDATION, DIFFERS}
    # predictions at the estimate are the elastic model of a rotor file with that root
    elastic = ds["column"].values == "elastic"
    again = root.model(TABLE[TABLE["column"] == "elastic"])(np.array([[r0]]))[0]
    np.testing.assert_allclose(ds["predicted_lag_damping_ratio"].values[elastic], again, rtol=1e-10)
    assert float(ds["lag_frequency_at_estimate"]) == pytest.approx(root.lag_frequency([r0])[0], rel=1e-12)
    frame = root.validation_frame(ds)
    assert len(frame) == 54 and set(frame["role"]) == {"fitted", "validation"}


def test_tolerance_weighted_root_is_the_minimum_of_a_dense_scan():
    """The scenario's r0 (odd elastic rows, tolerance weights) minimises chi2: a 121-point scan of r0 over the
    bounds (one batched model call, no optimiser) and a local refinement around its best point agree with it."""
    spec = root.split(TABLE, root.SCENARIO_SPLIT)
    fitted = TABLE[TABLE["id"].isin(spec.fitted_ids)]
    targets = Targets.from_printed(fitted["id"], fitted["printed"], scale=0.01, sigma="tolerance")
    model = root.model(fitted)
    def chi2(r0):
        return (((model(r0[:, None]) - targets.values) / targets.sigma) ** 2).sum(axis=1)
    coarse = np.linspace(root.ROOT_OFFSET.lower, root.ROOT_OFFSET.upper, 121)
    best = coarse[np.argmin(chi2(coarse))]
    fine = np.linspace(best - coarse[1], best + coarse[1], 81)
    ds = root.study(CLAIMS, root.SCENARIO_SPLIT, n_starts=2, profile_points=0, sigma="tolerance")
    assert float(ds["estimate"][0]) == pytest.approx(fine[np.argmin(chi2(fine))], abs=fine[1] - fine[0])
    assert ds.attrs["sigma_model"] == "tolerance"


# ---- the trim inputs


def test_tail_rotor_collective_inverts_the_thrust():
    vehicle = trim.Vehicle.from_rotor(rotors.load("bo105"))
    for theta in np.radians([2.0, 5.0, 9.0]):
        thrust = trim.tail_rotor_thrust(theta, 0.35, vehicle)
        assert trim_id._collective_for_thrust(thrust, 0.35, vehicle) == pytest.approx(theta, abs=1e-10)
    # a larger thrust factor needs less collective for the same thrust
    thrust = trim.tail_rotor_thrust(np.radians(5.0), 0.35, vehicle)
    stiffer = replace(vehicle, tr_slope=1.2 * vehicle.tr_slope)
    assert trim_id._collective_for_thrust(thrust, 0.35, stiffer) < np.radians(5.0)


def test_trim_inputs_recovered_from_a_synthetic_trim_curve():
    """No trim: a made-up smooth curve in f_e/A; f_e/A from alpha_s, then the factor from theta_tr."""
    vehicle = trim.Vehicle.from_rotor(rotors.load("bo105"))
    grid = np.linspace(trim_id.FLAT_PLATE.lower, trim_id.FLAT_PLATE.upper, 6)
    values = np.zeros((grid.size, 6))
    values[:, 3] = 1.0 + 300.0 * grid + 2000.0 * grid**2  # alpha_s, deg
    thrust = 0.0005 + 0.02 * grid
    alpha_model, tail_model = trim_id.bo105_models((grid, values, thrust), 0.35, vehicle)
    fe_true, kappa_true, sigma = 0.017, 1.1, 0.01
    rng = np.random.default_rng(3)
    alpha = alpha_model(np.array([[fe_true]]))[0] + sigma * rng.standard_normal(1)
    fit = identify(alpha_model, Targets(("alpha_s",), alpha, sigma), [trim_id.FLAT_PLATE], n_starts=2,
                   profile_points=0, absolute_sigma=True)
    assert fit.identifiable and abs(fit.estimate[0] - fe_true) < 3 * fit.standard_error[0]
    tail = tail_model(fe_true)
    theta = tail(np.array([[kappa_true]]))[0] + sigma * rng.standard_normal(1)
    fit = identify(tail, Targets(("theta_tr",), theta, sigma), [trim_id.TAIL_FACTOR], n_starts=2,
                   profile_points=0, absolute_sigma=True)
    assert fit.identifiable and abs(fit.estimate[0] - kappa_true) < 3 * fit.standard_error[0]
    # a target beyond what the bounds allow is flagged, not fitted away
    far = tail(np.array([[trim_id.TAIL_FACTOR.upper]]))[0] - 0.5
    fit = identify(tail, Targets(("theta_tr",), far, sigma), [trim_id.TAIL_FACTOR], n_starts=2, profile_points=0)
    assert not fit.identifiable and "upper bound" in fit.verdict


def test_bo105_trim_study():
    ds = trim_id.bo105_study(CLAIMS, n_grid=5, n_starts=2, profile_points=5)
    _check_units(ds)
    roles = dict(zip(ds["claim"].values, ds["role"].values))
    assert {c for c, r in roles.items() if r == "fitted"} == trim_id.bo105_split().fitted_ids
    assert np.all(np.abs(ds["surrogate_error"].values) < 0.02)  # interpolated curve vs full trim, deg
    assert float(ds["max_trim_residual"]) < 1e-8
    lo, hi = sorted(ds["theta_tr_reachable"].values)
    assert lo < hi
    # the fitted factor either reproduces theta_tr or sits on a bound with theta_tr outside the reachable range
    tr = float(ds["thesis"].sel(claim="S5.table5-2.theta_tr"))
    if int(ds["tail_factor_at_bound"]):
        assert not lo <= tr <= hi and "bound" in ds.attrs["tail_factor_verdict"]
    else:
        assert lo <= tr <= hi
    frame = trim_id.bo105_validation_frame(ds)
    assert len(frame) == 6 and frame["status"].isin([FITTED, REPRODUCED_ON_VALIDATION, DIFFERS]).all()


def test_parameters_bounds_are_stated():
    for p in (root.ROOT_OFFSET, trim_id.FLAT_PLATE, trim_id.TAIL_FACTOR, trim_id.HART1_WEIGHT):
        assert isinstance(p, Parameter) and p.lower < p.upper
    assert trim_id.FLAT_PLATE.lower < trim.FLAT_PLATE_AREA < trim_id.FLAT_PLATE.upper
