"""Beyond the thesis: design of the radial absorber on the S5 aeroelastic response (thesis 7.2.2 and 7.2.4).

The model is the elastic BO-105-type hingeless blade of thesis Chapter 5 with the radial absorber, in
forward flight at the controls and orientation of its baseline propulsive trim (mu = 0.35, held for
every design, as S5 holds them; :class:`rotorabs.studies.beyond_vibration.FlightCase`): harmonic
balance of the modal equations with the strip-theory airloads, hub loads of the four-bladed rotor
by force summation. Design variables (all nondimensional): ``a`` (absorber station / R), ``zeta_a``
(absorber damping ratio), ``alpha_m`` (absorber mass / blade mass, the blade mass scaled by
``1 - alpha_m``) and ``alpha_f`` (absorber rotating frequency / the baseline blade's first rotating lag
frequency ``nu_lag``); the static offset is S5's 2.5 % R.

The vocabulary of objectives and constraints (:data:`QUANTITY_ATTRS`, resolved by
:func:`rotorabs.design.named_problem`):

* ``hub_load_index`` (lbf): the N_b/rev hub load index at the flight condition,
  ``sqrt(|F_4|^2 + |M_4|^2 / R^2)`` (:func:`rotorabs.studies.beyond_vibration.hub_load_index`);
* ``absorber_stroke`` (1): the largest absorber excursion ``max |x| / R`` about its static offset over
  a revolution at the flight condition (:func:`rotorabs.studies.beyond_vibration.absorber_stroke`): the
  absolute stroke the device needs on either side;
* the in-vacuo modal quantities of the elastic blade, ``elastic_lag_damping_ratio``,
  ``elastic_min_damping_ratio`` and ``stiffness_ratio``
  (:func:`rotorabs.studies.beyond_elastic_design.quantities`, one batched eigen-analysis per population);
* ``alpha_m`` (1), the absorber mass budget, as a constraint (it narrows the bounds).

The response is not batched: each design is one harmonic-balance solve (about 10 ms on the 2-core
machine), so a population is a loop over its designs, its results kept per design.
:func:`response_design` runs no exploring evolution by default: the thesis' Table 5-3 cases
(``alpha_f = 1``) are evaluated, the best of them (within the limits if any is) seeds one refining
evolution, and the optimum is recomputed by the plain study at it
(:func:`rotorabs.studies.beyond_vibration.vibration_sweep`, the same response code; its lag damping by
:func:`rotorabs.studies.s5_modes.lag_damping`); :func:`findings` states the change against the best
thesis case under the same limits and against the blade without absorber.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import xarray as xr

from rotorabs import design, failures
from rotorabs.claims import findings_frame
from rotorabs.datasets import variable
from rotorabs.studies import beyond_elastic_design as elastic
from rotorabs.studies import beyond_vibration as vibration
from rotorabs.studies.grid import labelled_coordinate

__all__ = ["VARIABLES", "QUANTITY_ATTRS", "OBJECTIVES", "CONSTRAINTS", "DEFAULT_OBJECTIVE", "DEFAULT_CONSTRAINTS",
           "quantities", "response_problem", "plain_quantities", "response_design", "response_front", "findings",
           "front_findings"]

VARIABLES = elastic.VARIABLES
"""The design variables ``a, zeta_a, alpha_m, alpha_f`` (those of the elastic-blade design)."""
RESPONSE_ATTRS = {
    "hub_load_index": ("lbf", "N_b/rev hub load index sqrt(|F|^2 + |M|^2 / R^2) at the flight condition"),
    "absorber_stroke": ("1", "largest absorber excursion |x| / R about its static offset over a revolution at the "
                             "flight condition"),
}
QUANTITY_ATTRS = {**RESPONSE_ATTRS, **elastic.QUANTITY_ATTRS}
"""Units and long names of the quantities of :func:`quantities`."""
OBJECTIVES = (*RESPONSE_ATTRS, *elastic.OBJECTIVES)
"""Names an objective may take (``stiffness_ratio`` is a constraint only, as in the elastic-blade design)."""
CONSTRAINTS = (*QUANTITY_ATTRS, "alpha_m")
"""Names a constraint may take (``alpha_m``: the absorber mass budget, a bound)."""
DEFAULT_OBJECTIVE = {"name": "hub_load_index", "sense": "minimise"}
"""The objective of :func:`response_design` unless given: the least 4/rev hub loads."""
DEFAULT_CONSTRAINTS = {"elastic_lag_damping_ratio": {"lower": vibration.REQUIRED_DAMPING},
                       "absorber_stroke": {"upper": elastic.s5_modes.STATIC_OFFSET}}
"""The limits of :func:`response_design` unless given: the lag damping of
:data:`rotorabs.studies.beyond_vibration.REQUIRED_DAMPING` and a stroke within the static offset (the mass
never passes its spring's unloaded position)."""


def _arrays(population):
    return [np.atleast_1d(np.asarray(population[v], dtype=float)) for v in VARIABLES]


def quantities(trim, rotor="bo105", n_elements=6, n_modes=8, n_harmonics=5, n_psi=72) -> dict:
    """The vocabulary: name -> function of a population (:data:`VARIABLES` -> ``(n_pop,)``).

    ``trim``: a :func:`rotorabs.studies.s5_response.bo105_baseline_trim` dataset; ``rotor``, ``n_elements``,
    ``n_modes``, ``n_harmonics`` and ``n_psi`` as in :func:`rotorabs.studies.beyond_vibration.vibration_sweep`.
    The response quantities are solved design by design and kept per design (the optimiser asks for the
    objective and each constraint of a population separately, and for subsets of it).
    """
    return _vocabulary(vibration.flight_case(trim, rotor, n_elements, n_modes, n_harmonics, n_psi))


def _vocabulary(case: vibration.FlightCase) -> dict:
    """:func:`quantities` of the rotor and flight condition of ``case``."""
    solved = {}  # design -> (hub load index, stroke): the optimiser asks for the constraints and the objective
    # of a population in separate calls, and for subsets of it

    def response(design_values):
        if design_values not in solved:
            a, zeta_a, alpha_m, alpha_f = design_values
            with failures.case("response design", a=a, zeta_a=zeta_a, alpha_m=alpha_m, alpha_f=alpha_f):
                out = case.response(a, zeta_a, alpha_m, alpha_f)
            solved[design_values] = (case.hub_load_index(out), vibration.absorber_stroke(out))
        return solved[design_values]

    def quantity(k):
        return lambda population: np.array([response(d)[k] for d in zip(*(v.tolist() for v in _arrays(population)))])

    return {"hub_load_index": quantity(0), "absorber_stroke": quantity(1),
            **elastic.quantities(case.setup.rotor, case.setup.n_elements)}


def response_problem(trim, bounds, *, objective="hub_load_index", sense="minimise", constraints=None,
                     **model) -> design.Problem:
    """The design problem named by the vocabulary (:func:`quantities`, :data:`CONSTRAINTS`).

    ``bounds``: ``(lower, upper)`` of each of :data:`VARIABLES`; ``objective``, ``sense``, ``constraints``
    (name -> ``{lower, upper}``) as in :func:`rotorabs.design.named_problem`, which refuses an unknown name
    with the allowed ones; ``model``: the model arguments of :func:`quantities`.
    """
    return _problem(quantities(trim, **model), bounds, objective, sense, constraints)


def _problem(vocabulary, bounds, objective, sense, constraints):
    if sorted(bounds) != sorted(VARIABLES):
        raise ValueError(f"bounds must name each of {VARIABLES} once, not {sorted(bounds)}")
    if objective not in OBJECTIVES:
        raise ValueError(f"unknown objective {objective!r}; allowed: {', '.join(OBJECTIVES)}")
    return design.named_problem({v: tuple(bounds[v]) for v in VARIABLES}, vocabulary, objective, sense=sense,
                                constraints=constraints)


def plain_quantities(trim, designs: pd.DataFrame, **model) -> dict:
    """The quantities of :func:`quantities` at each row of ``designs`` (columns :data:`VARIABLES`) recomputed by the
    plain studies, one design at a time: the response ones by
    :func:`rotorabs.studies.beyond_vibration.vibration_sweep` at that design (the same harmonic-balance code, outside
    the optimiser's per-design cache; the independent check of that code at ``alpha_f = 1`` is the S5 absorber
    sweep, in the tests), the modal ones by :func:`rotorabs.studies.beyond_elastic_design.plain_quantities`
    (:func:`rotorabs.studies.s5_modes.lag_damping`: its own baseline, tuning and mode labelling)."""
    out = {k: [] for k in RESPONSE_ATTRS}
    for a, zeta_a, alpha_m, alpha_f in designs[list(VARIABLES)].itertuples(index=False):
        ds = vibration.vibration_sweep([alpha_f], [a], zeta_a, alpha_m, trim=trim, **model)
        for k in RESPONSE_ATTRS:
            out[k].append(float(ds[k].squeeze()))
    modal = elastic.plain_quantities(designs, rotor=model.get("rotor", "bo105"),
                                     n_elements=model.get("n_elements", 6))
    return {**{k: np.array(v) for k, v in out.items()}, **modal}


def _variables(values: dict, dims, prefix: str) -> dict[str, xr.Variable]:
    return {f"{prefix}{k}": variable(values[k], dims, *attrs)
            for k, attrs in {**elastic.VARIABLE_ATTRS, **QUANTITY_ATTRS}.items() if k in values}


def _thesis_designs(thesis_cases, problem, restarts):
    """The thesis cases (``{a, zeta_a, alpha_m}`` lists, default Table 5-3, their product at ``alpha_f = 1``) as a
    population, and their labels; with ``restarts = 0`` one of them must lie within ``problem``'s bounds (it seeds
    the refining evolution)."""
    thesis_cases = elastic.TABLE_5_3_ELASTIC if thesis_cases is None else thesis_cases
    if sorted(thesis_cases) != ["a", "alpha_m", "zeta_a"]:
        raise ValueError(f"thesis_cases must name a, zeta_a and alpha_m once each, not {sorted(thesis_cases)}")
    grid = {v: np.asarray(c, dtype=float) for v, c in thesis_cases.items()}
    mesh = np.meshgrid(*(grid[v] for v in ("a", "zeta_a", "alpha_m")), indexing="ij")
    thesis = {"a": mesh[0].ravel(), "zeta_a": mesh[1].ravel(), "alpha_m": mesh[2].ravel(),
              "alpha_f": np.ones(mesh[0].size)}
    inside = design.meets(design.Problem(problem.variables, problem.objective), thesis)
    if restarts == 0 and not inside.any():
        raise ValueError(f"no thesis case lies within the bounds ({design.limits_text(problem)['bounds']}) to seed "
                         "the refining evolution: widen the bounds or set restarts >= 1")
    labels = [f"a{a:g}_zeta{z:g}_alpha_m{m:g}" for a, z, m in zip(thesis["a"], thesis["zeta_a"], thesis["alpha_m"],
                                                                  strict=True)]
    return thesis, labels


def response_design(trim, *, bounds, objective=None, constraints=None, thesis_cases=None, rotor="bo105",
                    n_elements=6, n_modes=8, n_harmonics=5, n_psi=72, seed=0, restarts=0, tol=1e-4, popsize=3,
                    refine=1, maxiter=30, polish=False) -> xr.Dataset:
    """The absorber that best meets the response objective, the Table 5-3 cases beside it.

    ``trim``: a :func:`rotorabs.studies.s5_response.bo105_baseline_trim` dataset (the flight condition);
    ``bounds``, ``objective`` (``{name, sense}``, default :data:`DEFAULT_OBJECTIVE`), ``constraints``
    (default :data:`DEFAULT_CONSTRAINTS`; ``{}``: none) as in :func:`response_problem`; ``thesis_cases``:
    ``{a, zeta_a, alpha_m}`` lists whose product at ``alpha_f = 1`` is the thesis grid (default
    :data:`rotorabs.studies.beyond_elastic_design.TABLE_5_3_ELASTIC`), evaluated and among the optimiser's
    starts; the model arguments as in :func:`quantities`; ``seed``, ``restarts``, ``tol``, ``popsize``,
    ``refine``, ``maxiter`` and ``polish`` go to :func:`rotorabs.design.solve`.

    Variables: the design (scalars) and every quantity there, ``verified_*`` by the plain studies
    (:func:`plain_quantities`), ``feasible``; over
    ``thesis_case`` the cases and their quantities (``thesis_*``), ``thesis_feasible``; ``thesis_best_case``
    and ``thesis_best_objective``, the best thesis case meeting the limits (bounds included), ``gain`` the
    verified objective beyond it (in the objective's sense); ``baseline_hub_load_index`` of the blade without
    absorber. With ``restarts = 0`` at least one thesis case must lie within the bounds (it seeds the refining
    evolution); if none meets the limits, the least violating one seeds it and ``thesis_best_case`` is empty.
    """
    objective = {**DEFAULT_OBJECTIVE, **(objective or {})}
    if sorted(objective) != ["name", "sense"]:
        raise ValueError(f"objective takes name and sense, not {sorted(objective)}")
    constraints = DEFAULT_CONSTRAINTS if constraints is None else constraints
    model = {"rotor": rotor, "n_elements": n_elements, "n_modes": n_modes, "n_harmonics": n_harmonics,
             "n_psi": n_psi}
    case = vibration.flight_case(trim, **model)
    vocabulary = _vocabulary(case)  # one instance: the problem's evaluations share its kept responses
    problem = _problem(vocabulary, bounds, objective["name"], objective["sense"], constraints)
    sense, objective = objective["sense"], objective["name"]
    thesis, labels = _thesis_designs(thesis_cases, problem, restarts)
    thesis_values = {**thesis, **{k: f(thesis) for k, f in vocabulary.items()}}
    feasible_thesis = design.meets(problem, thesis_values)
    solution = design.solve(problem, seed=seed, restarts=restarts, tol=tol, popsize=popsize, refine=refine,
                            maxiter=maxiter, polish=polish, starts=thesis)  # ranked feasible first
    optimum = {v: np.array([solution.x[v]]) for v in VARIABLES}
    at_optimum = {**optimum, **{k: f(optimum) for k, f in vocabulary.items()}}
    verified = plain_quantities(trim, pd.DataFrame(optimum), **model)
    best, has_best, best_objective = design.best_within_limits(problem, thesis_values[objective], feasible_thesis)
    sign = 1.0 if problem.maximise else -1.0
    units, name = QUANTITY_ATTRS[objective]
    flags = {"flag_values": np.array([0, 1], dtype="i1"), "flag_meanings": "infeasible feasible"}
    cases = ("thesis_case",)
    data = {
        **_variables({k: v[0] for k, v in at_optimum.items()}, (), ""),
        **_variables({k: v[0] for k, v in verified.items()}, (), "verified_"),
        "feasible": variable(np.int8(solution.feasible), (), "1", "the design meets every limit", **flags),
        **_variables(thesis_values, cases, "thesis_"),
        "thesis_feasible": variable(feasible_thesis.astype("i1"), cases, "1", "the Table 5-3 case lies within the "
                                    "bounds and meets the constraints", **flags),
        "thesis_best_case": variable(labels[int(best[0])] if has_best[0] else "", (), "1",
                                     "Table 5-3 case of the best objective within the bounds and the constraints "
                                     "(empty: none)"),
        "thesis_best_objective": variable(float(best_objective[0]), (), units, f"{name}, best such Table 5-3 case"),
        "gain": variable(sign * (verified[objective][0] - best_objective[0]), (), units,
                         f"design beyond the best such Table 5-3 case, {objective} by the plain study (positive: "
                         "better)"),
        "baseline_hub_load_index": variable(case.hub_load_index(case.response()), (), "lbf",
                                            "N_b/rev hub load index of the blade without absorber"),
        "nu_lag": variable(case.setup.nu_lag, (), "1", "baseline first rotating lag frequency (/rev), the reference "
                           "of alpha_f"),
    }
    coords = {"thesis_case": labelled_coordinate("thesis_case", labels, "Table 5-3 absorber case (a, zeta_a, "
                                                 "alpha_m; alpha_f = 1)")}
    attrs = {"rotor": case.setup.name, "objective": objective, "sense": sense, **design.limits_text(problem),
             "flight_condition": "baseline propulsive trim of the trim dataset (controls and orientation held)",
             "optimiser_seed": seed, "optimiser_restarts": restarts, "optimiser_tol": tol,
             "optimiser_options": f"popsize={popsize}, refine={refine}, maxiter={maxiter}, polish={polish}",
             "optimiser_evaluations": int(solution.evaluations), "optimiser_generations": int(solution.generations)}
    return xr.Dataset(data, coords=coords, attrs=attrs)


def response_front(trim, *, bounds, hub_load_limits, constraints=None, thesis_cases=None, rotor="bo105",
                   n_elements=6, n_modes=8, n_harmonics=5, n_psi=72, seed=0, tol=1e-3, popsize=3, refine=1,
                   maxiter=15, passes=0, polish=False) -> xr.Dataset:
    """The trade-off front of lag damping against the 4/rev hub loads, every absorber variable free.

    The largest ``elastic_lag_damping_ratio`` with ``hub_load_index`` at most each of the ascending
    ``hub_load_limits`` (lbf; epsilon constraints, :func:`rotorabs.design.epsilon_sweep`, tightest first, each
    point continuing from the tighter ones' optima; no exploring evolution, the thesis cases among the starts) and
    ``constraints`` (default: the stroke limit of :data:`DEFAULT_CONSTRAINTS`); ``bounds``, ``thesis_cases``, the
    model arguments and the optimiser's as in :func:`response_design` (``passes`` as in the sweep).

    Variables over ``hub_load_limit``: the front's design, its quantities and ``feasible``, ``verified_*``
    recomputed by the plain studies (:func:`plain_quantities`); over ``thesis_case`` the cases and their
    quantities (``thesis_*``) and ``thesis_on_front``, the cases no other case beats in both lag damping and hub
    loads among those meeting ``constraints``; over ``hub_load_limit`` also ``thesis_best_case`` and
    ``thesis_best_elastic_lag_damping_ratio``, the thesis case of most lag damping within each limit;
    ``baseline_hub_load_index``.
    """
    limits = np.asarray(hub_load_limits, dtype=float)
    if limits.ndim != 1 or not limits.size or np.any(np.diff(limits) <= 0):
        raise ValueError(f"hub_load_limits must ascend strictly, not {hub_load_limits}")
    constraints = {k: v for k, v in DEFAULT_CONSTRAINTS.items() if k == "absorber_stroke"} if constraints is None \
        else constraints
    if "hub_load_index" in constraints:
        raise ValueError("hub_load_index is the front's swept limit (hub_load_limits), not a constraint here")
    model = {"rotor": rotor, "n_elements": n_elements, "n_modes": n_modes, "n_harmonics": n_harmonics,
             "n_psi": n_psi}
    case = vibration.flight_case(trim, **model)
    vocabulary = _vocabulary(case)
    base = _problem(vocabulary, bounds, "elastic_lag_damping_ratio", "maximise", constraints)
    problem = _problem(vocabulary, bounds, "elastic_lag_damping_ratio", "maximise",
                       {**constraints, "hub_load_index": {"upper": float(limits[-1])}})
    thesis, labels = _thesis_designs(thesis_cases, problem, 0)
    thesis_values = {**thesis, **{k: f(thesis) for k, f in vocabulary.items()}}
    swept = design.epsilon_sweep(problem, {"hub_load_index": limits}, seed=seed, restarts=0, tol=tol,
                                 popsize=popsize, refine=refine, maxiter=maxiter, passes=passes, polish=polish,
                                 starts=thesis)
    front = {v: swept[v] for v in VARIABLES}
    at_front = {**front, **{k: f(front) for k, f in vocabulary.items()}}
    verified = plain_quantities(trim, pd.DataFrame(front), **model)
    within = design.meets(base, thesis_values)
    best, has_best, best_damping = design.best_within_limits(base, thesis_values["elastic_lag_damping_ratio"], within,
                                                             thesis_values["hub_load_index"], limits)
    points = np.column_stack([thesis_values["elastic_lag_damping_ratio"], thesis_values["hub_load_index"]])
    on_front = np.zeros(within.size, dtype=bool)
    on_front[within] = design.nondominated(points[within], [True, False])
    dims, cases = ("hub_load_limit",), ("thesis_case",)
    flags = {"flag_values": np.array([0, 1], dtype="i1"), "flag_meanings": "infeasible feasible"}
    data = {
        **_variables(at_front, dims, ""),
        **_variables(verified, dims, "verified_"),
        "feasible": variable(swept["feasible"].astype("i1"), dims, "1", "the front design meets every limit", **flags),
        **_variables(thesis_values, cases, "thesis_"),
        "thesis_on_front": variable(on_front.astype("i1"), cases, "1", "no other Table 5-3 case meeting the "
                                    "constraints has both more lag damping and lower hub loads",
                                    flag_values=np.array([0, 1], dtype="i1"), flag_meanings="dominated non_dominated"),
        "thesis_best_case": variable(np.where(has_best, np.array(labels)[best], ""), dims, "1",
                                     "Table 5-3 case of the most lag damping with hub loads within the limit, meeting "
                                     "the constraints (empty: none)"),
        "thesis_best_elastic_lag_damping_ratio": variable(best_damping, dims, "1", "lag damping of that case"),
        "baseline_hub_load_index": variable(case.hub_load_index(case.response()), (), "lbf",
                                            "N_b/rev hub load index of the blade without absorber"),
    }
    coords = {"hub_load_limit": variable(limits, dims, "lbf", "upper limit of the N_b/rev hub load index"),
              "thesis_case": labelled_coordinate("thesis_case", labels, "Table 5-3 absorber case (a, zeta_a, "
                                                 "alpha_m; alpha_f = 1)")}
    attrs = {"rotor": case.setup.name, "objective": "elastic_lag_damping_ratio", "sense": "maximise",
             **design.limits_text(base),
             "flight_condition": "baseline propulsive trim of the trim dataset (controls and orientation held)",
             "optimiser_seed": seed, "optimiser_tol": tol,
             "optimiser_options": f"popsize={popsize}, refine={refine}, maxiter={maxiter}, passes={passes}, "
                                  f"polish={polish}",
             "optimiser_evaluations": int(swept["evaluations"].sum())}
    return xr.Dataset(data, coords=coords, attrs=attrs)


def findings(ds: xr.Dataset) -> pd.DataFrame:
    """The response design results as statements with numbers: columns ``id, statement, value, unit, note``."""
    objective, units = ds.attrs["objective"], ds[ds.attrs["objective"]].attrs["units"]
    value = float(ds[f"verified_{objective}"])
    design_text = ", ".join(f"{v} = {float(ds[v]):.4f}" for v in VARIABLES)
    best = str(ds["thesis_best_case"].values)
    base = float(ds["baseline_hub_load_index"])
    rows = [
        ("beyond.response_design.problem", "objective and constraints", f"{ds.attrs['sense']} {objective}", "",
         f"constraints: {ds.attrs['constraints']}; bounds: {ds.attrs['bounds']}; {ds.attrs['rotor']} blade at its "
         f"{ds.attrs['flight_condition']}"),
        ("beyond.response_design.optimum", f"best {objective}", value, units,
         f"{design_text}; plain study (vibration_sweep at the design); meets the limits: "
         f"{'yes' if int(ds['feasible']) else 'no'}; hub load index {float(ds['verified_hub_load_index']):.4g} lbf, "
         f"stroke {float(ds['verified_absorber_stroke']):.4g} R, lag damping "
         f"{float(ds['verified_elastic_lag_damping_ratio']):.4f}"),
        ("beyond.response_design.verified", "optimiser's value minus the plain study's",
         float(ds[objective]) - value, units, ""),
        ("beyond.response_design.thesis_best", "best Table 5-3 case meeting the same limits",
         float(ds["thesis_best_objective"]), units,
         f"{best}; {int(ds['thesis_feasible'].sum())} of {ds.sizes['thesis_case']} cases meet the limits"
         if best else "no case meets the limits"),
        ("beyond.response_design.gain", "optimum beyond the best such Table 5-3 case (in the objective's sense)",
         float(ds["gain"]), units,
         f"ratio {value / float(ds['thesis_best_objective']):.4f}" if best else ""),
        ("beyond.response_design.baseline", "4/rev hub load index of the blade without absorber", base, "lbf",
         f"the optimum's {100 * (float(ds['verified_hub_load_index']) / base - 1):+.1f} %"),
    ]
    return findings_frame(rows)


def front_findings(ds: xr.Dataset) -> pd.DataFrame:
    """The trade-off front of :func:`response_front` as statements with numbers, one row group per hub load limit:
    columns ``id, statement, value, unit, note``."""
    base = float(ds["baseline_hub_load_index"])
    rows = [("beyond.response_front.problem", "objective and constraints", "maximise elastic_lag_damping_ratio", "",
             f"hub_load_index at most each limit; constraints: {ds.attrs['constraints']}; "
             f"bounds: {ds.attrs['bounds']}; blade without absorber {base:.4g} lbf; "
             f"{int(ds['thesis_on_front'].sum())} Table 5-3 cases on their own front")]
    for limit in ds["hub_load_limit"].values:
        point, key = ds.sel(hub_load_limit=limit), f"hub_load_{limit:g}"
        best = str(point["thesis_best_case"].values)
        text = ", ".join(f"{v} = {float(point[v]):.4f}" for v in VARIABLES)
        rows += [
            (f"beyond.response_front.{key}.optimum", f"most lag damping with the 4/rev hub load index <= {limit:g} lbf",
             float(point["verified_elastic_lag_damping_ratio"]), "1",
             f"{text}; hub load index {float(point['verified_hub_load_index']):.4g} lbf "
             f"({100 * (float(point['verified_hub_load_index']) / base - 1):+.1f} % vs no absorber), stroke "
             f"{float(point['verified_absorber_stroke']):.4g} R; meets the limits: "
             f"{'yes' if int(point['feasible']) else 'no'}"),
            (f"beyond.response_front.{key}.thesis_best", f"most lag damping of a Table 5-3 case within {limit:g} lbf",
             float(point["thesis_best_elastic_lag_damping_ratio"]), "1", best or "no case meets the limits"),
        ]
    return findings_frame(rows)
