"""Absorber design on the elastic BO-105-type blade of Chapter 5 (rotorabs.studies.beyond_elastic_design).

Expected values come from the plain S5 study (rotorabs.studies.s5_modes.lag_damping, one design at a time, and
table_5_3_elastic, the thesis grid), from a brute-force grid of the batched model, or from the Table 5-3 cases;
none is copied from the optimiser's output.
"""

import numpy as np
import pytest
from drawing import drawn

from rotorabs import design
from rotorabs.datasets import check_conventions
from rotorabs.studies import beyond_elastic_design as ed
from rotorabs.studies import s5_modes

SMALL = {"alpha_m_limits": [0.01, 0.03], "restarts": 0, "tol": 1e-3, "popsize": 3, "refine": 1, "passes": 0,
         "polish": False}


def plain(a, zeta_a, alpha_m, alpha_f):
    """Lag damping, absorber damping and stiffness ratio of one design by the plain study."""
    ds, _ = s5_modes.lag_damping("bo105", a, zeta_a, alpha_m, alpha_f)
    return tuple(float(ds[k].squeeze()) for k in ("lag_damping_ratio", "absorber_damping_ratio", "stiffness_ratio"))


def test_the_batched_quantities_are_the_plain_s5_study_values():
    designs = np.array([[0.3, 0.3, 0.01, 1.0], [0.7, 0.5, 0.05, 1.0], [0.55, 0.2, 0.03, 0.8],
                        [0.9, 0.9, 0.02, 1.3], [0.25, 1.0, 0.005, 0.5]])
    population = dict(zip(ed.VARIABLES, designs.T))
    q = ed.quantities()
    got = {k: f(population) for k, f in q.items()}
    for k, row in enumerate(designs):
        lag, absorber, ratio = plain(*row)
        assert got["elastic_lag_damping_ratio"][k] == pytest.approx(lag, rel=1e-10)
        assert got["elastic_min_damping_ratio"][k] == pytest.approx(min(lag, absorber), rel=1e-10)
        assert got["stiffness_ratio"][k] == pytest.approx(ratio, rel=1e-10)
    # a second population right after the first is not answered from the first one's analysis
    swapped = {v: population[v][::-1].copy() for v in ed.VARIABLES}
    np.testing.assert_allclose(q["elastic_lag_damping_ratio"](swapped), got["elastic_lag_damping_ratio"][::-1],
                               rtol=1e-10)


def test_no_point_of_a_dense_grid_beats_the_two_variable_optimum():
    """a = 0.7, alpha_m = 0.03 fixed, zeta_a x alpha_f free: a 39 x 33 grid of the batched model (steps 0.025 and
    0.0125) has no point better than the optimum beyond 1e-9; the optimum is no better than the best grid point by
    more than the lag damping varies between neighbouring grid points."""
    a, alpha_m = 0.7, 0.03
    lag = ed.quantities()["elastic_lag_damping_ratio"]

    def fixed(p):
        return lag({**p, "a": np.full_like(p["zeta_a"], a), "alpha_m": np.full_like(p["zeta_a"], alpha_m)})

    zeta_a, alpha_f = np.linspace(0.05, 1.0, 39), np.linspace(0.8, 1.2, 33)
    Z, F = np.meshgrid(zeta_a, alpha_f, indexing="ij")
    grid = fixed({"zeta_a": Z.ravel(), "alpha_f": F.ravel()}).reshape(Z.shape)
    i, j = np.unravel_index(np.argmax(grid), grid.shape)
    around = grid[max(i - 1, 0):i + 2, max(j - 1, 0):j + 2]
    problem = design.named_problem({"zeta_a": (0.05, 1.0), "alpha_f": (0.8, 1.2)}, {"lag": fixed}, "lag")
    solution = design.solve(problem, seed=1, popsize=5, refine=1, polish=False)
    assert grid.max() - 1e-9 <= solution.objective <= grid.max() + np.max(np.abs(around - grid[i, j]))
    assert solution.objective == pytest.approx(plain(a, solution.x["zeta_a"], alpha_m, solution.x["alpha_f"])[0],
                                               rel=1e-10)


@pytest.fixture(scope="module")
def front():
    return ed.elastic_design(seed=0, **SMALL)


@pytest.fixture(scope="module")
def table():
    return s5_modes.table_5_3_elastic()


def test_dataset_conventions(front):
    check_conventions(front)
    assert front.sizes == {"alpha_m_limit": 2, "thesis_case": 27}
    for name in ("elastic_lag_damping_ratio", "gain", "alpha_f", "verified_stiffness_ratio"):
        assert front[name].dims == ("alpha_m_limit",)


def test_the_front_is_verified_by_the_plain_study_and_beats_every_thesis_case_of_no_more_mass(front, table):
    cases = [(a, z, m) for a in (0.3, 0.5, 0.7) for z in (0.3, 0.5, 0.7) for m in (0.01, 0.03, 0.05)]
    thesis = {c: float(table["lag_damping_ratio"].sel(a=c[0], zeta_a=c[1], alpha_m=c[2])) for c in cases}
    for limit in front["alpha_m_limit"].values:
        point = front.sel(alpha_m_limit=limit)
        assert float(point["alpha_m"]) <= limit * (1 + 1e-12)
        lag, absorber, ratio = plain(*(float(point[v]) for v in ed.VARIABLES))
        for name, value in (("elastic_lag_damping_ratio", lag), ("elastic_min_damping_ratio", min(lag, absorber)),
                            ("stiffness_ratio", ratio)):
            assert float(point[name]) == pytest.approx(value, rel=1e-8)
            assert float(point[f"verified_{name}"]) == pytest.approx(float(point[name]), rel=1e-8)
        best = max(value for (a, z, m), value in thesis.items() if m <= limit)
        assert float(point["gain"]) >= 0
        assert float(point["gain"]) == pytest.approx(lag - best, rel=1e-9)


def test_thesis_cases_carry_the_plain_study_values(front, table):
    for case in front["thesis_case"].values:
        row = front.sel(thesis_case=case)
        a, z, m = (float(row[f"thesis_{v}"]) for v in ("a", "zeta_a", "alpha_m"))
        assert float(row["thesis_alpha_f"]) == 1.0
        expected = table.sel(a=a, zeta_a=z, alpha_m=m)
        assert float(row["thesis_elastic_lag_damping_ratio"]) == pytest.approx(float(expected["lag_damping_ratio"]),
                                                                               rel=1e-12)
        assert float(row["thesis_stiffness_ratio"]) == pytest.approx(float(expected["stiffness_ratio"]), rel=1e-12)
    assert (front["thesis_a"].values == 0.3).sum() == 9


def test_a_stiffness_ratio_constraint_is_met_and_excludes_thesis_cases(table):
    upper = 18.0
    ds = ed.elastic_design(seed=0, constraints={"stiffness_ratio": {"upper": upper}},
                           **{**SMALL, "alpha_m_limits": [0.03]})
    point = ds.isel(alpha_m_limit=0)
    assert float(point["verified_stiffness_ratio"]) <= upper * (1 + 1e-9)
    expected = np.array([float(table["stiffness_ratio"].sel(a=a)[0, 0]) <= upper for a in ds["thesis_a"].values])
    np.testing.assert_array_equal(ds["thesis_feasible"].values.astype(bool), expected)
    assert float(ds["thesis_a"].sel(thesis_case=str(point["thesis_best_case"].values))) < 0.7


@pytest.mark.parametrize("kwargs, name", [({"objective": {"name": "stiffness_ratio", "sense": "maximise"}},
                                           "stiffness_ratio"),
                                          ({"objective": {"name": "elastic_lag_damping_ratio", "sense": "up"}}, "up"),
                                          ({"constraints": {"stroke": {"upper": 0.02}}}, "stroke")])
def test_unknown_names_are_refused_with_the_allowed_ones(kwargs, name):
    with pytest.raises(ValueError, match=name) as error:
        ed.elastic_design(alpha_m_limits=[0.05], **kwargs)
    assert "allowed" in str(error.value)


def test_findings_ids_are_unique_and_state_the_gain(front):
    table = ed.findings(front)
    assert table["id"].is_unique
    assert table["id"].str.startswith("beyond.elastic_design.").all()
    assert list(table.columns) == ["id", "statement", "value", "unit", "note"]
    rows = table.set_index("id")
    for limit in front["alpha_m_limit"].values:
        key = f"beyond.elastic_design.alpha_m_{limit:g}"
        assert rows.loc[f"{key}.verified", "value"] == pytest.approx(0.0, abs=1e-8)
        assert rows.loc[f"{key}.gain", "value"] == pytest.approx(float(front["gain"].sel(alpha_m_limit=limit)),
                                                                 rel=1e-3)


def test_the_figure_draws_the_dataset(front):
    from rotorabs.figures import beyond_elastic_design as figure

    with drawn(figure, {"elastic_design": front}, "beyond-elastic-design") as fig:
        lines = {line.get_label(): line for line in fig.axes[0].get_lines()}
        np.testing.assert_allclose(lines["front (optimiser)"].get_ydata(), front["elastic_lag_damping_ratio"].values)
        points = np.vstack([c.get_offsets() for c in fig.axes[0].collections])
        assert len(points) == front.sizes["thesis_case"]
