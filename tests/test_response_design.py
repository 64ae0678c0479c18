"""Absorber design on the S5 aeroelastic response (rotorabs.studies.beyond_response_design).

Expected values come from the plain S5 studies (the absorber sweep at alpha_f = 1 through its own absorber
set-up and spanwise force summation, s5_modes.lag_damping), from the dataset's thesis cases filtered by hand,
or from the limits themselves; none is copied from the optimiser's output.
"""

import copy
from pathlib import Path

import numpy as np
import pytest
from drawing import drawn

from rotorabs import config as C
from rotorabs.datasets import check_conventions
from rotorabs.studies import beyond_response_design as rd
from rotorabs.studies import beyond_vibration as bv
from rotorabs.studies import s5_modes
from rotorabs.studies import s5_response as s5

REPO = Path(__file__).resolve().parents[1]
BOUNDS = {"a": (0.3, 0.9), "zeta_a": (0.05, 1.0), "alpha_m": (0.01, 0.05), "alpha_f": (0.8, 1.45)}
CASES = {"a": [0.5, 0.7], "zeta_a": [0.3], "alpha_m": [0.03, 0.05]}


@pytest.fixture(scope="module")
def bo_trim():
    return s5.bo105_baseline_trim()


@pytest.fixture(scope="module")
def run(bo_trim):
    return rd.response_design(bo_trim, bounds=BOUNDS, thesis_cases=CASES, popsize=2, maxiter=3)


def test_quantities_at_tuned_cases_equal_the_s5_sweep_and_modes(bo_trim):
    """alpha_f = 1: hub loads and absorber motion of the S5 absorber sweep, lag damping of s5_modes."""
    population = {"a": np.array([0.5, 0.7]), "zeta_a": np.array([0.3, 0.5]), "alpha_m": np.array([0.05, 0.03]),
                  "alpha_f": np.ones(2)}
    q = rd.quantities(bo_trim)
    index, stroke = q["hub_load_index"](population), q["absorber_stroke"](population)
    lag = q["elastic_lag_damping_ratio"](population)
    radius = float(bv.flight_case(bo_trim).radius)
    for k in range(2):
        a, z, m = (float(population[v][k]) for v in ("a", "zeta_a", "alpha_m"))
        sweep = s5.bo105_absorber_sweep(a=[a], zeta_a=[z], alpha_m=[m], trim=bo_trim).sel(a=a, zeta_a=z, alpha_m=m)
        expected = bv.hub_load_index(sweep["hub_forces"].sel(harmonic=4).values,
                                     sweep["hub_moments"].sel(harmonic=4).values, radius)
        assert index[k] == pytest.approx(float(expected), rel=1e-8)
        assert stroke[k] == pytest.approx(float(np.abs(sweep["absorber_displacement"]).max()), rel=1e-8)
        modes, _ = s5_modes.lag_damping("bo105", a, z, m, 1.0, 6)
        assert lag[k] == pytest.approx(float(modes["lag_damping_ratio"].squeeze()), rel=1e-10)


@pytest.fixture(scope="module")
def front(bo_trim):
    return rd.response_front(bo_trim, bounds=BOUNDS, hub_load_limits=[150.0, 170.0], thesis_cases=CASES, popsize=2,
                             maxiter=2)


def test_the_front_meets_its_limits_and_its_thesis_cases_are_filtered_by_hand(front):
    check_conventions(front)
    stroke_limit = rd.DEFAULT_CONSTRAINTS["absorber_stroke"]["upper"]
    feasible = front["feasible"].values.astype(bool)
    assert feasible.all()
    assert np.all(front["verified_hub_load_index"].values <= front["hub_load_limit"].values * (1 + 1e-9))
    assert np.all(front["verified_absorber_stroke"].values <= stroke_limit * (1 + 1e-9))
    np.testing.assert_allclose(front["elastic_lag_damping_ratio"], front["verified_elastic_lag_damping_ratio"],
                               rtol=1e-9)
    assert np.all(np.diff(front["elastic_lag_damping_ratio"].values) >= 0)  # a looser limit never does worse
    damping, load = front["thesis_elastic_lag_damping_ratio"].values, front["thesis_hub_load_index"].values
    ok = front["thesis_absorber_stroke"].values <= stroke_limit
    dominated = [any(ok[j] and damping[j] >= damping[i] and load[j] <= load[i] and
                     (damping[j] > damping[i] or load[j] < load[i]) for j in range(len(ok))) for i in range(len(ok))]
    np.testing.assert_array_equal(front["thesis_on_front"].values.astype(bool), ok & ~np.array(dominated))
    for limit in front["hub_load_limit"].values:
        within = ok & (load <= limit)
        best = float(front["thesis_best_elastic_lag_damping_ratio"].sel(hub_load_limit=limit))
        assert best == (damping[within].max() if within.any() else best)
        assert within.any() or np.isnan(best)
    table = rd.front_findings(front).set_index("id")
    assert table.loc["beyond.response_front.hub_load_170.optimum", "value"] == pytest.approx(
        float(front["verified_elastic_lag_damping_ratio"].sel(hub_load_limit=170.0)), rel=1e-3)


@pytest.mark.parametrize("kwargs, message", [({"hub_load_limits": [170.0, 150.0]}, "ascend"),
                                             ({"hub_load_limits": [150.0], "constraints": {
                                                 "hub_load_index": {"upper": 160.0}}}, "swept limit")])
def test_the_front_refuses_a_descending_sweep_and_a_hub_load_constraint(bo_trim, kwargs, message):
    with pytest.raises(ValueError, match=message):
        rd.response_front(bo_trim, bounds=BOUNDS, thesis_cases=CASES, **kwargs)


def test_dataset_conventions(run):
    check_conventions(run)
    assert run.sizes == {"thesis_case": 4}
    assert run["hub_load_index"].attrs["units"] == "lbf" and run["absorber_stroke"].attrs["units"] == "1"


def test_the_optimum_meets_the_limits_by_the_plain_study_and_is_no_worse_than_the_thesis(run):
    lag_limit = rd.DEFAULT_CONSTRAINTS["elastic_lag_damping_ratio"]["lower"]
    stroke_limit = rd.DEFAULT_CONSTRAINTS["absorber_stroke"]["upper"]
    assert int(run["feasible"]) == 1
    assert float(run["verified_elastic_lag_damping_ratio"]) >= lag_limit * (1 - 1e-9)
    assert float(run["verified_absorber_stroke"]) <= stroke_limit * (1 + 1e-9)
    for name in ("hub_load_index", "absorber_stroke", "elastic_lag_damping_ratio"):
        assert float(run[name]) == pytest.approx(float(run[f"verified_{name}"]), rel=1e-9)
    ok = (run["thesis_elastic_lag_damping_ratio"] >= lag_limit) & (run["thesis_absorber_stroke"] <= stroke_limit)
    for v, (low, high) in BOUNDS.items():
        ok &= (run[f"thesis_{v}"] >= low) & (run[f"thesis_{v}"] <= high)
    ok = ok.values
    np.testing.assert_array_equal(run["thesis_feasible"].values.astype(bool), ok)
    best = float(run["thesis_hub_load_index"].values[ok].min())
    assert float(run["thesis_best_objective"]) == best
    assert float(run["verified_hub_load_index"]) <= best  # the thesis cases are among the starts
    assert float(run["gain"]) == pytest.approx(best - float(run["verified_hub_load_index"]), rel=1e-12)


def test_baseline_is_the_blade_without_absorber(bo_trim, run):
    sweep = s5.bo105_absorber_sweep(a=[0.5], zeta_a=[0.3], alpha_m=[0.0], trim=bo_trim).isel(a=0, zeta_a=0, alpha_m=0)
    expected = bv.hub_load_index(sweep["hub_forces"].sel(harmonic=4).values,
                                 sweep["hub_moments"].sel(harmonic=4).values, float(bv.flight_case(bo_trim).radius))
    assert float(run["baseline_hub_load_index"]) == pytest.approx(float(expected), rel=1e-10)


def test_findings_state_the_design_and_the_gain(run):
    table = rd.findings(run).set_index("id")
    assert table.loc["beyond.response_design.verified", "value"] == pytest.approx(0.0, abs=1e-9)
    assert table.loc["beyond.response_design.gain", "value"] == pytest.approx(float(run["gain"]), rel=1e-3)
    assert str(run["thesis_best_case"].values) in table.loc["beyond.response_design.thesis_best", "note"]


def test_no_thesis_case_within_the_limits_leaves_the_comparison_empty(bo_trim):
    """An unreachable lag damping: no thesis case qualifies, the least violating one still seeds the search."""
    ds = rd.response_design(bo_trim, bounds=BOUNDS, thesis_cases=CASES, popsize=2, maxiter=1,
                            constraints={"elastic_lag_damping_ratio": {"lower": 0.9}})
    assert not ds["thesis_feasible"].values.any() and int(ds["feasible"]) == 0
    assert str(ds["thesis_best_case"].values) == "" and np.isnan(float(ds["gain"]))
    assert rd.findings(ds).set_index("id").loc["beyond.response_design.thesis_best", "note"] == \
        "no case meets the limits"


def test_no_thesis_case_within_the_bounds_is_refused_without_an_exploring_evolution(bo_trim):
    with pytest.raises(ValueError, match="restarts"):
        rd.response_design(bo_trim, bounds={**BOUNDS, "alpha_f": (1.1, 1.4)}, thesis_cases=CASES, popsize=2,
                           maxiter=1)


@pytest.mark.parametrize("kwargs, name", [({"objective": {"name": "lag_damping", "sense": "maximise"}}, "lag_damping"),
                                          ({"objective": {"name": "stiffness_ratio", "sense": "minimise"}},
                                           "stiffness_ratio"),
                                          ({"constraints": {"stroke": {"upper": 0.02}}}, "stroke"),
                                          ({"constraints": {"alpha_m": {"max": 0.02}}}, "max")])
def test_unknown_names_are_refused_with_the_allowed_ones(bo_trim, kwargs, name):
    objective = kwargs.get("objective", {"name": "hub_load_index", "sense": "minimise"})
    with pytest.raises(ValueError, match=name) as error:
        rd.response_problem(bo_trim, BOUNDS, objective=objective["name"], sense=objective["sense"],
                            constraints=kwargs.get("constraints"))
    assert "allowed" in str(error.value)


def test_the_configuration_schema_refuses_an_unknown_objective_and_constraint():
    config = C.load(REPO / "config" / "config.yaml")
    for path, value in ((("objective", "name"), "lag_damping"), (("constraints", "stroke"), {"upper": 0.02})):
        bad = copy.deepcopy(config)
        bad["beyond"]["design"]["response"][path[0]][path[1]] = value
        with pytest.raises(C.ConfigError, match=path[1] if path[1] == "stroke" else "lag_damping"):
            C.validate(bad, REPO)


def test_the_figure_draws_the_dataset(run, front):
    from rotorabs.figures import beyond_response_design as figure

    with drawn(figure, {"response_design": run, "response_front": front}, "beyond-response-design") as fig:
        line = next(ln for ln in fig.axes[0].get_lines() if ln.get_label().startswith("front"))
        np.testing.assert_allclose(line.get_xdata(), 100 * front["verified_elastic_lag_damping_ratio"].values)
        np.testing.assert_allclose(line.get_ydata(), front["verified_hub_load_index"].values)
        for ax, name in zip(fig.axes, ("elastic_lag_damping_ratio", "absorber_stroke"), strict=True):
            star = next(line for line in ax.get_lines() if line.get_label() == "optimum (plain study)")
            assert star.get_xdata()[0] == pytest.approx(100 * float(run[f"verified_{name}"]))
            assert star.get_ydata()[0] == pytest.approx(float(run["verified_hub_load_index"]))
            points = np.vstack([c.get_offsets() for c in ax.collections])
            assert len(points) == run.sizes["thesis_case"]
