"""Beyond the thesis: constrained design of the radial absorber on the S2 model, and its Pareto fronts.

The model is the two-degree-of-freedom rigid blade of Chapter 2
(:mod:`rotorabs.models.rigid_blade_radial`): nondimensional time ``psi = Omega t``
(frequencies in /rev), lengths by the rotor radius ``R``, lag angle in rad. Design
variables: ``a`` (absorber radial position / R), ``zeta_a`` (absorber damping ratio),
``alpha_m`` (absorber mass / blade mass) and ``alpha_f`` (absorber rotating natural frequency
/ rotating lag frequency); the rotor fixes ``nu_zeta`` (/rev) and ``zeta_L``.

Performance of a design:

* ``min_damping_ratio``: the smaller damping ratio of the two modes (``-Re s / |s|``,
  a fraction), maximised;
* ``absorber_stroke_per_lag_degree``: the 1/rev absorber amplitude per degree of lag
  amplitude under a harmonic lag moment, in units of ``R`` per degree
  (:func:`rotorabs.studies.two_dof.stroke_per_lag` gives it in %R/deg: divided by 100 here),
  bounded above;
* ``static_offset``: the absorber's static offset under the centrifugal load with the tuned
  linear spring, ``x_s / R = a / (alpha_f nu_zeta)^2``
  (:func:`rotorabs.models.rigid_blade_radial.static_offset`), the quantity Chapter 6's devices
  limit (0.017 R for the piecewise spring); a constraint of a named problem.

:func:`reference_design` solves the reference problem (stroke at most 0.02 R/deg) and puts
the best thesis design under the same limit beside it; :func:`pareto_fronts` maps the
best ``min_damping_ratio`` against the stroke limit and the absorber mass limit;
:func:`findings` states the results with their numbers. The thesis designs are the 27
rigid-blade cases of Table 5-3 (``a``, ``zeta_a``, ``alpha_m`` of the Chapter 2 grid,
Table 2-4, at the tuning ``alpha_f = 1``), read from the thesis claims.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import xarray as xr

from rotorabs import design, linear
from rotorabs.claims import findings_frame
from rotorabs.datasets import variable
from rotorabs.models import rigid_blade_radial as model
from rotorabs.studies import s2
from rotorabs.studies.grid import PARAMETER_ATTRS, labelled_coordinate, scalar_coordinates
from rotorabs.studies.two_dof import MODES, stroke_per_lag

__all__ = ["VARIABLES", "BOUNDS", "STROKE_LIMIT", "REFERENCE_LABEL", "THESIS_LABEL", "DEVICE_STATIC_LIMIT",
           "min_damping_ratio", "stroke_r_per_degree", "performance", "s2_quantities", "s2_problem",
           "least_static_offset", "thesis_designs", "reference_design", "QUANTITY_ATTRS", "named_designs",
           "named_design_findings", "pareto_fronts", "findings"]

VARIABLES = ("a", "zeta_a", "alpha_m", "alpha_f")
"""The S2 design variables, in the model's argument order."""
BOUNDS = {"a": (0.2, 0.9), "zeta_a": (0.05, 1.0), "alpha_m": (0.005, 0.05), "alpha_f": (0.5, 1.5)}
"""Bounds of the reference problem (all nondimensional)."""
STROKE_LIMIT = 0.02
"""Reference limit of the 1/rev absorber stroke, R per degree of lag amplitude (2 %R/deg)."""
REFERENCE_LABEL = "s2_min_damping_stroke2"
"""``design`` label of the reference optimum."""
THESIS_LABEL = "thesis_best_stroke2"
"""``design`` label of the best thesis design within the reference stroke limit."""
THESIS_ALPHA_F = 1.0
"""Tuning of the thesis designs (Table 5-3: ``alpha_f = 1``)."""

MIN_DAMPING_ATTRS = ("1", "smaller modal damping ratio of the two modes (lag, absorber)")
STROKE_ATTRS = ("1", "1/rev absorber stroke amplitude per degree of lag amplitude, in units of rotor radius R")
STROKE_LIMIT_ATTRS = (STROKE_ATTRS[0], "upper limit of the " + STROKE_ATTRS[1])
STATIC_OFFSET_ATTRS = ("1", "static absorber offset under the centrifugal load with the tuned linear spring, "
                            "in units of rotor radius R")
DEVICE_STATIC_LIMIT = 0.017
"""Static offset / R the Chapter 6 piecewise spring is designed for (thesis Section 6.2.1)."""


def min_damping_ratio(M, C, K):
    """Smaller modal damping ratio of each system ``(..., 2, 2)``: ``-Re s / |s|`` over all eigenvalues of
    the state matrix (the two members of a conjugate pair share it; an overdamped real pair has 1).

    Eigenvalues only: about four times cheaper per design than :func:`rotorabs.linear.modal_analysis`
    with its eigenvectors, which the optimum's check (:func:`reference_design`) uses.
    """
    s = np.linalg.eigvals(linear.state_matrix(M, C, K))
    return (-s.real / np.abs(s)).min(axis=-1)


def stroke_r_per_degree(M, C, K):
    """1/rev absorber stroke per degree of lag amplitude, R/deg (:func:`stroke_per_lag` is in %R/deg)."""
    return stroke_per_lag(M, C, K) / 100.0


def performance(a, zeta_a, alpha_m, alpha_f, nu_zeta=0.7, zeta_L=0.0):
    """``(min_damping_ratio, absorber_stroke_per_lag_degree)`` of a batch of designs (parameters broadcast)."""
    M, C, K = model.matrices(a, zeta_a, alpha_m, alpha_f, nu_zeta, zeta_L)
    return min_damping_ratio(M, C, K), stroke_r_per_degree(M, C, K)


def s2_quantities(fixed=None, nu_zeta=0.7, zeta_L=0.0) -> dict:
    """The S2 vocabulary of :func:`rotorabs.design.named_problem`: ``min_damping_ratio``,
    ``absorber_stroke_per_lag_degree`` (R/deg) and ``static_offset`` (R, tuned linear spring) as batched
    functions of a population of the free variables, ``fixed`` (a mapping) holding the others of
    :data:`VARIABLES` at values."""
    fixed = dict(fixed or {})

    def matrices(population):
        full = {**fixed, **population}
        return model.matrices(*(full[v] for v in VARIABLES), nu_zeta, zeta_L)

    def static_offset(population):
        full = {**fixed, **population}
        return model.static_offset(full["a"], full["alpha_f"], nu_zeta)

    return {"min_damping_ratio": lambda population: min_damping_ratio(*matrices(population)),
            "absorber_stroke_per_lag_degree": lambda population: stroke_r_per_degree(*matrices(population)),
            "static_offset": static_offset}


def s2_problem(bounds=None, fixed=None, stroke_limit=STROKE_LIMIT, nu_zeta=0.7, zeta_L=0.0) -> design.Problem:
    """The S2 design problem: maximise ``min_damping_ratio`` with the stroke at most ``stroke_limit``.

    ``bounds`` maps free variables to ``(lower, upper)`` (default :data:`BOUNDS`), ``fixed``
    holds the others at values; together they name each of :data:`VARIABLES` once.
    ``stroke_limit`` in R per degree of lag amplitude (``np.inf``: no limit). The constraint
    is named ``absorber_stroke_per_lag_degree`` (:func:`s2_quantities`).
    """
    bounds = dict(BOUNDS if bounds is None else bounds)
    if sorted([*bounds, *(fixed or {})]) != sorted(VARIABLES):
        raise ValueError(f"bounds and fixed must name each of {VARIABLES} once")
    return design.named_problem(bounds, s2_quantities(fixed, nu_zeta, zeta_L), "min_damping_ratio",
                                constraints={"absorber_stroke_per_lag_degree": {"upper": stroke_limit}})


def least_static_offset(nu_zeta=0.7, bounds=None) -> float:
    """The smallest static offset / R of a tuned linear spring within ``bounds`` (default :data:`BOUNDS`):
    ``a / (alpha_f nu_zeta)^2`` at the smallest ``a`` and the largest ``alpha_f``."""
    bounds = dict(BOUNDS if bounds is None else bounds)
    return float(model.static_offset(bounds["a"][0], bounds["alpha_f"][1], nu_zeta))


def thesis_designs(thesis_claims, nu_zeta=0.7, zeta_L=0.0) -> pd.DataFrame:
    """The Table 5-3 designs at ``alpha_f = 1`` with their ``min_damping_ratio`` and stroke (R/deg).

    Columns ``id, a, zeta_a, alpha_m, alpha_f, min_damping_ratio, absorber_stroke_per_lag_degree``.
    """
    cases = s2.table_5_3_cases(thesis_claims)[["id", "a", "zeta_a", "alpha_m"]].copy()
    cases["alpha_f"] = THESIS_ALPHA_F
    damping, stroke = performance(*(cases[v].to_numpy() for v in VARIABLES), nu_zeta, zeta_L)
    return cases.assign(min_damping_ratio=damping, absorber_stroke_per_lag_degree=stroke)


def _verified(designs: pd.DataFrame, nu_zeta, zeta_L):
    """Modal damping ratios ``(n, mode)`` by :func:`rotorabs.studies.s2.modal_sweep` and strokes
    (R/deg) by :func:`rotorabs.studies.s2.absorber_amplitude_1rev`, one design at a time."""
    damping, stroke = [], []
    for _, row in designs.iterrows():
        point = {v: float(row[v]) for v in VARIABLES}
        damping.append(s2.modal_sweep(**point, nu_zeta=nu_zeta, zeta_L=zeta_L)["damping_ratio"].values)
        stroke.append(float(s2.absorber_amplitude_1rev(**point, nu_zeta=nu_zeta, zeta_L=zeta_L)["absorber_per_lag"])
                      / 100.0)
    return np.array(damping), np.array(stroke)


def _design_variables(values: dict, dims) -> dict[str, xr.Variable]:
    return {v: variable(values[v], dims, *PARAMETER_ATTRS[v]) for v in VARIABLES}


def reference_design(thesis_claims, *, stroke_limit=STROKE_LIMIT, nu_zeta=0.7, zeta_L=0.0, seed=0, restarts=4,
                     **solve_options) -> xr.Dataset:
    """The reference design and the best thesis design under the same stroke limit.

    Maximises ``min_damping_ratio`` over :data:`BOUNDS` with the 1/rev stroke at most
    ``stroke_limit`` (R per degree of lag amplitude) by :func:`rotorabs.design.solve`
    (``seed``, ``restarts``, ``solve_options`` go there), the thesis designs among its
    starts: tuned (``alpha_f = 1``), they lie on the narrow ridge that leads to the optimum
    (``docs/models/absorber_design.md``). Dimension ``design``:
    :data:`REFERENCE_LABEL` (the optimum) and :data:`THESIS_LABEL` (the thesis design of
    largest ``min_damping_ratio`` among those within the limit). The damping ratios and
    strokes of both are recomputed by the plain S2 analysis (:func:`s2.modal_sweep`,
    :func:`s2.absorber_amplitude_1rev`); ``optimiser_min_damping_ratio`` is the optimiser's
    own value, ``min_damping_margin`` the optimum's gain over the thesis design. The
    attributes record the optimiser's run.
    """
    thesis = thesis_designs(thesis_claims, nu_zeta, zeta_L)
    solution = design.solve(s2_problem(stroke_limit=stroke_limit, nu_zeta=nu_zeta, zeta_L=zeta_L),
                            seed=seed, restarts=restarts, starts={v: thesis[v].to_numpy() for v in VARIABLES},
                            **solve_options)
    feasible = thesis[thesis["absorber_stroke_per_lag_degree"] <= stroke_limit]
    best = feasible.loc[feasible["min_damping_ratio"].idxmax()]
    designs = pd.DataFrame([solution.x, best[list(VARIABLES)].to_dict()])
    damping, stroke = _verified(designs, nu_zeta, zeta_L)
    minimum = damping.min(axis=1)
    data = {
        **_design_variables(designs.to_dict("list"), ("design",)),
        "damping_ratio": variable(damping, ("design", "mode"), "1", "modal damping ratio"),
        "min_damping_ratio": variable(minimum, ("design",), *MIN_DAMPING_ATTRS),
        "absorber_stroke_per_lag_degree": variable(stroke, ("design",), *STROKE_ATTRS),
        "static_offset": variable(model.static_offset(designs["a"].to_numpy(), designs["alpha_f"].to_numpy(), nu_zeta),
                                  ("design",), *STATIC_OFFSET_ATTRS),
        "case_id": variable(np.array(["", best["id"]], dtype=str), ("design",), "1",
                            "thesis claim id of the design (empty for the optimised one)"),
        "optimiser_min_damping_ratio": variable(solution.objective, (), "1",
                                                "smaller modal damping ratio at the optimum, the optimiser's value"),
        "min_damping_margin": variable(minimum[0] - minimum[1], (), "1",
                                       "min damping ratio of the optimum minus that of the best thesis design "
                                       "within the same stroke limit"),
    }
    coords = {
        "design": labelled_coordinate("design", [REFERENCE_LABEL, THESIS_LABEL], "absorber design"),
        "mode": labelled_coordinate("mode", MODES, "mode label by energy participation"),
        **scalar_coordinates({"nu_zeta": nu_zeta, "zeta_L": zeta_L},
                             stroke_limit=(stroke_limit, *STROKE_LIMIT_ATTRS)),
    }
    attrs = {"optimiser": "rotorabs.design.solve: scipy differential_evolution (vectorised, feasibility rules), "
                          "restarted, SLSQP polish",
             "optimiser_options": ", ".join(f"{k}={v}" for k, v in solve_options.items()) or "defaults",
             "optimiser_seed": seed, "optimiser_restarts": restarts,
             "optimiser_generations": solution.generations, "optimiser_evaluations": solution.evaluations,
             "optimiser_polished": int(solution.polished),
             "bounds": "; ".join(f"{v} in [{lo:g}, {hi:g}]" for v, (lo, hi) in BOUNDS.items())}
    return xr.Dataset(data, coords=coords, attrs=attrs)


QUANTITY_ATTRS = {"min_damping_ratio": MIN_DAMPING_ATTRS, "absorber_stroke_per_lag_degree": STROKE_ATTRS,
                  "static_offset": STATIC_OFFSET_ATTRS}
"""Units and long names of the S2 vocabulary (:func:`s2_quantities`)."""


NAMED_TOLERANCES = {"bound_rtol": 1e-9, "limit_tol": 1e-6}
"""How far a verified design may sit beyond a bound (relative) or a limit (relative to its size, at least 1)
and still count as meeting it in :func:`named_designs` (the optimiser stops on the limit)."""


def named_designs(thesis_claims, problems: dict, *, nu_zeta=0.7, zeta_L=0.0, seed=0, restarts=2,
                  **solve_options) -> xr.Dataset:
    """Design problems posed by name on the S2 vocabulary, each solved and checked by the plain S2 analysis.

    ``problems``: label -> ``{objective: {name, sense}, constraints: {name: {lower, upper}}, bounds}``; names
    from :func:`s2_quantities` (a constraint may also name a design variable: a budget), ``bounds`` a
    mapping of :data:`VARIABLES` to ``(lower, upper)`` (default :data:`BOUNDS`). Each is solved by
    :func:`rotorabs.design.solve` (``seed``, ``restarts``, ``solve_options``) with the thesis designs
    (Table 5-3 at ``alpha_f = 1``, :func:`thesis_designs`) among the starts. Over ``problem``: the design,
    every quantity by the plain analysis (``s2.modal_sweep``, ``s2.absorber_amplitude_1rev``; the static
    offset in closed form), ``objective_value`` (the objective's verified value), ``optimiser_objective``,
    ``feasible`` (every limit met by the verified values, within 1e-6 relative), ``thesis_best_case`` and
    ``thesis_best_objective`` (the best thesis design meeting the same limits and bounds) and ``gain``
    (verified optimum beyond it, in the objective's sense); text variables ``objective``, ``sense``,
    ``constraints``.
    """
    thesis = thesis_designs(thesis_claims, nu_zeta, zeta_L)
    thesis["static_offset"] = model.static_offset(thesis["a"].to_numpy(), thesis["alpha_f"].to_numpy(), nu_zeta)
    labels = list(problems)
    rows, meta, spec_limits = [], [], []
    for label in labels:
        spec = problems[label]
        bounds = {v: tuple(spec.get("bounds", {}).get(v, BOUNDS[v])) for v in VARIABLES}
        objective = spec["objective"]
        problem = design.named_problem(bounds, s2_quantities(nu_zeta=nu_zeta, zeta_L=zeta_L), objective["name"],
                                       sense=objective["sense"], constraints=spec.get("constraints") or {})
        solution = design.solve(problem, seed=seed, restarts=restarts,
                                starts={v: thesis[v].to_numpy() for v in VARIABLES}, **solve_options)
        rows.append(solution.x)
        meta.append((objective, problem, solution.objective))
        spec_limits.append(dict(spec.get("constraints") or {}))
    designs = pd.DataFrame(rows, columns=list(VARIABLES))
    damping, stroke = _verified(designs, nu_zeta, zeta_L)
    verified = {"min_damping_ratio": damping.min(axis=1), "absorber_stroke_per_lag_degree": stroke,
                "static_offset": model.static_offset(designs["a"].to_numpy(), designs["alpha_f"].to_numpy(),
                                                     nu_zeta)}
    out = {k: [] for k in ("objective", "sense", "constraints", "value", "optimiser", "feasible", "best_case",
                           "best", "gain")}
    for i, (objective, problem, optimiser) in enumerate(meta):
        sign = 1.0 if problem.maximise else -1.0
        values = {**{v: designs[v].to_numpy()[i] for v in VARIABLES}, **{k: v[i] for k, v in verified.items()}}
        feasible_thesis = design.meets(problem, {k: thesis[k].to_numpy() for k in (*VARIABLES, *QUANTITY_ATTRS)},
                                       **NAMED_TOLERANCES)
        (index,), (has_best,), (best,) = design.best_within_limits(problem, thesis[objective["name"]].to_numpy(),
                                                                   feasible_thesis)
        out["objective"].append(objective["name"])
        out["sense"].append(objective["sense"])
        limits = spec_limits[i]
        out["constraints"].append("; ".join(f"{name} in [{lim.get('lower', -np.inf):g}, {lim.get('upper', np.inf):g}]"
                                            for name, lim in limits.items()) or "none")
        out["value"].append(values[objective["name"]])
        out["optimiser"].append(optimiser)
        out["feasible"].append(bool(design.meets(problem, {k: np.atleast_1d(v) for k, v in values.items()},
                                                 **NAMED_TOLERANCES)[0]))
        out["best_case"].append(str(thesis["id"].to_numpy()[index]) if has_best else "")
        out["best"].append(best)
        out["gain"].append(sign * (values[objective["name"]] - best))
    dims = ("problem",)
    data = {
        **_design_variables(designs.to_dict("list"), dims),
        **{k: variable(verified[k], dims, *attrs) for k, attrs in QUANTITY_ATTRS.items()},
        "objective": variable(np.array(out["objective"]), dims, "1", "objective: a name of the S2 vocabulary"),
        "sense": variable(np.array(out["sense"]), dims, "1", "maximise or minimise"),
        "constraints": variable(np.array(out["constraints"]), dims, "1", "limits of the problem"),
        "objective_value": variable(np.array(out["value"]), dims, "1", "objective at the design, plain S2 analysis"),
        "optimiser_objective": variable(np.array(out["optimiser"]), dims, "1", "objective, the optimiser's value"),
        "feasible": variable(np.array(out["feasible"], dtype="i1"), dims, "1", "the design meets every limit",
                             flag_values=np.array([0, 1], dtype="i1"), flag_meanings="infeasible feasible"),
        "thesis_best_case": variable(np.array(out["best_case"]), dims, "1",
                                     "thesis claim id of the best thesis design meeting the limits (empty: none)"),
        "thesis_best_objective": variable(np.array(out["best"]), dims, "1", "objective of that thesis design"),
        "gain": variable(np.array(out["gain"]), dims, "1",
                         "design beyond the best thesis design, in the objective's sense (positive: better)"),
    }
    coords = {"problem": labelled_coordinate("problem", labels, "design problem (config beyond.design.problems)"),
              **scalar_coordinates({"nu_zeta": nu_zeta, "zeta_L": zeta_L})}
    attrs = {"optimiser_seed": seed, "optimiser_restarts": restarts,
             "optimiser_options": ", ".join(f"{k}={v}" for k, v in solve_options.items()) or "defaults"}
    return xr.Dataset(data, coords=coords, attrs=attrs)


def named_design_findings(ds: xr.Dataset) -> pd.DataFrame:
    """:func:`named_designs` as statements with numbers: columns ``id, statement, value, unit, note``."""
    rows = []
    for label in ds["problem"].values.astype(str):
        p = ds.sel(problem=label)
        objective, sense = str(p["objective"].values), str(p["sense"].values)
        text = ", ".join(f"{v} = {float(p[v]):.4f}" for v in VARIABLES)
        rows += [
            (f"beyond.design.{label}.optimum", f"{sense} {objective} subject to {str(p['constraints'].values)}",
             float(p["objective_value"]), "1",
             f"{text}; plain S2 analysis; meets the limits: {'yes' if int(p['feasible']) else 'no'}"),
            (f"beyond.design.{label}.verified", "optimiser's value minus the plain S2 analysis'",
             float(p["optimiser_objective"]) - float(p["objective_value"]), "1", ""),
            (f"beyond.design.{label}.gain", "optimum beyond the best thesis design meeting the same limits",
             float(p["gain"]), "1", str(p["thesis_best_case"].values) or "no thesis design meets the limits"),
        ]
    return findings_frame(rows)


PERFORMANCE = (*VARIABLES, "min_damping_ratio", "absorber_stroke_per_lag_degree")
"""Keys of a design's performance record: the design variables, its damping and its stroke."""


def _front_variables(front: dict, dims, prefix: str = "") -> dict[str, xr.Variable]:
    """Dataset variables of the :data:`PERFORMANCE` arrays of a sweep, cases or a sample."""
    return {f"{prefix}{k}": v for k, v in {
        **_design_variables(front, dims),
        "min_damping_ratio": variable(front["min_damping_ratio"], dims, *MIN_DAMPING_ATTRS),
        "absorber_stroke_per_lag_degree": variable(front["absorber_stroke_per_lag_degree"], dims, *STROKE_ATTRS),
    }.items()}


def _front_below(front, stroke_limits, alpha_m_limits, stroke, alpha_m):
    """The front at the largest grid limits not above each ``(stroke, alpha_m)``: NaN if none.

    The front never decreases with either limit, so this is a lower bound of the front at
    the point itself, reached by a design with no more stroke and no more mass."""
    i = np.searchsorted(stroke_limits, stroke, side="right") - 1
    j = np.searchsorted(alpha_m_limits, alpha_m, side="right") - 1
    inside = (i >= 0) & (j >= 0)
    return np.where(inside, front[np.maximum(i, 0), np.maximum(j, 0)], np.nan)


def pareto_fronts(thesis_claims, *, stroke_limits=(0.0075, 0.01, 0.0125, 0.015, 0.02, 0.025, 0.03, 0.04),
                  alpha_m_limits=(0.01, 0.02, 0.03, 0.04, 0.05), n_sample_log2=12, nu_zeta=0.7, zeta_L=0.0,
                  seed=0, restarts=2, tol=1e-4, **solve_options) -> xr.Dataset:
    """Pareto fronts of ``min_damping_ratio`` against the stroke and the absorber mass ratio.

    * Over ``(stroke_limit, alpha_m_limit)`` (ascending): the epsilon-constraint front, the
      best design with the stroke (R per degree of lag amplitude) and ``alpha_m`` at most the
      limits, over :data:`BOUNDS` otherwise (:func:`rotorabs.design.epsilon_sweep`, which takes
      ``passes`` from ``solve_options``; ``seed``, ``restarts``, ``tol`` (relative, of the
      refining evolutions) and the other ``solve_options`` go to :func:`rotorabs.design.solve`,
      the thesis designs are among the starts); NaN where no design meets the limits.
    * Over ``thesis_case``: the thesis designs (:func:`thesis_designs`) placed on it, and
      ``thesis_front_min_damping_ratio``, the front at the largest grid limits not above
      the design's stroke and mass (a lower bound of the front at the design itself).
    * Over ``sample``: the non-dominated members (:func:`rotorabs.design.nondominated`:
      largest damping, smallest mass, smallest stroke) of a scrambled Sobol sample of
      ``2**n_sample_log2`` designs over :data:`BOUNDS`.
    """
    problem = s2_problem(nu_zeta=nu_zeta, zeta_L=zeta_L)
    thesis = thesis_designs(thesis_claims, nu_zeta, zeta_L)
    stroke_limits, alpha_m_limits = np.asarray(stroke_limits, float), np.asarray(alpha_m_limits, float)
    swept = design.epsilon_sweep(problem, {"absorber_stroke_per_lag_degree": stroke_limits[:, None],
                                           "alpha_m": alpha_m_limits[None, :]},
                                 seed=seed, restarts=restarts, tol=tol,
                                 starts={v: thesis[v].to_numpy() for v in VARIABLES}, **solve_options)
    swept["min_damping_ratio"] = swept["objective"]
    front = {k: np.where(swept["feasible"], swept[k], np.nan) for k in PERFORMANCE}
    from scipy.stats import qmc  # here: scipy.stats costs 0.5 s at import and only this sample needs it

    lower, upper = np.array([BOUNDS[v] for v in VARIABLES]).T
    unit = qmc.Sobol(len(VARIABLES), scramble=True, seed=seed).random_base2(n_sample_log2)
    sample = dict(zip(VARIABLES, qmc.scale(unit, lower, upper).T))
    sample["min_damping_ratio"], sample["absorber_stroke_per_lag_degree"] = performance(
        *(sample[v] for v in VARIABLES), nu_zeta, zeta_L)
    keep = design.nondominated(np.column_stack([sample[k] for k in ("min_damping_ratio", "alpha_m",
                                                                   "absorber_stroke_per_lag_degree")]),
                               maximise=[True, False, False])
    sample = {k: sample[k][keep] for k in PERFORMANCE}
    below = _front_below(front["min_damping_ratio"], stroke_limits, alpha_m_limits,
                         thesis["absorber_stroke_per_lag_degree"].to_numpy(), thesis["alpha_m"].to_numpy())
    data = {
        **_front_variables(front, ("stroke_limit", "alpha_m_limit")),
        **_front_variables({k: thesis[k].to_numpy() for k in PERFORMANCE}, ("thesis_case",), prefix="thesis_"),
        "thesis_front_min_damping_ratio": variable(
            below, ("thesis_case",), "1", "front at the largest limits not above the thesis design's stroke and "
            "alpha_m: best smaller modal damping ratio with no more stroke and mass"),
        **_front_variables(sample, ("sample",), prefix="sample_"),
    }
    coords = {
        "stroke_limit": variable(stroke_limits, ("stroke_limit",), *STROKE_LIMIT_ATTRS),
        "alpha_m_limit": variable(alpha_m_limits, ("alpha_m_limit",), "1",
                                  "upper limit of the absorber mass / blade mass"),
        "thesis_case": labelled_coordinate("thesis_case", thesis["id"], "thesis claim id (Table 5-3, alpha_f = 1)"),
        **scalar_coordinates({"nu_zeta": nu_zeta, "zeta_L": zeta_L}),
    }
    attrs = {"optimiser_seed": seed, "optimiser_restarts": restarts, "optimiser_tol": tol,
             "sample": f"scrambled Sobol, 2**{n_sample_log2} designs, seed {seed}, non-dominated members kept"}
    return xr.Dataset(data, coords=coords, attrs=attrs)


def findings(reference: xr.Dataset, fronts: xr.Dataset, rtol: float = 1e-6) -> pd.DataFrame:
    """The design results as statements with numbers: columns ``id, statement, value, unit, note``.

    ``reference``: :func:`reference_design`; ``fronts``: :func:`pareto_fronts` at the same
    ``nu_zeta``, its limits including the reference stroke limit and the upper bound of
    ``alpha_m``. A limit or bound counts as active within relative ``rtol``.
    """
    opt, best = reference.sel(design=REFERENCE_LABEL), reference.sel(design=THESIS_LABEL)
    limit = float(reference["stroke_limit"])
    stroke = float(opt["absorber_stroke_per_lag_degree"])
    at_bound = [f"{v} = {'upper' if np.isclose(float(opt[v]), hi, rtol=rtol) else 'lower'} bound"
                for v, (lo, hi) in BOUNDS.items()
                if np.isclose(float(opt[v]), hi, rtol=rtol) or np.isclose(float(opt[v]), lo, rtol=rtol)]
    design_text = ", ".join(f"{v} = {float(opt[v]):.4f}" for v in VARIABLES)
    widest = fronts["min_damping_ratio"].isel(alpha_m_limit=-1)
    dominated = fronts["thesis_front_min_damping_ratio"] - fronts["thesis_min_damping_ratio"]
    rows = [
        ("beyond.design.optimum", "largest smaller-mode damping ratio within the stroke limit",
         float(opt["min_damping_ratio"]), "1", design_text + "; recomputed by s2.modal_sweep"),
        ("beyond.design.optimum.verified", "optimiser's value minus the S2 modal analysis' at the optimum",
         float(reference["optimiser_min_damping_ratio"]) - float(opt["min_damping_ratio"]), "1", ""),
        ("beyond.design.stroke", "1/rev absorber stroke at the optimum", stroke, "R/deg",
         f"limit {limit:g} R/deg ({100 * limit:g} %R/deg)"),
        ("beyond.design.constraint_active", "the stroke limit is active at the optimum",
         "yes" if stroke >= limit * (1 - rtol) else "no", "",
         f"stroke / limit = {stroke / limit:.9f}; bounds reached: {', '.join(at_bound) or 'none'}"),
        ("beyond.design.static_offset", "static offset of the optimum with a tuned linear spring",
         float(opt["static_offset"]), "R",
         f"a / (alpha_f nu_zeta)^2; the best thesis design {float(best['static_offset']):.3f} R; Chapter 6's "
         f"piecewise spring is designed for {DEVICE_STATIC_LIMIT:g} R, which no design within the bounds reaches "
         f"with a linear spring (least {least_static_offset(float(reference['nu_zeta'])):.3f} R at a = "
         f"{BOUNDS['a'][0]:g}, alpha_f = {BOUNDS['alpha_f'][1]:g})"),
        ("beyond.design.thesis_best", "best thesis design within the stroke limit, smaller-mode damping ratio",
         float(best["min_damping_ratio"]), "1",
         f"{str(best['case_id'].values)}; stroke {float(best['absorber_stroke_per_lag_degree']):.5f} R/deg"),
        ("beyond.design.gain", "optimum minus best thesis design", float(reference["min_damping_margin"]), "1",
         f"ratio {float(opt['min_damping_ratio']) / float(best['min_damping_ratio']):.3f}"),
        ("beyond.design.front_at_reference", "front at the reference limits minus the reference optimum",
         float(fronts["min_damping_ratio"].sel(stroke_limit=limit, alpha_m_limit=BOUNDS["alpha_m"][1]))
         - float(opt["min_damping_ratio"]), "1",
         "epsilon-constraint sweep, independent run"),
        ("beyond.design.front_widest", "front at the largest stroke limit and alpha_m limit",
         float(widest.isel(stroke_limit=-1)), "1",
         f"stroke limit {float(fronts['stroke_limit'][-1]):g} R/deg, alpha_m limit "
         f"{float(fronts['alpha_m_limit'][-1]):g}"),
        ("beyond.design.thesis_dominated", "thesis designs dominated by a front design (no more stroke, no more "
         "mass, more damping)",
         int((dominated > rtol).sum()), "1",
         f"of {dominated.size}; smallest gain {float(dominated.min()):.4f}, largest {float(dominated.max()):.4f}"),
    ]
    return findings_frame(rows)
