"""The HART I tail-rotor thrust counter-example (rotorabs.studies.identify_s5_hart1): the power terms
against their closed forms, the bound and the status it gives the Table 5-4 claim."""

import math
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from rotorabs.claims import load_thesis_claims
from rotorabs.datasets import check_conventions
from rotorabs.scenarios import THESIS_INCONSISTENCY
from rotorabs.studies import identify_s5_hart1 as hart
from rotorabs.studies.s5_response import LBF

CLAIMS = load_thesis_claims(Path(__file__).parents[1] / "data" / "thesis_claims.csv")
TRIM = xr.Dataset({"tail_rotor_thrust": ((), 79.7, {"units": "lbf"})})


def test_power_terms_are_their_closed_forms():
    w, alpha, mu, radius, omega, sigma, cd0 = 3000.0, 5.0, 0.35, 2.0, 109.0, 0.08, 0.0095
    parasite, induced, profile = hart.shaft_power(w, alpha, mu, radius, omega, sigma, cd0, 1.15, 1.0, density=1.225)
    speed, area = 0.35 * 218.0, math.pi * 4.0
    assert parasite == pytest.approx(w * math.tan(math.radians(5.0)) * speed, rel=1e-12)
    thrust = w / math.cos(math.radians(5.0))
    assert induced == pytest.approx(1.15 * thrust**2 / (2 * 1.225 * area * speed), rel=1e-12)
    assert profile == pytest.approx(0.08 * 0.0095 / 8 * (1 + 4.65 * 0.35**2) * 1.225 * area * 218.0**3, rel=1e-12)
    # no tilt, no parasite power; the induced term goes as the square of the weight, the profile term not at all
    level = hart.shaft_power(np.array([1000.0, 2000.0]), 0.0, mu, radius, omega, sigma, cd0, 1.0, 1.0)
    assert np.all(level[0] == 0.0)
    assert level[1][1] / level[1][0] == pytest.approx(4.0, rel=1e-12) and level[2] == pytest.approx(profile)


def test_the_thesis_thrust_exceeds_the_largest_bound():
    ds = hart.tail_thrust_counterexample(CLAIMS, TRIM)
    check_conventions(ds)
    thrust = ds["tail_rotor_thrust"]
    assert float(ds["bound_value"][0]) == float(thrust.max())
    # the bound grows with the weight and with the factors
    assert np.all(np.diff(thrust.values, axis=0) > 0) and np.all(thrust.sel(case="upper") > thrust.sel(case="nominal"))
    # torque balance: thrust x arm x Omega is the shaft power (lbf -> N)
    np.testing.assert_allclose(thrust.values * LBF * float(ds["tail_arm"]) * 109.0, ds["shaft_power"].values,
                               rtol=1e-12)
    assert float(ds["power_for_thesis_thrust"]) == pytest.approx(220 * LBF * float(ds["tail_arm"]) * 109.0)
    assert float(ds["tail_arm"]) == pytest.approx(2.4)  # 1.2 R of the BO-105 fractions, R = 2 m
    assert str(ds["status"].values[0]) == THESIS_INCONSISTENCY
    assert float(ds["trim_model_tail_rotor_thrust"]) == 79.7


def test_a_thrust_within_the_bound_is_not_explained():
    low = CLAIMS.copy()
    low.loc[low["id"] == hart.CLAIM, "thesis_value"] = "60"
    assert str(hart.tail_thrust_counterexample(low, TRIM)["status"].values[0]) == "differs"


def test_weights_outside_the_vehicle_bounds_are_refused():
    with pytest.raises(ValueError, match="within the notional vehicle's bounds"):
        hart.tail_thrust_counterexample(CLAIMS, TRIM, weights_n=(1500.0, 3300.0))


# ---------------------------------------------------------------- the collective against the thrust it gives

def _with(claims, values):
    """The thesis claims with the printed values of ``values`` (claim id -> printed value) replaced."""
    out = claims.copy()
    for key, value in values.items():
        assert (out["id"] == key).sum() == 1, key
        out.loc[out["id"] == key, "thesis_value"] = value
    return out


def test_the_solved_collective_lifts_the_weight_and_grows_with_it():
    setup = hart.s5_response.RotorSetup("hart1", 10, 8, reference="bo105")
    thrust = 2500.0 / LBF
    theta, induced = hart.collective_for_thrust(setup, (2.3, -6.45), 5.0, thrust)
    # independently: the rotor at that collective, with its inflow, gives the thrust asked for
    controls = hart.aero.Controls(*np.radians([theta, 2.3, -6.45]))
    flight = setup.baseline.flight(hart.MU, math.radians(5.0), induced)
    response = setup.baseline.respond(controls, flight)
    assert float(setup.baseline.hub(response, controls, flight)[0][2]) * setup.disk == pytest.approx(thrust, rel=1e-8)
    lower, _ = hart.collective_for_thrust(setup, (2.3, -6.45), 5.0, 0.8 * thrust)
    assert lower < theta


def test_the_thesis_collective_is_below_what_the_lightest_vehicle_needs():
    ds = hart.collective_counterexample(CLAIMS, n_elements=10, weights_n=(2000.0, 3300.0))
    check_conventions(ds)
    assert float(ds["bound_value"][0]) == float(ds["collective"].sel(weight=2000.0))
    assert float(ds["collective"][1]) > float(ds["collective"][0])
    # the same calculation reproduces the collective of Table 5-2 (9.7 deg, tolerance 0.485)
    assert abs(float(ds["validation_collective"]) - 9.7) <= 0.485
    assert str(ds["validation_status"].values) == "reproduced"
    assert float(ds["thesis_value"][0]) == 6.0 and float(ds["bound_value"][0]) > 6.0 + float(ds["tolerance"][0])
    assert str(ds["status"].values[0]) == THESIS_INCONSISTENCY


def test_a_collective_within_the_bound_or_an_unvalidated_calculation_explains_nothing():
    near = hart.collective_counterexample(_with(CLAIMS, {"S5.table5-4.theta_75": "6.5"}), n_elements=10,
                                          weights_n=(2000.0,))
    assert str(near["status"].values[0]) == "differs"
    unvalidated = hart.collective_counterexample(_with(CLAIMS, {"S5.table5-2.theta_75": "12.0"}), n_elements=10,
                                                 weights_n=(2000.0,))
    assert str(unvalidated["validation_status"].values) == "differs"
    assert str(unvalidated["status"].values[0]) == "differs"
