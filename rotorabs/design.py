"""Constrained design optimisation over batched models.

A :class:`Problem` names its design variables with their bounds, an objective and any
number of constraints ``lower <= g(x) <= upper``. Objective and constraints are functions
of a *population*: a mapping from each variable name to an array of shape ``(n_pop,)``,
returning one value per design, shape ``(n_pop,)``. The rotorabs models are batched, so a
whole generation of the optimiser is one call of the model.

:func:`solve` runs :func:`scipy.optimize.differential_evolution` (``vectorized=True``,
constraints as vectorised :class:`scipy.optimize.NonlinearConstraint` objects, handled by
the feasibility rules of Lampinen: a feasible design beats an infeasible one, two
infeasible ones compare by their violation): loosely converged exploring evolutions over
the bounds, local refining evolutions from the best distinct designs found, then an SLSQP
polish under the same bounds and constraints, kept only if it is better. A ``seed`` makes
the run reproducible.

Problems by name: :func:`named_problem` builds a problem from a vocabulary of named, batched
quantities (objective and constraints chosen by name, e.g. from a configuration file) and refuses
unknown names with the allowed ones.

Pareto fronts: :func:`nondominated` filters a batch of evaluated designs;
:func:`epsilon_sweep` re-solves a problem with the upper limit of a constraint or of a
variable stepped over a range (the epsilon-constraint method).

Units and nondimensionalisation are those of the model behind the functions: this layer
never converts anything. Limits and bounds are in the units of the constraint or variable
they bound (for the rotor models: nondimensional, time by ``1/Omega``, lengths by ``R``).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, replace

import numpy as np
from scipy.optimize import Bounds, NonlinearConstraint, differential_evolution, minimize

__all__ = ["Constraint", "Problem", "Solution", "named_problem", "solve", "meets", "best_within_limits", "limits_text",
           "front_rows", "nondominated", "epsilon_sweep"]

Population = Mapping[str, np.ndarray]
"""Design variables by name, each an array of shape ``(n_pop,)``."""


@dataclass(frozen=True)
class Constraint:
    """``lower <= fun(population) <= upper``, one value per design (shape ``(n_pop,)``)."""

    name: str
    fun: Callable[[Population], np.ndarray]
    upper: float = np.inf
    lower: float = -np.inf


@dataclass(frozen=True)
class Problem:
    """A design problem on named, bounded variables.

    ``variables`` maps each name to its ``(lower, upper)`` bounds (the order fixes the
    optimiser's vector). ``objective`` returns one value per design; it is minimised, or
    maximised with ``maximise=True``.
    """

    variables: Mapping[str, tuple[float, float]]
    objective: Callable[[Population], np.ndarray]
    constraints: tuple[Constraint, ...] = ()
    maximise: bool = False

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(self.variables)

    def population(self, x) -> dict[str, np.ndarray]:
        """Population mapping from the optimiser's array ``x`` of shape ``(n_var, n_pop)``."""
        return dict(zip(self.names, np.asarray(x, dtype=float)))

    def evaluate(self, population: Population) -> dict[str, np.ndarray]:
        """Objective (key ``objective``) and every constraint (by name) of a population."""
        return {"objective": np.asarray(self.objective(population), dtype=float),
                **{c.name: np.asarray(c.fun(population), dtype=float) for c in self.constraints}}

    def with_limit(self, name: str, upper: float) -> Problem:
        """The same problem with the upper limit of constraint or variable ``name`` set to ``upper``."""
        if name in self.variables:
            lower = self.variables[name][0]
            return replace(self, variables={**self.variables, name: (lower, float(upper))})
        if name not in {c.name for c in self.constraints}:
            raise KeyError(f"{name!r} is neither a variable nor a constraint")
        return replace(self, constraints=tuple(replace(c, upper=float(upper)) if c.name == name else c
                                               for c in self.constraints))


def named_problem(variables: Mapping[str, tuple[float, float]],
                  quantities: Mapping[str, Callable[[Population], np.ndarray]], objective: str, *,
                  sense: str = "maximise", constraints: Mapping[str, Mapping[str, float]] | None = None) -> Problem:
    """A :class:`Problem` whose objective and constraints are named entries of ``quantities``.

    ``quantities`` is the vocabulary: name -> batched function of a population (shape
    ``(n_pop,)``). ``objective`` names one of them, ``sense`` is ``"maximise"`` or
    ``"minimise"``; ``constraints`` maps names to ``{"lower": ..., "upper": ...}`` (either
    may be left out: unbounded). A constraint may also name a design variable: its limits
    narrow the variable's bounds (e.g. an absorber mass budget on ``alpha_m``). Constraints
    keep their names, so :meth:`Problem.with_limit` and :func:`epsilon_sweep` step them. An
    unknown name, sense or limit key raises ``ValueError`` naming it and the allowed ones.
    """
    def refuse(kind, name, allowed):
        raise ValueError(f"unknown {kind} {name!r}; allowed: {', '.join(allowed)}")

    if objective not in quantities:
        refuse("objective", objective, sorted(quantities))
    if sense not in ("maximise", "minimise"):
        refuse("sense", sense, ("maximise", "minimise"))
    bounds, limited = dict(variables), []
    for name, limits in (constraints or {}).items():
        if name not in quantities and name not in variables:
            refuse("constraint", name, sorted({*quantities, *variables}))
        for key in limits:
            if key not in ("lower", "upper"):
                refuse(f"limit of {name!r}", key, ("lower", "upper"))
        lower, upper = float(limits.get("lower", -np.inf)), float(limits.get("upper", np.inf))
        if name in variables:
            low, high = bounds[name]
            bounds[name] = (max(low, lower), min(high, upper))
        else:
            limited.append(Constraint(name, quantities[name], upper=upper, lower=lower))
    return Problem(bounds, quantities[objective], tuple(limited), maximise=sense == "maximise")


@dataclass(frozen=True)
class Solution:
    """Result of :func:`solve`.

    ``x``: the design, by variable name; ``objective`` (in the problem's own sense, not
    negated) and ``constraints`` (by name) evaluated there; ``feasible``: every constraint
    within its limits (to ``feasibility_tol``); ``polished``: the SLSQP polish improved on
    the evolutions and was kept; ``generations``, summed over the evolutions;
    ``evaluations``, the number of designs whose objective was evaluated; ``message``: that
    of the best refining evolution.
    """

    x: dict[str, float]
    objective: float
    constraints: dict[str, float]
    feasible: bool
    polished: bool
    generations: int
    evaluations: int
    message: str


def _violation(problem: Problem, values: Mapping[str, np.ndarray], tol: float) -> np.ndarray:
    """Largest constraint violation beyond ``tol`` (relative to the limit's magnitude, at least 1)."""
    excess = np.zeros_like(values["objective"])
    for c in problem.constraints:
        scale = max([1.0] + [abs(v) for v in (c.lower, c.upper) if np.isfinite(v)])
        beyond = np.maximum(c.lower - values[c.name], values[c.name] - c.upper) - tol * scale
        excess = np.maximum(excess, beyond)
    return excess


class _Counted:
    """The problem's functions on the optimiser's arrays ``(n_var,)`` or ``(n_var, n_pop)``.

    A 1-D ``x`` (the local polish) gives scalars / shape ``(1,)``; a 2-D one (the vectorised
    evolution) gives shape ``(n_pop,)`` / ``(1, n_pop)``. Counts the designs evaluated.
    """

    def __init__(self, problem: Problem):
        self.problem = problem
        self.evaluations = 0

    def _population(self, x):
        x = np.asarray(x, dtype=float)
        return self.problem.population(x[:, None] if x.ndim == 1 else x), x.ndim == 1

    def cost(self, x):
        population, single = self._population(x)
        value = np.asarray(self.problem.objective(population), dtype=float)
        self.evaluations += value.size
        value = -value if self.problem.maximise else value
        return float(value[0]) if single else value

    def constraint(self, c: Constraint):
        def fun(x):
            population, single = self._population(x)
            value = np.asarray(c.fun(population), dtype=float)
            return value if single else value[None, :]
        return NonlinearConstraint(fun, c.lower, c.upper, jac="3-point")  # the jacobian for the polish


def _ranked(problem: Problem, x: np.ndarray, feasibility_tol: float) -> np.ndarray:
    """Columns of ``x`` ``(n_var, n)`` best first by the feasibility rules: the least violation first,
    then the best objective (NaN last); ties keep their order."""
    values = problem.evaluate(problem.population(x))
    cost = -values["objective"] if problem.maximise else values["objective"]
    return np.lexsort((np.nan_to_num(cost, nan=np.inf), _violation(problem, values, feasibility_tol)))


def _best(problem: Problem, x: np.ndarray, feasibility_tol: float) -> int:
    """Index of the best column of ``x`` by the feasibility rules."""
    return int(_ranked(problem, x, feasibility_tol)[0])


EXPLORE = {"strategy": "rand1bin", "recombination": 0.9}
"""Settings of the exploring evolutions: ``rand1bin`` with crossover 0.9 reaches the global basin of the
absorber problems more often than scipy's default ``best1bin`` / 0.7 (``docs/models/absorber_design.md``)."""
REFINE = {"strategy": "best1bin", "recombination": 0.7}
"""Settings of the refining evolutions (scipy's defaults): they work around their best member."""


def _leaders(problem: Problem, x: np.ndarray, count: int, radius: float, feasibility_tol: float) -> np.ndarray:
    """Up to ``count`` columns of ``x`` ``(n_var, n)``, best first by the feasibility rules, each farther
    than ``radius`` (a share of every variable's range, max-norm) from the better ones taken."""
    lower, upper = np.array(list(problem.variables.values()), dtype=float).T
    unit = (x - lower[:, None]) / np.where(upper > lower, upper - lower, 1.0)[:, None]
    taken: list[int] = []
    for j in _ranked(problem, x, feasibility_tol):
        if len(taken) < count and all(np.max(np.abs(unit[:, j] - unit[:, k])) > radius for k in taken):
            taken.append(int(j))
    return x[:, taken]


def solve(problem: Problem, *, seed: int, restarts: int = 1, refine: int = 2, popsize: int = 10,
          explore_tol: float = 1e-2, tol: float = 1e-6, cloud: float = 0.05, maxiter: int = 1000,
          starts: Population | None = None, continue_from: Population | None = None, polish: bool = True,
          feasibility_tol: float = 1e-9) -> Solution:
    """Differential evolution (vectorised): exploring runs, refining runs, then an SLSQP polish.

    1. Exploration: ``restarts`` independent evolutions (:data:`EXPLORE`) over the bounds,
       stopped at the loose relative tolerance ``explore_tol`` (none with ``restarts=0``).
    2. Refinement: the best ``refine`` distinct designs (farther apart than ``cloud``)
       among the explored ones, as many among ``starts``, and every design of
       ``continue_from`` (e.g. the optima of neighbouring problems) each seed an evolution
       (:data:`REFINE`) to the relative tolerance ``tol`` whose initial population is the
       design and a cloud around it (uniform, half-width ``cloud`` times each variable's
       range): a local search that follows a narrow, non-smooth ridge where a gradient
       method stalls. The result is never worse than the best of these designs.
    3. Polish: SLSQP (central-difference gradients) from the best refined design, under the
       same bounds and constraints.

    The best of all these designs is returned (feasibility first). A narrow global optimum
    beside a broad secondary one (the absorber problems) is missed by a single exploring
    evolution now and then: ``restarts`` and good ``starts`` lower the odds. ``popsize``:
    population per variable (``popsize * n_var`` designs); ``maxiter``: most generations per
    evolution; ``starts`` and ``continue_from`` are populations (designs outside the bounds
    are ignored, respectively moved onto them); ``feasibility_tol``: constraint tolerance
    relative to the limit's magnitude (at least 1). The tolerances compare the spread of the
    population's objective values with their mean. Seeds are drawn from ``seed``: the same
    ``seed`` gives the same result.
    """
    counted = _Counted(problem)
    lower, upper = np.array(list(problem.variables.values()), dtype=float).T
    n_pop = popsize * len(lower)
    constraints = [counted.constraint(c) for c in problem.constraints  # an unlimited one constrains nothing
                   if np.isfinite(c.lower) or np.isfinite(c.upper)]

    def evolve(run_seed, run_tol, settings, init="latinhypercube"):
        return differential_evolution(counted.cost, list(zip(lower, upper)), seed=int(run_seed), popsize=popsize,
                                      maxiter=maxiter, tol=run_tol, polish=False, updating="deferred",
                                      vectorized=True, constraints=constraints, init=init, **settings)

    def within(population, clip):
        x = np.array([np.atleast_1d(np.asarray(population[n], dtype=float)) for n in problem.names])
        if clip:
            return np.clip(x, lower[:, None], upper[:, None])
        return x[:, ((x >= lower[:, None]) & (x <= upper[:, None])).all(axis=0)]

    rng = np.random.default_rng(np.random.SeedSequence(seed))
    explored = [evolve(rng.integers(2**32), explore_tol, EXPLORE) for _ in range(restarts)]
    candidates, leaders = np.empty((len(lower), 0)), []
    for group, chosen in (({n: [run.x[k] for run in explored] for k, n in enumerate(problem.names)}, True),
                          (starts, True), (continue_from, False)):
        known = within(group, clip=group is continue_from) if group is not None else np.empty((len(lower), 0))
        if known.size:
            candidates = np.hstack([candidates, known])
            leaders.append(_leaders(problem, known, refine, cloud, feasibility_tol) if chosen else known)
    if not leaders:
        raise ValueError("nothing to refine: no restarts and no starts within the bounds")
    refined = []
    for leader in np.hstack(leaders).T:
        run_seed = rng.integers(2**32)
        offsets = np.random.default_rng(run_seed).uniform(-cloud, cloud, size=(n_pop, len(lower)))
        init = np.clip(leader + offsets * (upper - lower), lower, upper)
        init[0] = leader
        refined.append(evolve(run_seed, tol, REFINE, init=init))
    designs = [*candidates.T, *(run.x for run in refined)]
    best_refined = refined[_best(problem, np.stack([run.x for run in refined], axis=1), feasibility_tol)]
    polished = None
    if polish:
        # central differences: with forward ones SLSQP stops short of tight tolerances (line search fails)
        local = minimize(counted.cost, best_refined.x, method="SLSQP", jac="3-point", bounds=Bounds(lower, upper),
                         constraints=constraints, options={"ftol": 1e-12, "maxiter": 200})
        if local.success:
            polished = np.clip(local.x, lower, upper)
            designs.append(polished)
    best = designs[_best(problem, np.stack(designs, axis=1), feasibility_tol)]
    values = problem.evaluate(problem.population(best[:, None]))
    return Solution(
        x={n: float(v) for n, v in zip(problem.names, best)},
        objective=float(values["objective"][0]),
        constraints={c.name: float(values[c.name][0]) for c in problem.constraints},
        feasible=bool(_violation(problem, values, feasibility_tol)[0] == 0.0),
        polished=best is polished,
        generations=sum(int(run.nit) for run in (*explored, *refined)), evaluations=counted.evaluations,
        message=best_refined.message,
    )


def meets(problem: Problem, values: Mapping[str, np.ndarray], *, variables=None, bound_rtol: float = 0.0,
          limit_tol: float = 0.0) -> np.ndarray:
    """Which of a batch of evaluated designs lie within the bounds of ``variables`` (default: all of the
    problem's) and meet every constraint's limits.

    ``values``: name -> array over the designs, holding those variables and each constraint's quantity
    (e.g. recomputed by a plain study). ``bound_rtol`` widens each bound by that fraction of itself;
    ``limit_tol`` each limit by that fraction of its size (at least 1; the upper limit's if finite).
    """
    names = problem.variables if variables is None else variables
    ok = np.ones(np.shape(next(iter(values.values()))), dtype=bool)
    for v in names:
        lo, hi = problem.variables[v]
        ok &= (values[v] >= lo * (1 - bound_rtol)) & (values[v] <= hi * (1 + bound_rtol))
    for c in problem.constraints:
        slack = limit_tol * max(1.0, abs(c.upper) if np.isfinite(c.upper) else abs(c.lower))
        ok &= (values[c.name] >= c.lower - slack) & (values[c.name] <= c.upper + slack)
    return ok


def best_within_limits(problem: Problem, objective_values, admissible, budget_values=None, budget_limits=(np.inf,)):
    """For each of ``budget_limits``, the best of a batch of designs by ``objective_values`` (in the problem's
    sense) among those ``admissible`` (e.g. :func:`meets`) whose ``budget_values`` do not exceed the limit
    (without a budget: the best admissible design, one limit).

    Returns ``(index, found, best_objective)`` over the limits: the best design's index, whether one
    qualified, and its objective (NaN where none did).
    """
    objective_values = np.asarray(objective_values, dtype=float)
    sign = 1.0 if problem.maximise else -1.0
    budget = np.zeros(objective_values.shape) if budget_values is None else np.asarray(budget_values)
    allowed = admissible & (budget <= np.asarray(budget_limits, dtype=float)[:, None])
    score = np.where(allowed, sign * objective_values, -np.inf)
    best, found = score.argmax(axis=1), np.isfinite(score.max(axis=1))
    return best, found, np.where(found, objective_values[best], np.nan)


def limits_text(problem: Problem) -> dict[str, str]:
    """The problem's constraints and bounds as text (dataset attributes): ``constraints`` (``"none"`` if it has
    none) and ``bounds``."""
    return {"constraints": "; ".join(f"{c.name} in [{c.lower:g}, {c.upper:g}]" for c in problem.constraints)
            or "none",
            "bounds": "; ".join(f"{v} in [{lo:g}, {hi:g}]" for v, (lo, hi) in problem.variables.items())}


def front_rows(key: str, point, objective: str, units: str, *, within: str, plain: str, study: str,
               thesis_case: str, thesis_table: str) -> list[tuple]:
    """The findings rows of one point of a design front: the optimum by the plain study, the optimiser's value
    minus it, the best thesis case within the same limits and the gain over it, as ``(id, statement, value, unit,
    note)`` with ids ``<key>.optimum``, ``.verified``, ``.thesis_best``, ``.gain``.

    ``point``: the front's dataset at that point (``objective``, ``verified_<objective>``, ``feasible``,
    ``thesis_best_case``, ``thesis_best_objective``, ``gain``); ``within``: the limit as text (``"with alpha_m <=
    0.01"``); ``plain``: the optimum's note (design and plain study); ``study``: the plain study's name (``"plain S3
    study"``); ``thesis_case``, ``thesis_table``: how the thesis case and its table are named (``"Table 3-5 case"``,
    ``"Table 3-5"``).
    """
    verified = float(point[f"verified_{objective}"])
    best = str(point["thesis_best_case"].values)
    return [
        (f"{key}.optimum", f"best {objective} {within}", verified, units,
         f"{plain}; meets the limits: {'yes' if int(point['feasible']) else 'no'}"),
        (f"{key}.verified", f"optimiser's value minus the {study}'s", float(point[objective]) - verified, units, ""),
        (f"{key}.thesis_best", f"best {thesis_case} {within}", float(point["thesis_best_objective"]), units,
         best or "no case meets the constraints"),
        (f"{key}.gain", f"optimum minus best {thesis_table} case (in the objective's sense)", float(point["gain"]),
         units, f"ratio {verified / float(point['thesis_best_objective']):.4f}" if best else ""),
    ]


def nondominated(values, maximise) -> np.ndarray:
    """Mask of the non-dominated rows of a batch of evaluated designs.

    ``values`` has shape ``(n_designs, n_objectives)``; ``maximise[k]`` says whether
    objective ``k`` is maximised (else minimised). A design is dominated when another is
    at least as good in every objective and strictly better in one. Rows with a NaN are
    never non-dominated. Cost ``O(n^2 n_objectives)``, done in blocks of rows.
    """
    v = np.asarray(values, dtype=float)
    v = np.where(np.asarray(maximise, dtype=bool), -v, v)  # all minimised
    finite = ~np.isnan(v).any(axis=1)
    w = v[finite]
    dominated = np.zeros(w.shape[0], dtype=bool)
    block = max(1, 2**22 // max(1, w.size))
    for start in range(0, w.shape[0], block):
        rows = w[start:start + block, None, :]
        no_worse = (w[None, :, :] <= rows).all(axis=-1)
        better = (w[None, :, :] < rows).any(axis=-1)
        dominated[start:start + block] = (no_worse & better).any(axis=-1)
    mask = np.zeros(v.shape[0], dtype=bool)
    mask[np.flatnonzero(finite)[~dominated]] = True
    return mask


def _nearest(solved, here, side):
    """Keys of the solved points nearest ``here`` on one side: every limit no larger (``side=-1``) or no
    smaller (``+1``), and no other such point between. ``solved`` maps keys to limit vectors."""
    beside = {k: lim for k, lim in solved.items() if (side * (lim - here) >= 0).all() and (lim != here).any()}
    return [k for k, lim in beside.items()
            if not any((side * (other - lim) <= 0).all() and (other != lim).any() for other in beside.values())]


def _better(problem: Problem, new: Solution, old: Solution) -> bool:
    if new.feasible != old.feasible:
        return new.feasible
    gain = new.objective - old.objective
    return bool((gain if problem.maximise else -gain) > 1e-9 * max(1.0, abs(old.objective)))


def epsilon_sweep(problem: Problem, limits: Mapping[str, object], *, passes: int = 3,
                  **solve_options) -> dict[str, np.ndarray]:
    """Epsilon-constraint sweep: re-solve ``problem`` with upper limits stepped over a range.

    ``limits`` maps constraint or variable names (see :meth:`Problem.with_limit`) to arrays
    of upper limits, broadcast against each other to the sweep's shape; ``solve_options``
    go to :func:`solve` (``seed`` is required). A narrow optimum found at one point is
    followed along the front (:func:`solve`'s ``continue_from``):

    1. tightest point first, each point solved in full, continuing from the optima of its
       nearest tighter points (every limit no larger, none between);
    2. up to ``passes`` further passes, alternately loosest and tightest first: a point is
       refined again (no exploration) from the optima of its nearest tighter and looser
       points that changed in the previous pass and lie elsewhere (farther than
       :func:`solve`'s ``cloud``), and keeps the result if it is better; the passes stop
       when none improves;
    3. each point takes the best optimum among the points whose limits are all no larger
       (feasible there), so the front never gets worse where a limit is relaxed.

    Returns arrays of the sweep's shape: each variable's optimum, ``objective``, each
    constraint's value, ``feasible`` and ``evaluations`` (over all its solves).
    """
    names = list(limits)
    grids = np.broadcast_arrays(*(np.asarray(limits[n], dtype=float) for n in names))
    shape = grids[0].shape
    points = [np.unravel_index(flat, shape) for flat in np.lexsort([g.ravel() for g in grids[::-1]])]
    here = {index: np.array([g[index] for g in grids]) for index in points}  # tightest first: lexicographic
    problems = {}
    for index in points:
        problems[index] = problem
        for name, value in zip(names, here[index]):
            problems[index] = problems[index].with_limit(name, value)
    lower, upper = np.array(list(problem.variables.values()), dtype=float).T
    cloud = solve_options.get("cloud", 0.05)

    def unit(x):
        return (np.array([x[n] for n in problem.names]) - lower) / np.where(upper > lower, upper - lower, 1.0)

    def stack(designs):
        return {n: [x[n] for x in designs] for n in problem.names} if designs else None

    best: dict = {}
    evaluations = dict.fromkeys(points, 0)
    for index in points:
        tighter = [best[k].x for k in _nearest({k: here[k] for k in best}, here[index], -1)]
        best[index] = solve(problems[index], continue_from=stack(tighter), **solve_options)
        evaluations[index] += best[index].evaluations
    refine_options = {**solve_options, "restarts": 0, "starts": None}
    changed = set(points)
    for sweep in range(passes):
        improved = set()
        for index in points[::-1] if sweep % 2 == 0 else points:
            around = [k for side in (-1, 1) for k in _nearest(here, here[index], side) if k in changed]
            elsewhere = [best[k].x for k in around if np.max(np.abs(unit(best[k].x) - unit(best[index].x))) > cloud]
            if elsewhere:
                sol = solve(problems[index], continue_from=stack(elsewhere), **refine_options)
                evaluations[index] += sol.evaluations
                if _better(problem, sol, best[index]):
                    best[index] = sol
                    improved.add(index)
        changed = improved
        if not changed:
            break
    keys = [*problem.names, "objective", *(c.name for c in problem.constraints), "feasible"]
    out = {k: np.empty(shape, dtype=bool if k == "feasible" else float) for k in keys}
    out["evaluations"] = np.empty(shape)
    for index in points:
        tighter = [best[k] for k in points if (here[k] <= here[index]).all() and best[k].feasible]
        pick = max(tighter, key=lambda s: s.objective if problem.maximise else -s.objective, default=best[index])
        row = {**pick.x, "objective": pick.objective, **pick.constraints, "feasible": pick.feasible,
               "evaluations": evaluations[index]}
        for k in [*keys, "evaluations"]:
            out[k][index] = row[k]
    return out
