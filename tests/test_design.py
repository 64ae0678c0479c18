"""The vectorised constrained optimiser (rotorabs.design) and the S2 absorber design beyond the thesis.

Expected values come from theory (Den Hartog's tuned mass damper, an analytic epsilon-constraint
problem), from brute force (a dense grid of the plain S2 analysis, a pairwise dominance loop) or
from the thesis designs; none is copied from the optimiser's output.
"""

from pathlib import Path

import numpy as np
import pytest

from rotorabs import design, linear
from rotorabs.datasets import check_conventions, open_dataset, write_netcdf
from rotorabs.studies import beyond_design as bd
from rotorabs.studies import s2

CLAIMS = Path(__file__).parents[1] / "data" / "thesis_claims.csv"
RAD_TO_DEG = 180.0 / np.pi


# --------------------------------------------------------------------------------------------
# Den Hartog: undamped primary (mass 1, stiffness 1, so omega_n = 1) + damped absorber (mass mu)

def tmd_matrices(f, zeta, mu):
    """``M, C, K`` of the primary (coordinate 0) and the absorber (1); ``f = omega_a / omega_n``, ``zeta =
    c / (2 mu omega_n)`` (Den Hartog's c / c_c with c_c = 2 m_a omega_n), so stiffness ``mu f^2`` and damping
    ``2 mu zeta`` on the relative motion. Shapes ``(n_pop, 2, 2)``."""
    f, zeta = np.asarray(f, dtype=float), np.asarray(zeta, dtype=float)
    relative = np.array([[1.0, -1.0], [-1.0, 1.0]])
    M = np.broadcast_to(np.diag([1.0, mu]), f.shape + (2, 2))
    K = np.diag([1.0, 0.0]) + (mu * f**2)[..., None, None] * relative
    C = (2 * mu * zeta)[..., None, None] * relative
    return M, C, K


def tmd_problem(mu, omega):
    """Minimise the peak over ``omega`` of the primary's amplification ``|X_1| k / F``."""
    def peak(population):
        M, C, K = tmd_matrices(population["f"], population["zeta"], mu)
        return np.abs(linear.frequency_response(M, C, K, omega, [1.0, 0.0])[..., 0]).max(axis=-1)
    return design.Problem({"f": (0.7, 1.2), "zeta": (0.01, 0.5)}, peak), peak


@pytest.mark.parametrize("mu", [0.02, 0.1])
def test_recovers_den_hartog_optimum(mu):
    """Den Hartog's optimum: f = 1/(1+mu), zeta = sqrt(3 mu / (8 (1+mu)^3)), peak sqrt(1 + 2/mu).

    Tolerances: Den Hartog's values come from the fixed-point construction (the two points every
    response curve passes through made equally high, the damping averaged between the values that
    put a maximum at either point); the exact minimum of the peak (Nishihara & Asami 2002) lies
    slightly off it, and the peak is flat in zeta near the optimum (the fixed points bound it
    whatever zeta), so zeta is less well determined than f. Hence 1 % on f and 5 % on zeta. The
    peak itself is bounded
    below by the fixed-point height sqrt(1 + 2/mu) for any design (one fixed point is at least that
    high), to the frequency grid's resolution (spacing 5e-4 against a peak half-width of about
    0.05: relative error about (2.5e-4 / 0.05)^2 / 2 ~ 1e-5, 1e-3 allowed), and above by the peak of
    Den Hartog's design.
    """
    omega = np.linspace(0.7, 1.3, 1201)
    problem, peak = tmd_problem(mu, omega)
    solution = design.solve(problem, seed=0, refine=1)
    f_dh, zeta_dh = 1 / (1 + mu), np.sqrt(3 * mu / (8 * (1 + mu) ** 3))
    assert solution.x["f"] == pytest.approx(f_dh, rel=0.01)
    assert solution.x["zeta"] == pytest.approx(zeta_dh, rel=0.05)
    peak_dh = float(peak({"f": np.array([f_dh]), "zeta": np.array([zeta_dh])})[0])
    assert np.sqrt(1 + 2 / mu) * (1 - 1e-3) <= solution.objective <= peak_dh * (1 + 1e-9)


# --------------------------------------------------------------------------------------------
# optimiser mechanics on problems with known answers

def disc_problem():
    """Maximise x + y on the disc x^2 + y^2 <= r2 (the constraint ``r2``): optimum sqrt(2 r2) at x = y."""
    return design.Problem({"x": (-2.0, 2.0), "y": (-2.0, 2.0)}, lambda p: p["x"] + p["y"],
                          (design.Constraint("r2", lambda p: p["x"] ** 2 + p["y"] ** 2, upper=1.0),), maximise=True)


def test_constrained_optimum_and_polish():
    solution = design.solve(disc_problem(), seed=0)
    assert solution.feasible and solution.polished
    assert solution.objective == pytest.approx(np.sqrt(2.0), rel=1e-8)
    assert solution.x["x"] == pytest.approx(solution.x["y"], rel=1e-6)


def test_epsilon_sweep_over_a_constraint_and_a_variable():
    """Limits broadcast to a grid: r2 in (0.25, 1, 2.25) by an upper bound of x of (2, 0.1).

    With x <= 0.1 the optimum is x = 0.1, y = sqrt(r2 - 0.01); else sqrt(2 r2)."""
    r2 = np.array([0.25, 1.0, 2.25])
    out = design.epsilon_sweep(disc_problem(), {"r2": r2[:, None], "x": np.array([2.0, 0.1])[None, :]}, seed=1)
    assert out["objective"].shape == (3, 2) and out["feasible"].all()
    np.testing.assert_allclose(out["objective"][:, 0], np.sqrt(2 * r2), rtol=1e-7)
    np.testing.assert_allclose(out["objective"][:, 1], 0.1 + np.sqrt(r2 - 0.01), rtol=1e-7)
    np.testing.assert_allclose(out["r2"], r2[:, None] * np.ones(2), rtol=1e-7)  # the constraint is active
    assert (out["x"][:, 1] <= 0.1 + 1e-12).all()


def test_named_problem_resolves_objective_sense_and_limits_by_name():
    """The disc problem by name: a limit on a quantity, a budget on a variable (narrowing its bound), both
    senses; the optima are analytic: max x + y = 0.1 + sqrt(0.99) with x <= 0.1, min = -sqrt(2)."""
    quantities = {"sum": lambda p: p["x"] + p["y"], "r2": lambda p: p["x"] ** 2 + p["y"] ** 2}
    bounds = {"x": (-2.0, 2.0), "y": (-2.0, 2.0)}
    limited = design.named_problem(bounds, quantities, "sum", constraints={"r2": {"upper": 1.0}, "x": {"upper": 0.1}})
    assert limited.variables["x"] == (-2.0, 0.1) and [c.name for c in limited.constraints] == ["r2"]
    assert design.solve(limited, seed=0).objective == pytest.approx(0.1 + np.sqrt(0.99), rel=1e-7)
    lowest = design.named_problem(bounds, quantities, "sum", sense="minimise", constraints={"r2": {"upper": 1.0}})
    assert design.solve(lowest, seed=0).objective == pytest.approx(-np.sqrt(2.0), rel=1e-7)


@pytest.mark.parametrize("objective, sense, constraints, message", [
    ("area", "maximise", None, "unknown objective 'area'; allowed: r2, sum"),
    ("sum", "largest", None, "unknown sense 'largest'; allowed: maximise, minimise"),
    ("sum", "maximise", {"stroke": {"upper": 1.0}}, "unknown constraint 'stroke'; allowed: r2, sum, x, y"),
    ("sum", "maximise", {"r2": {"max": 1.0}}, "unknown limit of 'r2' 'max'; allowed: lower, upper"),
])
def test_named_problem_refuses_unknown_names_with_the_allowed_ones(objective, sense, constraints, message):
    quantities = {"sum": lambda p: p["x"] + p["y"], "r2": lambda p: p["x"] ** 2 + p["y"] ** 2}
    with pytest.raises(ValueError) as error:
        design.named_problem({"x": (-2.0, 2.0), "y": (-2.0, 2.0)}, quantities, objective, sense=sense,
                             constraints=constraints)
    assert str(error.value) == message


def test_nondominated_against_a_pairwise_loop():
    rng = np.random.default_rng(3)
    values = rng.normal(size=(300, 3))
    values[:5] = values[5:10]  # duplicates do not dominate each other
    values[10, 0] = np.nan
    maximise = [True, False, False]
    expected = []
    for i, vi in enumerate(values):
        if np.isnan(vi).any():
            expected.append(False)
            continue
        dominated = False
        for j, vj in enumerate(values):
            if j == i or np.isnan(vj).any():
                continue
            no_worse = [vj[k] >= vi[k] if maximise[k] else vj[k] <= vi[k] for k in range(3)]
            better = [vj[k] > vi[k] if maximise[k] else vj[k] < vi[k] for k in range(3)]
            dominated |= all(no_worse) and any(better)
        expected.append(not dominated)
    np.testing.assert_array_equal(design.nondominated(values, maximise), expected)


# --------------------------------------------------------------------------------------------
# the S2 problem with two free variables against a dense grid of the plain S2 analysis

A, ALPHA_M = 0.7, 0.03  # the thesis' Figs 2-13 ... 2-15 absorber position and mass
ZETA_A = np.linspace(0.05, 1.0, 191)
ALPHA_F = np.linspace(0.5, 1.5, 201)


@pytest.fixture(scope="module")
def s2_grid():
    """Smaller damping ratio and stroke (R/deg) over zeta_a x alpha_f by s2.modal_sweep / absorber_amplitude_1rev."""
    damping = s2.modal_sweep(A, ZETA_A, ALPHA_M, ALPHA_F)["damping_ratio"].min("mode")
    stroke = s2.absorber_amplitude_1rev(A, ZETA_A, ALPHA_M, ALPHA_F)["absorber_per_lag"] / 100.0
    return damping.transpose("zeta_a", "alpha_f").values, stroke.transpose("zeta_a", "alpha_f").values


def two_variable_problem(stroke_limit):
    return bd.s2_problem(bounds={"zeta_a": (0.05, 1.0), "alpha_f": (0.5, 1.5)}, fixed={"a": A, "alpha_m": ALPHA_M},
                         stroke_limit=stroke_limit)


@pytest.mark.parametrize("stroke_limit", [np.inf, bd.STROKE_LIMIT])
def test_two_variable_optimum_matches_the_dense_grid(s2_grid, stroke_limit):
    """To grid resolution: at least as good as the best feasible grid point, better by no more than the
    objective varies between that point and its neighbours, and within two grid steps of it."""
    damping, stroke = s2_grid
    feasible = np.where(stroke <= stroke_limit, damping, -np.inf)
    i, j = np.unravel_index(np.argmax(feasible), feasible.shape)
    grid_best = feasible[i, j]
    around = feasible[max(i - 1, 0):i + 2, max(j - 1, 0):j + 2]
    spread = np.max(np.abs(around[np.isfinite(around)] - grid_best))
    solution = design.solve(two_variable_problem(stroke_limit), seed=2, restarts=2)
    assert solution.feasible
    assert grid_best - 1e-12 <= solution.objective <= grid_best + spread
    assert abs(solution.x["zeta_a"] - ZETA_A[i]) <= 2 * (ZETA_A[1] - ZETA_A[0])
    assert abs(solution.x["alpha_f"] - ALPHA_F[j]) <= 2 * (ALPHA_F[1] - ALPHA_F[0])


def test_the_stroke_limit_binds_in_the_two_variable_problem(s2_grid):
    """The unconstrained grid optimum exceeds the limit, so the constrained optimum sits on it."""
    damping, stroke = s2_grid
    assert stroke.flat[np.argmax(damping)] > bd.STROKE_LIMIT
    solution = design.solve(two_variable_problem(bd.STROKE_LIMIT), seed=2)
    assert solution.constraints["absorber_stroke_per_lag_degree"] == pytest.approx(bd.STROKE_LIMIT, rel=1e-6)


def test_reproducible_with_a_seed():
    problem = bd.s2_problem()
    first, again, other = (design.solve(problem, seed=s, polish=False) for s in (5, 5, 6))
    assert first.x == again.x and first.objective == again.objective and first.generations == again.generations
    assert first.x != other.x


# --------------------------------------------------------------------------------------------
# the reference design

@pytest.fixture(scope="module")
def reference():
    return bd.reference_design(CLAIMS)


def thesis_cases_by_plain_analysis():
    """Each Table 5-3 design (alpha_f = 1) through s2.modal_sweep and the closed-form stroke."""
    cases = s2.table_5_3_cases(CLAIMS)
    damping = np.array([float(s2.modal_sweep(c.a, c.zeta_a, c.alpha_m, 1.0)["damping_ratio"].min())
                        for c in cases.itertuples()])
    return cases, damping, closed_form_stroke(cases["a"].to_numpy(), cases["zeta_a"].to_numpy(), 1.0)


def closed_form_stroke(a, zeta_a, alpha_f, nu=0.7):
    """1/rev absorber amplitude per degree of lag, R/deg: 2 a / |(alpha_f nu)^2 - 1 + 2 i zeta_a alpha_f nu|
    per rad (absorber row of Eq. 2.16 at omega = 1), divided by 180/pi."""
    return 2 * a / np.abs((alpha_f * nu) ** 2 - 1 + 2j * zeta_a * alpha_f * nu) / RAD_TO_DEG


def test_reference_design_satisfies_bounds_and_constraint(reference):
    opt = reference.sel(design=bd.REFERENCE_LABEL)
    for name, (lower, upper) in bd.BOUNDS.items():
        assert lower <= float(opt[name]) <= upper, name
    stroke = float(opt["absorber_stroke_per_lag_degree"])
    assert stroke <= bd.STROKE_LIMIT * (1 + 1e-9)
    assert stroke == pytest.approx(closed_form_stroke(*(float(opt[k]) for k in ("a", "zeta_a", "alpha_f"))), rel=1e-10)


def test_reference_objective_is_the_plain_s2_analysis(reference):
    opt = reference.sel(design=bd.REFERENCE_LABEL)
    modal = s2.modal_sweep(*(float(opt[k]) for k in ("a", "zeta_a", "alpha_m", "alpha_f")))
    assert float(modal["damping_ratio"].min()) == pytest.approx(float(reference["optimiser_min_damping_ratio"]),
                                                               rel=1e-10)
    assert float(opt["min_damping_ratio"]) == pytest.approx(float(modal["damping_ratio"].min()), rel=1e-12)


def test_reference_beats_every_feasible_thesis_design(reference):
    cases, damping, stroke = thesis_cases_by_plain_analysis()
    feasible = stroke <= bd.STROKE_LIMIT
    assert feasible.any() and not feasible.all()
    best = np.argmax(np.where(feasible, damping, -np.inf))
    thesis = reference.sel(design=bd.THESIS_LABEL)
    assert str(thesis["case_id"].values) == cases["id"].iloc[best]
    assert float(thesis["min_damping_ratio"]) == pytest.approx(damping[best], rel=1e-12)
    optimum = float(reference["min_damping_ratio"].sel(design=bd.REFERENCE_LABEL))
    assert optimum > damping[feasible].max()
    assert float(reference["min_damping_margin"]) == pytest.approx(optimum - damping[best], rel=1e-12)


def test_reference_dataset_conventions_and_file_round_trip(reference, tmp_path):
    check_conventions(reference)
    assert list(reference["design"].values) == [bd.REFERENCE_LABEL, bd.THESIS_LABEL]
    assert "R" in reference["absorber_stroke_per_lag_degree"].attrs["long_name"]
    back = open_dataset(write_netcdf(reference, tmp_path / "absorber_design.nc"))
    assert list(back["design"].values) == [bd.REFERENCE_LABEL, bd.THESIS_LABEL]
    np.testing.assert_array_equal(back["a"].values, reference["a"].values)


# --------------------------------------------------------------------------------------------
# Pareto fronts (a coarse sweep) and the findings

@pytest.fixture(scope="module")
def fronts():
    return bd.pareto_fronts(CLAIMS, stroke_limits=(0.015, bd.STROKE_LIMIT), alpha_m_limits=(0.03, 0.05),
                            n_sample_log2=9, restarts=1, refine=1, passes=1)


def test_fronts_are_monotone_and_meet_their_limits(fronts):
    check_conventions(fronts)
    front = fronts["min_damping_ratio"].values
    assert np.isfinite(front).all()
    assert (np.diff(front, axis=0) >= 0).all() and (np.diff(front, axis=1) >= 0).all()
    assert (fronts["absorber_stroke_per_lag_degree"] <= fronts["stroke_limit"] * (1 + 1e-9)).all()
    assert (fronts["alpha_m"] <= fronts["alpha_m_limit"] * (1 + 1e-12)).all()


def test_front_is_not_beaten_by_sampled_nondominated_designs(fronts):
    """No sampled design within a grid point's limits has more damping than the front there."""
    for s in fronts["stroke_limit"].values:
        for m in fronts["alpha_m_limit"].values:
            inside = (fronts["sample_absorber_stroke_per_lag_degree"] <= s) & (fronts["sample_alpha_m"] <= m)
            best = fronts["sample_min_damping_ratio"].where(inside).max()
            assert float(fronts["min_damping_ratio"].sel(stroke_limit=s, alpha_m_limit=m)) >= float(best) - 1e-12


def test_thesis_designs_are_placed_with_their_own_numbers(fronts):
    cases, damping, stroke = thesis_cases_by_plain_analysis()
    np.testing.assert_allclose(fronts["thesis_min_damping_ratio"].values, damping, rtol=1e-9)
    np.testing.assert_allclose(fronts["thesis_absorber_stroke_per_lag_degree"].values, stroke, rtol=1e-10)
    np.testing.assert_array_equal(fronts["thesis_alpha_m"].values, cases["alpha_m"].to_numpy())
    limits_s, limits_m = fronts["stroke_limit"].values, fronts["alpha_m_limit"].values
    for k, (s, m) in enumerate(zip(stroke, cases["alpha_m"])):
        below = float(fronts["thesis_front_min_damping_ratio"][k])
        if s < limits_s.min() or m < limits_m.min():
            assert np.isnan(below)
        else:
            at = fronts["min_damping_ratio"].sel(stroke_limit=limits_s[limits_s <= s].max(),
                                                 alpha_m_limit=limits_m[limits_m <= m].max())
            assert below == float(at)


def test_findings(reference, fronts):
    table = bd.findings(reference, fronts).set_index("id")
    assert table.loc["beyond.design.constraint_active", "value"] == "yes"
    assert table.loc["beyond.design.optimum.verified", "value"] == pytest.approx(0.0, abs=1e-10)
    # printed to four significant digits
    assert table.loc["beyond.design.gain", "value"] == pytest.approx(float(reference["min_damping_margin"]), rel=1e-3)
    assert table.loc["beyond.design.front_at_reference", "value"] <= 1e-6  # the sweep's coarse run is no better


def test_static_offset_is_the_centrifugal_balance_of_the_tuned_spring():
    """The vocabulary's static offset against the dimensional balance of the absorber mass at rest in the
    rotating frame: k x = m_a Omega^2 (a R + x) with k = m_a (omega_a^2 + Omega^2) (thesis Eq. 2.16:
    omega_a^2 = k/m_a - Omega^2), omega_a = alpha_f nu_zeta Omega; BO-105-type numbers."""
    omega, radius, m_a, nu = 40.12, 16.2, 2.0, 0.7  # rad/s, ft, slug, /rev
    population = {"a": np.array([0.3, 0.5, 0.9]), "zeta_a": np.full(3, 0.3), "alpha_m": np.full(3, 0.02),
                  "alpha_f": np.array([0.8, 1.0, 1.5])}
    k = m_a * ((population["alpha_f"] * nu * omega) ** 2 + omega**2)
    x = m_a * omega**2 * population["a"] * radius / (k - m_a * omega**2)
    np.testing.assert_allclose(bd.s2_quantities(nu_zeta=nu)["static_offset"](population), x / radius, rtol=1e-12)
    least = bd.least_static_offset(nu)
    assert least == pytest.approx(bd.BOUNDS["a"][0] / (bd.BOUNDS["alpha_f"][1] * nu) ** 2, rel=1e-12)
    assert least > bd.DEVICE_STATIC_LIMIT  # a linear spring cannot meet Chapter 6's 0.017 R within the bounds


def test_a_static_offset_limit_below_the_least_offset_is_infeasible_and_above_it_binds():
    """Named problem with the Chapter 6 limit: no design meets 0.017 R with a linear spring; a limit above the
    least offset is met with the offset on the limit (the damping wants a larger offset: a outboard, alpha_f
    near 1)."""
    def problem(limit):
        return design.named_problem(bd.BOUNDS, bd.s2_quantities(), "min_damping_ratio",
                                    constraints={"static_offset": {"upper": limit},
                                                 "absorber_stroke_per_lag_degree": {"upper": bd.STROKE_LIMIT}})

    assert not design.solve(problem(bd.DEVICE_STATIC_LIMIT), seed=0, restarts=1).feasible
    limit = 1.5 * bd.least_static_offset()
    solution = design.solve(problem(limit), seed=0, restarts=1)
    offset = bd.s2_quantities()["static_offset"]({k: np.atleast_1d(v) for k, v in solution.x.items()})[0]
    assert solution.feasible and offset == pytest.approx(limit, rel=1e-4)


@pytest.fixture(scope="module")
def named():
    problems = {"least_offset": {"objective": {"name": "static_offset", "sense": "minimise"}, "constraints": {}},
                "budget": {"objective": {"name": "min_damping_ratio", "sense": "maximise"},
                           "constraints": {"absorber_stroke_per_lag_degree": {"upper": bd.STROKE_LIMIT},
                                           "alpha_m": {"upper": 0.02}}}}
    return bd.named_designs(CLAIMS, problems, seed=0, restarts=1)


def test_named_problem_by_config_finds_the_analytic_least_static_offset(named):
    """Minimising the static offset alone has a closed-form answer: a at its lower bound, alpha_f at its upper."""
    least = named.sel(problem="least_offset")
    assert float(least["objective_value"]) == pytest.approx(bd.least_static_offset(), rel=1e-6)
    assert float(least["a"]) == pytest.approx(bd.BOUNDS["a"][0], rel=1e-6)
    assert float(least["alpha_f"]) == pytest.approx(bd.BOUNDS["alpha_f"][1], rel=1e-6)


def test_named_designs_meet_their_limits_and_beat_the_thesis_designs_that_do(named):
    """The budget problem: verified by the plain S2 analysis, within its limits, and the best thesis design
    meeting the same limits, found here by filtering the thesis designs, is no better."""
    check_conventions(named)
    p = named.sel(problem="budget")
    assert int(p["feasible"]) == 1 and float(p["alpha_m"]) <= 0.02 * (1 + 1e-9)
    assert float(p["absorber_stroke_per_lag_degree"]) <= bd.STROKE_LIMIT * (1 + 1e-6)
    assert float(p["optimiser_objective"]) == pytest.approx(float(p["objective_value"]), rel=1e-8)
    thesis = bd.thesis_designs(CLAIMS)
    ok = thesis[(thesis["alpha_m"] <= 0.02) & (thesis["absorber_stroke_per_lag_degree"] <= bd.STROKE_LIMIT)]
    assert float(p["thesis_best_objective"]) == pytest.approx(ok["min_damping_ratio"].max(), rel=1e-12)
    assert float(p["gain"]) == pytest.approx(float(p["objective_value"]) - ok["min_damping_ratio"].max(), rel=1e-9)
    assert float(p["gain"]) > 0
    table = bd.named_design_findings(named)
    assert table["id"].is_unique and "alpha_m in [-inf, 0.02]" in table.iloc[3]["statement"]
