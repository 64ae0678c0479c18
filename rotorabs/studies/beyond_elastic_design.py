"""Beyond the thesis: design of the radial absorber for the lag damping of the elastic blade of Chapter 5.

The model is the elastic BO-105-type hingeless blade of thesis Chapter 5 with the radial absorber
(:mod:`rotorabs.models.blade`, :func:`rotorabs.studies.s5_modes.lag_damping`): a coupled flap-lag
beam of ``n_elements`` equal elements (UMARC nondimensionalisation: lengths by ``R``, mass per
length by ``m0``, stiffness by ``m0 Omega^2 R^4``, time by ``1/Omega``; frequencies in /rev) with
the absorber's radial dof ``x_r / R``, in vacuo (no aerodynamics), at the rotor's baseline trim
collective unless ``collective_deg`` (degrees) is given. Design variables (all nondimensional):
``a`` (absorber station / R), ``zeta_a`` (absorber damping ratio), ``alpha_m`` (absorber mass /
blade mass; the blade mass is scaled by ``1 - alpha_m`` so that blade plus absorber keep the
baseline mass) and ``alpha_f`` (absorber rotating frequency / the baseline blade's first rotating
lag frequency ``nu_lag``, the blade without absorber at full mass); the absorber's static offset
(``static_offset``, 2.5 % R as in thesis Section 5.5.1) sets its static spring.

The vocabulary of objectives and constraints (:data:`QUANTITY_ATTRS`, resolved by
:func:`rotorabs.design.named_problem`):

* ``elastic_lag_damping_ratio`` (1): damping ratio ``-Re s / |s|`` of the first lag mode (the
  energy-share labelling of :func:`rotorabs.models.blade.modes.analyse`), a fraction of critical;
* ``elastic_min_damping_ratio`` (1): the smaller damping ratio of the first lag and the absorber
  modes;
* ``stiffness_ratio`` (1): the absorber's static spring over its dynamic (tuned) spring,
  ``k_static / k_a`` with ``k_static = m_a (a + x_s) / x_s`` and ``k_a = m_a (1 + (alpha_f
  nu_lag)^2)``, as :func:`rotorabs.studies.s5_modes.lag_damping` computes it (a constraint);
* ``alpha_m`` (1), the absorber mass budget, as a constraint (it narrows the bounds).

A population is one batched model call (one :func:`rotorabs.models.blade.absorber.blade_with_absorber`
assembly and one :func:`rotorabs.models.blade.modes.analyse` eigen-analysis; no per-design loop); the
objective and a modal constraint of the same population share that call.

:func:`elastic_design` sweeps the objective against the upper limit of ``alpha_m`` (epsilon
constraints, :func:`rotorabs.design.epsilon_sweep`), places the 27 elastic cases of thesis Table 5-3
(``alpha_f = 1``) on the front, with their values from the plain S5 study
(:func:`rotorabs.studies.s5_modes.lag_damping` on their grid) and among the optimiser's starts, and
verifies every front design by re-running the plain study one design at a time
(:func:`plain_quantities`); :func:`findings` states the gain over the best thesis case of no more
absorber mass.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import xarray as xr

from rotorabs import design, rotors
from rotorabs.claims import findings_frame
from rotorabs.datasets import variable
from rotorabs.models.blade import absorber, modes
from rotorabs.studies import s5_modes
from rotorabs.studies.grid import labelled_coordinate

__all__ = ["VARIABLES", "QUANTITY_ATTRS", "OBJECTIVES", "CONSTRAINTS", "DEFAULT_OBJECTIVE", "DEFAULT_BOUNDS",
           "DEFAULT_ALPHA_M_LIMITS", "DEFAULT_SOLVE", "DEFAULT_RUN", "TABLE_5_3_ELASTIC", "quantities",
           "elastic_problem", "plain_quantities", "elastic_design", "findings"]

VARIABLES = ("a", "zeta_a", "alpha_m", "alpha_f")
"""The design variables, in the order of :func:`rotorabs.studies.s5_modes.lag_damping`'s arguments."""
VARIABLE_ATTRS = {"a": ("1", "absorber radial station / R"),
                  "zeta_a": ("1", "absorber damping ratio"),
                  "alpha_m": ("1", "absorber mass / blade mass"),
                  "alpha_f": ("1", "absorber rotating frequency / baseline first rotating lag frequency")}
QUANTITY_ATTRS = {
    "elastic_lag_damping_ratio": ("1", "first lag mode damping ratio of the elastic blade with the absorber"),
    "elastic_min_damping_ratio": ("1", "smaller damping ratio of the first lag and the absorber modes"),
    "stiffness_ratio": ("1", "absorber static / dynamic spring stiffness"),
}
"""Units and long names of the quantities of :func:`quantities`."""
OBJECTIVES = ("elastic_lag_damping_ratio", "elastic_min_damping_ratio")
"""Names an objective may take."""
CONSTRAINTS = (*QUANTITY_ATTRS, "alpha_m")
"""Names a constraint may take (``alpha_m``: the absorber mass budget, a bound)."""
DEFAULT_OBJECTIVE = {"name": "elastic_lag_damping_ratio", "sense": "maximise"}
"""The objective of :func:`elastic_design` unless given."""
DEFAULT_BOUNDS = {"a": (0.2, 0.9), "zeta_a": (0.05, 1.0), "alpha_m": (0.005, 0.05), "alpha_f": (0.5, 1.5)}
"""Bounds of the design variables (all nondimensional) of the default run."""
DEFAULT_ALPHA_M_LIMITS = (0.01, 0.03, 0.05)
"""The ``alpha_m`` limits of the default front: the Table 5-3 masses."""
TABLE_5_3_ELASTIC = {"a": (0.3, 0.5, 0.7), "zeta_a": (0.3, 0.5, 0.7), "alpha_m": (0.01, 0.03, 0.05)}
"""The elastic cases of thesis Table 5-3 (their product, at ``alpha_f = 1``; config ``s5.table_5_3_elastic``)."""
DEFAULT_SOLVE = {"popsize": 3, "refine": 1, "passes": 0, "polish": False}
"""Optimiser settings of :func:`elastic_design` unless given: 12 designs per generation, one refining start per
group, no re-refining passes, no SLSQP polish (a design costs about 2.5 ms, the beam assembly most of it)."""
DEFAULT_RUN = {"alpha_m_limits": DEFAULT_ALPHA_M_LIMITS, "restarts": 0, "tol": 1e-3, **DEFAULT_SOLVE}
"""The default run (about 8 s CPU on a loaded 2-core machine, ``docs/models/elastic_design.md``): no exploring
evolution, the Table 5-3 cases and the tighter limits' optima as the refining starts, relative tolerance 1e-3;
within 0.2 % of a run with an exploring evolution, 4 designs per variable and tolerance 1e-4 (3.5 x the cost)."""


def _setup(rotor, n_elements, collective_deg):
    """Blade data, collective (rad) and the baseline first rotating lag frequency ``nu_lag`` (/rev)."""
    data, coll = s5_modes.blade_data(rotor, collective_deg)
    _, base = s5_modes.baseline_modes(data.section, coll, data.precone, n_elements)
    return data, coll, float(base.take("lag")[0][..., 0])


def _arrays(population):
    return [np.atleast_1d(np.asarray(population[v], dtype=float)) for v in VARIABLES]


def quantities(rotor="bo105", n_elements=6, static_offset=s5_modes.STATIC_OFFSET, collective_deg=None) -> dict:
    """The vocabulary: name -> batched function of a population (:data:`VARIABLES` -> ``(n_pop,)``).

    ``rotor``, ``n_elements``, ``static_offset`` (x_s / R) and ``collective_deg`` (degrees, ``None``: the
    rotor's ``collective_eigen``) as in :func:`rotorabs.studies.s5_modes.lag_damping`. The modal quantities of
    a population are one batched assembly and eigen-analysis, kept for the next call with the same population
    (the objective and a constraint of one generation); ``stiffness_ratio`` needs no eigen-analysis.
    """
    data, coll, nu = _setup(rotor, n_elements, collective_deg)
    blade_mass = data.section.mass_moment(0)
    last = {}

    def modal(population):
        values = _arrays(population)
        key = tuple(v.tobytes() for v in values)
        if last.get("key") != key:
            system = absorber.blade_with_absorber(data.section, n_elements, *values, nu, static_offset=static_offset,
                                                  collective=coll, precone=data.precone)
            md = modes.analyse(system)
            last.update(key=key, lag=md.take("lag")[1][..., 0], absorber=md.take("absorber")[1][..., 0])
        return last["lag"], last["absorber"]

    def lag(population):
        return modal(population)[0]

    def smaller(population):
        return np.minimum(*modal(population))

    def stiffness(population):
        a, zeta_a, alpha_m, alpha_f = _arrays(population)
        ab = absorber.tuned(a, alpha_m * blade_mass, zeta_a, alpha_f, nu, static_offset)
        return absorber.static_stiffness(ab.station, ab.mass, static_offset) / ab.stiffness

    return {"elastic_lag_damping_ratio": lag, "elastic_min_damping_ratio": smaller, "stiffness_ratio": stiffness}


def elastic_problem(bounds=None, *, objective="elastic_lag_damping_ratio", sense="maximise", constraints=None,
                    rotor="bo105", n_elements=6, static_offset=s5_modes.STATIC_OFFSET,
                    collective_deg=None) -> design.Problem:
    """The elastic-blade design problem named by the vocabulary (:func:`quantities`, :data:`OBJECTIVES`,
    :data:`CONSTRAINTS`).

    ``bounds``: ``(lower, upper)`` of each of :data:`VARIABLES` (default :data:`DEFAULT_BOUNDS`);
    ``objective``, ``sense``, ``constraints`` (name -> ``{lower, upper}``) as in
    :func:`rotorabs.design.named_problem`, which refuses an unknown name with the allowed ones (so does this
    function for an objective outside :data:`OBJECTIVES`); the model arguments as in :func:`quantities`.
    """
    bounds = DEFAULT_BOUNDS if bounds is None else bounds
    if sorted(bounds) != sorted(VARIABLES):
        raise ValueError(f"bounds must name each of {VARIABLES} once, not {sorted(bounds)}")
    if objective not in OBJECTIVES:
        raise ValueError(f"unknown objective {objective!r}; allowed: {', '.join(OBJECTIVES)}")
    return design.named_problem({v: tuple(bounds[v]) for v in VARIABLES},
                                quantities(rotor, n_elements, static_offset, collective_deg),
                                objective, sense=sense, constraints=constraints)


def _plain_values(ds) -> dict:
    """The vocabulary's quantities from a :func:`rotorabs.studies.s5_modes.lag_damping` dataset (same dims)."""
    return {"elastic_lag_damping_ratio": ds["lag_damping_ratio"].values,
            "elastic_min_damping_ratio": np.minimum(ds["lag_damping_ratio"].values,
                                                    ds["absorber_damping_ratio"].values),
            "stiffness_ratio": ds["stiffness_ratio"].values}


def plain_quantities(designs: pd.DataFrame, *, rotor="bo105", n_elements=6, static_offset=s5_modes.STATIC_OFFSET,
                     collective_deg=None) -> dict:
    """The quantities of :func:`quantities` at each row of ``designs`` (columns :data:`VARIABLES`) by the plain
    S5 study, :func:`rotorabs.studies.s5_modes.lag_damping`, one design at a time (its own baseline, tuning
    and mode labelling): name -> array ``(n_designs,)``."""
    out = {k: [] for k in QUANTITY_ATTRS}
    for a, zeta_a, alpha_m, alpha_f in designs[list(VARIABLES)].itertuples(index=False):
        ds, _ = s5_modes.lag_damping(rotor, a, zeta_a, alpha_m, alpha_f, n_elements, static_offset, collective_deg)
        for k, v in _plain_values(ds).items():
            out[k].append(float(v.squeeze()))
    return {k: np.array(v) for k, v in out.items()}


def _quantity_variables(values: dict, dims, prefix: str) -> dict[str, xr.Variable]:
    return {f"{prefix}{k}": variable(values[k], dims, *attrs)
            for k, attrs in {**VARIABLE_ATTRS, **QUANTITY_ATTRS}.items() if k in values}


def _thesis_cases(thesis_cases, plain):
    """The thesis grid (``alpha_f = 1``) as a frame and its quantities by one plain-study call on the grid."""
    grid = {v: np.asarray(thesis_cases[v], dtype=float) for v in ("a", "zeta_a", "alpha_m")}
    ds, _ = s5_modes.lag_damping(plain["rotor"], grid["a"], grid["zeta_a"], grid["alpha_m"], 1.0,
                                 plain["n_elements"], plain["static_offset"], plain["collective_deg"])
    mesh = np.meshgrid(*grid.values(), indexing="ij")  # the dataset's (a, zeta_a, alpha_m) order
    frame = pd.DataFrame({**{v: g.ravel() for v, g in zip(grid, mesh)}, "alpha_f": 1.0})[list(VARIABLES)]
    return frame, {k: v.ravel() for k, v in _plain_values(ds).items()}


def elastic_design(*, rotor="bo105", bounds=None, alpha_m_limits=DEFAULT_ALPHA_M_LIMITS, objective=None,
                   constraints=None, thesis_cases=None, n_elements=6, static_offset=s5_modes.STATIC_OFFSET,
                   collective_deg=None, seed=0, restarts=1, tol=1e-4, **solve_options) -> xr.Dataset:
    """The best absorber for the elastic-blade objective against the absorber mass limit, Table 5-3 beside it.

    ``objective``: ``{name, sense}`` (default :data:`DEFAULT_OBJECTIVE`); ``bounds`` (default
    :data:`DEFAULT_BOUNDS`), ``constraints`` and the model arguments as in :func:`elastic_problem`;
    ``alpha_m_limits``: ascending upper limits of ``alpha_m`` (epsilon constraints,
    :func:`rotorabs.design.epsilon_sweep`; ``seed``, ``restarts``, ``tol`` and ``solve_options`` go there,
    default :data:`DEFAULT_SOLVE`, the thesis cases are among the starts; a limit above the bound or the
    budget of ``alpha_m`` acts as that); ``thesis_cases``: ``{a, zeta_a, alpha_m}`` lists whose product at
    ``alpha_f = 1`` is the thesis grid (default :data:`TABLE_5_3_ELASTIC`).

    Variables over ``alpha_m_limit``: the front's design and every quantity, the optimiser's own values
    (``feasible`` flags the limits met), ``verified_*`` by the plain S5 study (:func:`plain_quantities`), and
    ``thesis_best_*``: the thesis case of the best plain-study objective among those with ``alpha_m`` at most
    the limit, within the bounds, meeting the constraints; ``gain`` the front's verified objective beyond it
    (in the objective's sense). Over ``thesis_case``: the cases with their plain-study values (``thesis_*``)
    and ``thesis_feasible``. Scalars: ``nu_lag`` (/rev), ``static_offset`` (/R), ``collective`` (degree).
    """
    objective = {**DEFAULT_OBJECTIVE, **(objective or {})}
    if sorted(objective) != ["name", "sense"]:
        raise ValueError(f"objective takes name and sense, not {sorted(objective)}")
    solve_options = {**DEFAULT_SOLVE, **solve_options}
    model = {"rotor": rotor, "n_elements": n_elements, "static_offset": static_offset,
             "collective_deg": collective_deg}
    limits = np.asarray(alpha_m_limits, dtype=float)
    problem = elastic_problem(bounds, objective=objective["name"], sense=objective["sense"],
                              constraints=constraints, **model)
    sense, objective = objective["sense"], objective["name"]
    thesis, thesis_values = _thesis_cases(TABLE_5_3_ELASTIC if thesis_cases is None else thesis_cases, model)
    budget = np.minimum(limits, problem.variables["alpha_m"][1])  # a limit never widens the bounds or the budget
    swept = design.epsilon_sweep(problem, {"alpha_m": budget}, seed=seed, restarts=restarts, tol=tol,
                                 starts={v: thesis[v].to_numpy() for v in VARIABLES}, **solve_options)
    optimum = {v: swept[v] for v in VARIABLES}
    front = {**optimum, **{k: f(optimum) for k, f in quantities(**model).items()}}
    verified = plain_quantities(pd.DataFrame(optimum), **model)
    sign = 1.0 if problem.maximise else -1.0
    feasible_thesis = design.meets(problem, {**{v: thesis[v].to_numpy() for v in VARIABLES}, **thesis_values})
    best, has_best, best_objective = design.best_within_limits(problem, thesis_values[objective], feasible_thesis,
                                                               thesis["alpha_m"].to_numpy(), limits)
    units, name = QUANTITY_ATTRS[objective]
    labels = [f"a{a:g}_zeta{z:g}_alpha_m{m:g}"
              for a, z, m in thesis[["a", "zeta_a", "alpha_m"]].itertuples(index=False)]
    _, coll, nu = _setup(rotor, n_elements, collective_deg)
    dims, cases = ("alpha_m_limit",), ("thesis_case",)
    flags = {"flag_values": np.array([0, 1], dtype="i1"), "flag_meanings": "infeasible feasible"}
    data = {
        **_quantity_variables(front, dims, ""),
        **_quantity_variables(verified, dims, "verified_"),
        "feasible": variable(swept["feasible"].astype("i1"), dims, "1", "the front design meets every limit", **flags),
        "thesis_best_case": variable(np.where(has_best, np.array(labels)[best], ""), dims, "1",
                                     "Table 5-3 elastic case of the best objective with alpha_m at most the limit, "
                                     "within the bounds, meeting the constraints (empty: none)"),
        "thesis_best_objective": variable(best_objective, dims, units, f"{name}, best such Table 5-3 case (plain S5)"),
        "gain": variable(sign * (verified[objective] - best_objective), dims, units,
                         f"front design beyond the best such Table 5-3 case, {objective} by the plain S5 study "
                         "(positive: better)"),
        **_quantity_variables({**thesis.to_dict("list"), **thesis_values}, cases, "thesis_"),
        "thesis_feasible": variable(feasible_thesis.astype("i1"), cases, "1", "the Table 5-3 case lies within the "
                                    "bounds and meets the constraints", **flags),
        "nu_lag": variable(nu, (), "1", "baseline first rotating lag frequency (/rev), the reference of alpha_f"),
    }
    coords = {
        "alpha_m_limit": variable(limits, dims, "1", "upper limit of the absorber mass ratio alpha_m"),
        "thesis_case": labelled_coordinate("thesis_case", labels, "Table 5-3 elastic absorber case (a, zeta_a, "
                                           "alpha_m; alpha_f = 1)"),
        "static_offset": variable(float(static_offset), (), "1", "absorber static offset x_s / R"),
        "collective": variable(float(np.degrees(coll)), (), "degree", "blade collective pitch of the modes"),
        "n_elements": variable(int(n_elements), (), "1", "number of beam elements"),
    }
    attrs = {"rotor": rotors.load(rotor).name, "objective": objective, "sense": sense, **design.limits_text(problem),
             "optimiser_seed": seed, "optimiser_restarts": restarts, "optimiser_tol": tol,
             "optimiser_options": ", ".join(f"{k}={v}" for k, v in solve_options.items()) or "defaults",
             "optimiser_evaluations": int(swept["evaluations"].sum())}
    return xr.Dataset(data, coords=coords, attrs=attrs)


def findings(ds: xr.Dataset) -> pd.DataFrame:
    """The elastic-blade design results as statements with numbers: columns ``id, statement, value, unit,
    note``. ``ds``: :func:`elastic_design`; one row group per ``alpha_m`` limit."""
    objective, units = ds.attrs["objective"], ds[ds.attrs["objective"]].attrs["units"]
    rows = [("beyond.elastic_design.problem", "objective and constraints", f"{ds.attrs['sense']} {objective}", "",
             f"constraints: {ds.attrs['constraints']}; bounds: {ds.attrs['bounds']}; elastic blade "
             f"({ds.attrs['rotor']}, {int(ds['n_elements'])} elements, static offset {float(ds['static_offset']):g} R, "
             f"alpha_f relative to nu_lag = {float(ds['nu_lag']):.4f} /rev)")]
    for limit in ds["alpha_m_limit"].values:
        point, key = ds.sel(alpha_m_limit=limit), f"alpha_m_{limit:g}"
        design_text = ", ".join(f"{v} = {float(point[v]):.4f}" for v in VARIABLES)
        rows += design.front_rows(
            f"beyond.elastic_design.{key}", point, objective, units, within=f"with alpha_m <= {limit:g}",
            plain=f"{design_text}; plain S5 study (s5_modes.lag_damping); lag "
                  f"{float(point['verified_elastic_lag_damping_ratio']):.4f}, smaller of lag and absorber "
                  f"{float(point['verified_elastic_min_damping_ratio']):.4f}",
            study="plain S5 study", thesis_case="Table 5-3 elastic case", thesis_table="Table 5-3")
    return findings_frame(rows)
