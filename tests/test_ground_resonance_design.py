"""Absorber design for the ground-resonance margin on the S3 model (rotorabs.studies.beyond_ground_resonance_design).

Expected values come from the plain S3 study (rotorabs.studies.s3.rpm_sweep: mode tracking, divergence
masking, its own stability table), from a brute-force grid of it, or from the Table 3-5 cases; none is
copied from the optimiser's output.
"""

import copy
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from drawing import drawn

from rotorabs import config as C
from rotorabs import design
from rotorabs.datasets import check_conventions
from rotorabs.studies import beyond_failures as bf
from rotorabs.studies import beyond_ground_resonance_design as gr
from rotorabs.studies import s3

REPO = Path(__file__).resolve().parents[1]
ROTOR = REPO / "rotorabs" / "rotors" / "afdd.yaml"
RPM = np.linspace(620.0, 870.0, 11)  # the coalescence window of S3's stability table, every 25 RPM
BOUNDS = {"a": (0.2, 0.9), "zeta_a": (0.05, 1.0), "alpha_m": (0.005, 0.05)}
TABLE_3_5 = {"a": [0.3, 0.5, 0.7], "zeta_a": [0.3, 0.5], "alpha_m": [0.01, 0.03, 0.05]}
SOLVE = {"popsize": 5, "refine": 1, "passes": 0, "polish": False}


def plain_margin(a, zeta_a, alpha_m, rpm=RPM):
    """Smallest decay rate (1/s) over ``rpm`` and the modes, by s3.rpm_sweep at one design."""
    return float(s3.rpm_sweep(rpm, a, zeta_a, alpha_m, rotor=ROTOR)["decay_rate"].min())


def test_the_margin_of_a_population_is_the_plain_s3_study_margin():
    """Random designs, and a grid reaching past the tuned absorber's static divergence (907 RPM at a
    750 RPM tuning), which S3 masks: the batched function must leave those speeds out too."""
    rng = np.random.default_rng(7)
    population = {v: rng.uniform(*BOUNDS[v], size=4) for v in gr.VARIABLES}
    wide = np.linspace(600.0, 950.0, 15)
    for rpm in (RPM, wide):
        margin = gr.quantities(ROTOR, rpm)["ground_resonance_margin"](population)
        expected = [plain_margin(*(population[v][k] for v in gr.VARIABLES), rpm=rpm) for k in range(4)]
        np.testing.assert_allclose(margin, expected, rtol=1e-10)
    vocabulary = gr.quantities(ROTOR, RPM, design_rpm=720.0)
    damping = vocabulary["min_damping_ratio"](population)
    over_rpm = vocabulary["min_damping_ratio_over_rpm"](population)
    for k in range(4):
        sweep = s3.rpm_sweep([720.0], *(population[v][k] for v in gr.VARIABLES), rotor=ROTOR)
        assert damping[k] == pytest.approx(float(sweep["damping_ratio"].min()), rel=1e-10)
        sweep = s3.rpm_sweep(RPM, *(population[v][k] for v in gr.VARIABLES), rotor=ROTOR)
        assert over_rpm[k] == pytest.approx(float(sweep["damping_ratio"].min()), rel=1e-10)


def test_the_failure_margin_is_the_ground_resonance_band_of_the_plain_failure_study():
    """The batched vocabulary entry against the failure study run design by design; with a failed damper the
    least-stable of all modes is the failed absorber's own, above the band, and leaves the band alone."""
    rng = np.random.default_rng(11)
    population = {v: rng.uniform(*BOUNDS[v], size=3) for v in gr.VARIABLES}
    rpm = RPM[::5]
    margin = gr.quantities(ROTOR, rpm)["failure_margin"](population)
    for k in range(3):
        study = bf.failure_stability(rpm, *(population[v][k] for v in gr.VARIABLES), failures=gr.ONE_ABSORBER_FAILURES,
                                     rotor=ROTOR, tol=gr.FAILURE_TOLERANCE, band_hz=gr.GROUND_RESONANCE_BAND)
        assert margin[k] == pytest.approx(float(study["body_band_decay_rate"].min()), abs=1e-9)
        damper = study.sel(failure="damper_failed")
        below = (damper["decay_rate"] < damper["body_band_decay_rate"] - 1e-9).values
        assert below.any() and np.all(damper["frequency"].values[below] > gr.GROUND_RESONANCE_BAND)


def test_the_failure_margin_equals_hill_on_the_band():
    """Independent of the Floquet code: Hill's method on the multiblade system of the same failed rotors, the
    least-stable decay rate below the band frequency, at two designs and three speeds (the broken spring's mass on
    the tip stop, the failed damper: the two failures that cost most)."""
    from rotorabs.models import ground_resonance as model

    values = s3.parameter_values(ROTOR)
    rpm = np.array([650.0, 745.0, 860.0])
    designs = {"a": np.array([0.3, 0.9]), "zeta_a": np.array([0.5, 0.2]), "alpha_m": np.array([0.01, 0.05])}
    failures = ("spring_broken", "damper_failed")
    margin, _, _ = gr.failure_margins(values, rpm, designs, failures=failures, tol=1e-6)
    blades, locked = bf.failure_blades(failures, designs["a"], designs["zeta_a"], designs["alpha_m"], 3)
    shape = (len(failures), 2, rpm.size, 3)  # failure, design, rpm, blade
    params = {k: np.broadcast_to(v, shape[:-1]) for k, v in model.rotor_parameters(values, rpm).items()}
    params.update(a=0.0, zeta_a=0.0, alpha_m=0.0, alpha_f=0.0)  # replaced blade by blade
    per_blade = {k: np.broadcast_to(b[:, :, None, :], shape) for k, b in blades.items()}
    per_blade["alpha_f"] = np.broadcast_to(model.absorber_frequency_ratio(values, rpm)[0][:, None], shape)
    s, _ = model.hill_stability(params, 3, per_blade, np.broadcast_to(locked[:, :, None, :], shape), n_harmonics=6)
    omega = rpm * np.pi / 30
    in_band = np.abs(s.imag) * omega[:, None] / (2 * np.pi) < gr.GROUND_RESONANCE_BAND
    decay = np.where(in_band, -s.real * omega[:, None], np.inf).min(axis=-1)  # (failure, design, rpm)
    np.testing.assert_allclose(margin, decay.min(axis=(0, 2)), rtol=1e-6, atol=1e-6)


def test_failure_states_outside_one_absorber_are_refused():
    with pytest.raises(ValueError, match="no_absorbers"):
        gr.quantities(ROTOR, RPM, failures=("spring_broken", "no_absorbers"))


def test_a_failure_margin_constraint_is_met():
    """The Floquet quantity as a constraint of the optimiser: a small problem on three speeds."""
    rpm = RPM[::5]
    problem = gr.gr_problem(ROTOR, rpm, {**BOUNDS, "alpha_m": (0.005, 0.01)},
                            constraints={"failure_margin": {"lower": 0.3}})
    solution = design.solve(problem, seed=0, restarts=1, refine=1, popsize=3, maxiter=4, polish=False)
    assert solution.feasible and solution.constraints["failure_margin"] >= 0.3
    designs = {v: np.array([solution.x[v]]) for v in gr.VARIABLES}
    margin, _, _ = gr.failure_margins(ROTOR, rpm, designs)
    assert float(margin[0]) == pytest.approx(solution.constraints["failure_margin"], abs=1e-9)


@pytest.fixture(scope="module")
def front():
    return gr.ground_resonance_design(ROTOR, rpm=RPM, bounds=BOUNDS, alpha_m_limits=[0.01, 0.03, 0.05],
                                      thesis_cases=TABLE_3_5, constraints={}, seed=0, **SOLVE)


def test_dataset_conventions(front):
    check_conventions(front)
    assert front.sizes == {"alpha_m_limit": 3, "thesis_case": 18, "rpm": RPM.size}
    assert front["ground_resonance_margin"].attrs["units"] == "s-1"


def test_thesis_cases_carry_the_s3_stability_table_margins(front):
    """The 18 Table 3-5 cases by one grid sweep and S3's own stability table (4 decimals)."""
    sweep = s3.rpm_sweep(RPM, **TABLE_3_5, rotor=ROTOR)
    table = s3.stability_table(sweep, s3.rpm_sweep(RPM, rotor=ROTOR))
    expected = table.set_index(["a", "zeta_a", "alpha_m"])["min_decay_rate_per_s"]
    got = pd.Series(front["thesis_ground_resonance_margin"].values,
                    index=pd.MultiIndex.from_arrays([front[f"thesis_{v}"].values for v in gr.VARIABLES]))
    np.testing.assert_allclose(got.loc[expected.index].values, expected.values, atol=5.1e-5)


def test_best_design_beats_every_thesis_case_of_no_more_mass(front):
    """Verified by re-running the plain study at the optimum, against every case by the plain study."""
    cases = [(a, z, m) for a in TABLE_3_5["a"] for z in TABLE_3_5["zeta_a"] for m in TABLE_3_5["alpha_m"]]
    thesis = {case: plain_margin(*case) for case in cases}
    for limit in front["alpha_m_limit"].values:
        point = front.sel(alpha_m_limit=limit)
        assert float(point["alpha_m"]) <= limit * (1 + 1e-12)
        optimum = plain_margin(*(float(point[v]) for v in gr.VARIABLES))
        assert optimum == pytest.approx(float(point["ground_resonance_margin"]), rel=1e-10)
        best = max(value for (a, z, m), value in thesis.items() if m <= limit)
        assert optimum >= best
        assert float(point["gain"]) == pytest.approx(optimum - best, rel=1e-9)


def test_no_point_of_a_dense_grid_beats_the_two_variable_optimum():
    """alpha_m fixed at 0.03, a x zeta_a free: the plain study over a dense grid (a step 0.025, zeta_a step
    0.025) has no point better than the optimum beyond 1e-9; the optimum is no better than the best grid
    point by more than the margin varies between neighbouring grid points."""
    alpha_m = 0.03
    a, zeta_a = np.linspace(0.2, 0.9, 29), np.linspace(0.05, 1.0, 39)
    grid = s3.rpm_sweep(RPM, a, zeta_a, alpha_m, rotor=ROTOR)["decay_rate"].min(("rpm", "mode"))
    grid = grid.transpose("a", "zeta_a").values
    i, j = np.unravel_index(np.argmax(grid), grid.shape)
    around = grid[max(i - 1, 0):i + 2, max(j - 1, 0):j + 2]
    margin = gr.quantities(ROTOR, RPM)["ground_resonance_margin"]
    problem = design.named_problem({"a": BOUNDS["a"], "zeta_a": BOUNDS["zeta_a"]},
                                   {"margin": lambda p: margin({**p, "alpha_m": np.full_like(p["a"], alpha_m)})},
                                   "margin")
    solution = design.solve(problem, seed=1, restarts=2)
    assert grid.max() - 1e-9 <= solution.objective <= grid.max() + np.max(np.abs(around - grid[i, j]))
    assert solution.objective == pytest.approx(plain_margin(solution.x["a"], solution.x["zeta_a"], alpha_m),
                                               rel=1e-10)


def test_a_constraint_from_the_vocabulary_is_met_and_excludes_thesis_cases():
    limit = 0.03
    ds = gr.ground_resonance_design(ROTOR, rpm=RPM, bounds=BOUNDS, alpha_m_limits=[0.05], thesis_cases=TABLE_3_5,
                                    constraints={"min_damping_ratio": {"lower": limit}, "alpha_m": {"upper": 0.04}},
                                    seed=0, **SOLVE)
    point = ds.isel(alpha_m_limit=0)
    assert float(point["verified_min_damping_ratio"]) >= limit * (1 - 1e-9)
    assert float(point["alpha_m"]) <= 0.04 * (1 + 1e-12)  # the budget narrows the bound below the limit
    damping = [float(s3.rpm_sweep([720.0], a, z, m, rotor=ROTOR)["damping_ratio"].min())
               for a, z, m in zip(*(ds[f"thesis_{v}"].values for v in gr.VARIABLES))]
    expected = (np.array(damping) >= limit) & (ds["thesis_alpha_m"].values <= 0.04)
    np.testing.assert_array_equal(ds["thesis_feasible"].values.astype(bool), expected)
    assert float(ds["thesis_alpha_m"].sel(thesis_case=str(point["thesis_best_case"].values))) <= 0.04


@pytest.mark.parametrize("kwargs, name", [({"objective": {"name": "lag_damping", "sense": "maximise"}}, "lag_damping"),
                                          ({"objective": {"name": "min_damping_ratio", "sense": "up"}}, "up"),
                                          ({"constraints": {"absorber_stroke_per_lag_degree": {"upper": 0.02}}},
                                           "absorber_stroke_per_lag_degree"),
                                          ({"constraints": {"alpha_m": {"max": 0.02}}}, "max")])
def test_unknown_names_are_refused_with_the_allowed_ones(kwargs, name):
    with pytest.raises(ValueError, match=name) as error:
        gr.ground_resonance_design(ROTOR, rpm=RPM, bounds=BOUNDS, alpha_m_limits=[0.05], thesis_cases=TABLE_3_5,
                                   **kwargs)
    assert "allowed" in str(error.value)


def test_the_configuration_schema_refuses_an_unknown_objective_and_constraint():
    config = C.load(REPO / "config" / "config.yaml")
    bad = copy.deepcopy(config)
    bad["beyond"]["design"]["ground_resonance"]["objective"]["name"] = "lag_damping"
    with pytest.raises(C.ConfigError, match="lag_damping"):
        C.validate(bad, REPO)
    bad = copy.deepcopy(config)
    bad["beyond"]["design"]["ground_resonance"]["constraints"]["stroke"] = {"upper": 0.02}
    with pytest.raises(C.ConfigError, match="stroke"):
        C.validate(bad, REPO)


def test_reproducible_with_a_seed():
    problem = gr.gr_problem(ROTOR, RPM[::2], BOUNDS)
    first, again, other = (design.solve(problem, seed=s, polish=False, popsize=5, refine=1) for s in (3, 3, 4))
    assert first.x == again.x and first.objective == again.objective and first.evaluations == again.evaluations
    assert first.x != other.x


def test_front_and_thesis_cases_carry_their_failure_margins(front):
    np.testing.assert_allclose(front["verified_failure_margin"], front["failure_margin"], atol=1e-9)
    for prefix in ("", "thesis_"):
        assert np.all(front[f"{prefix}failure_all_modes_decay_rate"] <= front[f"{prefix}failure_margin"] + 1e-12)
        assert set(front[f"{prefix}worst_failure"].values) <= set(gr.ONE_ABSORBER_FAILURES)
    case = front.isel(thesis_case=0)
    study = bf.failure_stability(RPM, *(float(case[f"thesis_{v}"]) for v in gr.VARIABLES),
                                 failures=gr.ONE_ABSORBER_FAILURES, rotor=ROTOR, tol=gr.FAILURE_TOLERANCE)
    assert float(case["thesis_failure_margin"]) == pytest.approx(float(study["body_band_decay_rate"].min()), abs=1e-9)
    table = gr.findings(front).set_index("id")
    tolerant = int((front["thesis_failure_margin"] > 0).sum())
    assert table.loc["beyond.gr_design.thesis_failure_tolerant", "value"] == f"{tolerant} of 18"


def test_findings_state_the_gain_in_numbers(front):
    table = gr.findings(front).set_index("id")
    for limit in front["alpha_m_limit"].values:
        key = f"beyond.gr_design.alpha_m_{limit:g}"
        assert table.loc[f"{key}.verified", "value"] == pytest.approx(0.0, abs=1e-10)
        assert table.loc[f"{key}.gain", "value"] == pytest.approx(float(front["gain"].sel(alpha_m_limit=limit)),
                                                                  rel=1e-3)


def test_the_front_figure_draws_the_dataset(front):
    from rotorabs.figures import beyond_ground_resonance_design as figure

    with drawn(figure, {"ground_resonance": front}, "beyond-ground-resonance-front") as fig:
        lines = {line.get_label(): line for line in fig.axes[0].get_lines()}
        np.testing.assert_allclose(lines["front (optimiser)"].get_ydata(), front["ground_resonance_margin"].values)
        np.testing.assert_allclose(lines["front designs, plain S3 study"].get_ydata(),
                                   front["verified_ground_resonance_margin"].values)
        np.testing.assert_allclose(lines["front designs, any one absorber failed"].get_ydata(),
                                   front["verified_failure_margin"].values)
        points = np.vstack([c.get_offsets() for c in fig.axes[0].collections])
        assert len(points) == 2 * front.sizes["thesis_case"]  # intact and with one absorber failed
