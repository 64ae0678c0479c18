"""Beyond the thesis: design of the radial absorber for the ground-resonance margin on the S3 model.

The model is the 8-degree-of-freedom multiblade rotor-body system of Chapter 3
(:mod:`rotorabs.models.ground_resonance`, AFDD rotor, :mod:`rotorabs.studies.s3`):
nondimensional time ``psi = Omega t``, eigenvalues ``s`` in 1/rev, decay rates
``-Re(s) Omega`` in 1/s (negative: unstable). Design variables: ``a`` (absorber distance
from the hinge / ``(R - e)``), ``zeta_a`` (absorber damping ratio) and ``alpha_m``
(``3 alpha_m = m_a (R - e)^2 / I_beta``); the spring is tuned as in S3, ``alpha_f = 1`` at
``tuning_rpm`` (thesis Eq. 3.84), so ``alpha_f`` varies with the rotor speed and the absorber
diverges statically above :func:`rotorabs.models.ground_resonance.divergence_rpm` (those
speeds are left out, as S3 masks them).

The vocabulary of objectives and constraints (:data:`QUANTITIES`, resolved by
:func:`rotorabs.design.named_problem`):

* ``ground_resonance_margin`` (1/s): the smallest decay rate of the eight rotor-body modes
  over the design's RPM grid, as S3's stability table takes it;
* ``min_damping_ratio`` (1): the smallest fixed-frame modal damping ratio ``-Re s / |s|``
  at ``design_rpm`` (the lag damping at the design point);
* ``min_damping_ratio_over_rpm`` (1): the same over the design's RPM grid (its minimum over the
  RPM range);
* ``failure_margin`` (1/s): the smallest decay rate of the ground-resonance modes (fixed-frame
  frequency below :data:`GROUND_RESONANCE_BAND`) over the design's RPM grid with any one
  absorber failed (:data:`ONE_ABSORBER_FAILURES`): the rotor of dissimilar blades, periodic in
  the multiblade frame, by Floquet theory (:func:`rotorabs.studies.beyond_failures.failure_decay_rates`,
  step doubling to :data:`FAILURE_TOLERANCE`), all designs, failures and speeds one stacked
  integration. About 1.7 ms per design, failure and speed: 150 times the intact margin's cost, so the
  default run evaluates it at the front and the Table 3-5 cases rather than optimising on it;
* ``alpha_m`` (1), the absorber mass budget, as a constraint (it narrows the bounds).

The 1/rev absorber stroke is not in the vocabulary: the S3 model is an eigen-analysis of the
rotor-body system with no lag forcing (the stroke per degree of lag is the S2 study's,
:mod:`rotorabs.studies.beyond_design`). A whole population over the RPM grid is one batched
eigen-analysis (no per-design loop).

:func:`ground_resonance_design` sweeps the objective against the upper limit of ``alpha_m``
(epsilon constraints, :func:`rotorabs.design.epsilon_sweep`), places the Table 3-5 cases on the
front with their values from the plain S3 study (:func:`rotorabs.studies.s3.rpm_sweep`), and
re-runs the plain study at every front design and evaluates ``failure_margin`` there and at the
Table 3-5 cases; :func:`findings` states the gain over the best thesis case of no more absorber
mass and what one failed absorber leaves of the margin.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import xarray as xr

from rotorabs import design, linear
from rotorabs.claims import findings_frame
from rotorabs.datasets import variable
from rotorabs.models import ground_resonance as model
from rotorabs.studies import beyond_failures, s3
from rotorabs.studies.grid import labelled_coordinate

__all__ = ["ONE_ABSORBER_FAILURES", "FAILURE_TOLERANCE", "GROUND_RESONANCE_BAND", "VARIABLES", "failure_margins",
           "QUANTITY_ATTRS", "OBJECTIVES", "CONSTRAINTS", "DEFAULT_OBJECTIVE", "quantities", "gr_problem",
           "plain_quantities", "ground_resonance_design", "findings"]

VARIABLES = ("a", "zeta_a", "alpha_m")
"""The S3 design variables, in the order of :func:`rotorabs.studies.s3.rpm_sweep`'s arguments."""
VARIABLE_ATTRS = {"a": ("1", "absorber distance from the flap hinge / (R - e)"),
                  "zeta_a": ("1", "absorber damping ratio"),
                  "alpha_m": ("1", "absorber mass ratio, 3 alpha_m = m_a (R - e)^2 / I_beta")}
QUANTITY_ATTRS = {
    "ground_resonance_margin": ("s-1", "smallest modal decay rate -Re(s) Omega over the design rpm grid "
                                       "(negative: unstable)"),
    "min_damping_ratio": ("1", "smallest fixed-frame modal damping ratio at the design rotor speed"),
    "min_damping_ratio_over_rpm": ("1", "smallest fixed-frame modal damping ratio over the design rpm grid"),
    "failure_margin": ("s-1", "smallest decay rate -Re(s) Omega of the modes below the ground-resonance band "
                              "frequency over the design rpm grid with any one absorber failed (negative: unstable)"),
}
"""Units and long names of the quantities of :func:`quantities`."""
OBJECTIVES = tuple(QUANTITY_ATTRS)
"""Names an objective may take."""
CONSTRAINTS = (*QUANTITY_ATTRS, "alpha_m")
"""Names a constraint may take (``alpha_m``: the absorber mass budget, a bound)."""
ONE_ABSORBER_FAILURES = ("spring_broken", "damper_failed", "jammed", "mass_separated")
"""The failure states of ``failure_margin`` by default: every state of one absorber
(:data:`rotorabs.studies.beyond_failures.FAILURE_MODELS`) but ``none`` and ``no_absorbers``."""
GROUND_RESONANCE_BAND = 6.0
"""Upper fixed-frame frequency (Hz) of the modes of ``failure_margin``: the AFDD body modes (2.0 and 4.0 Hz)
and the regressing lag that coalesces with them (3.8-3.9 Hz near 740 RPM), below the fixed-frame
frequencies of the absorbers' own modes (about 18-25 Hz over the design speeds), which a failed damper
leaves lightly damped without any ground resonance."""
FAILURE_TOLERANCE = 1e-3
"""Step-doubling tolerance (1/s) of the Floquet integration behind ``failure_margin``. It bounds the error estimate
of the least-stable exponent of all modes (with a failed damper the failed absorber's own, above the band), not
that of the band's least-stable mode, whose error is not estimated; the tests compare the band margin with
Hill's method. 1 % of the smallest band margin found (0.10 1/s, a Table 3-5 case)."""
DEFAULT_OBJECTIVE = {"name": "ground_resonance_margin", "sense": "maximise"}
"""The objective of :func:`ground_resonance_design` unless given."""


def _eigenvalues(values: dict, rpm, tuning_rpm, population):
    """Eigenvalues (1/rev) ``(n_pop, n_rpm, 16)`` of a population over ``rpm`` (RPM array), one batched
    eigen-analysis, and the absorber's static-divergence flags ``(n_rpm,)``."""
    params = model.rotor_parameters(values, rpm)
    alpha_f, diverged = model.absorber_frequency_ratio(values, rpm, tuning_rpm)
    params.update({v: np.asarray(population[v], dtype=float)[:, None] for v in VARIABLES},
                  alpha_f=np.nan_to_num(alpha_f))  # diverged speeds are dropped by the callers
    return np.linalg.eigvals(linear.state_matrix(*model.matrices(params))), diverged


def quantities(rotor, rpm, *, design_rpm=720.0, tuning_rpm=750.0, failures=ONE_ABSORBER_FAILURES,
               failure_tol=FAILURE_TOLERANCE, stop_position=1.0) -> dict:
    """The vocabulary: name -> batched function of a population (:data:`VARIABLES` -> ``(n_pop,)``).

    ``ground_resonance_margin`` over the ascending ``rpm`` (RPM) where the absorber has not
    diverged, in 1/s; ``min_damping_ratio`` at ``design_rpm`` (RPM); ``failure_margin`` over the
    same speeds and ``failures`` (Floquet, decay-rate tolerance ``failure_tol`` in 1/s; a broken
    spring puts the mass on the stop at ``stop_position``, from the hinge over ``R - e``). ``rotor``
    as in :func:`rotorabs.studies.s3.rpm_sweep`.
    """
    unknown = set(failures) - set(ONE_ABSORBER_FAILURES)
    if unknown:
        raise ValueError(f"failure states {sorted(unknown)} are not failures of one absorber; allowed: "
                         f"{', '.join(ONE_ABSORBER_FAILURES)}")
    values = s3.parameter_values(rotor)
    rpm = np.asarray(rpm, dtype=float)
    kept = rpm[~model.absorber_frequency_ratio(values, rpm, tuning_rpm)[1]]
    omega = kept * np.pi / 30

    def margin(population):
        s, _ = _eigenvalues(values, kept, tuning_rpm, population)
        return (-s.real * omega[:, None]).min(axis=(-2, -1))

    def damping_over_rpm(population):
        s, _ = _eigenvalues(values, kept, tuning_rpm, population)
        return (-s.real / np.abs(s)).min(axis=(-2, -1))

    def damping(population):
        s, diverged = _eigenvalues(values, np.array([float(design_rpm)]), tuning_rpm, population)
        if diverged.any():
            raise ValueError(f"the absorber tuned at {tuning_rpm:g} RPM has diverged at design_rpm {design_rpm:g}")
        return (-s.real / np.abs(s)).min(axis=(-2, -1))

    def failure_margin(population):
        return failure_margins(values, kept, population, failures=failures, tuning_rpm=tuning_rpm,
                               stop_position=stop_position, tol=failure_tol)[0]

    return {"ground_resonance_margin": margin, "min_damping_ratio": damping,
            "min_damping_ratio_over_rpm": damping_over_rpm, "failure_margin": failure_margin}


def failure_margins(rotor, rpm, population, *, failures=ONE_ABSORBER_FAILURES, tuning_rpm=750.0, stop_position=1.0,
                    tol=FAILURE_TOLERANCE, band_hz=GROUND_RESONANCE_BAND):
    """``failure_margin`` (1/s) of each design of ``population`` (:data:`VARIABLES` -> ``(n_pop,)``).

    The smallest decay rate of the modes below ``band_hz`` (fixed-frame Hz) over ``rpm`` (RPM; speeds where
    the tuned absorber has diverged excluded by the caller) and ``failures``: one stacked Floquet integration
    (:func:`rotorabs.studies.beyond_failures.failure_decay_rates`). Returns ``(margin, worst, all_modes)``:
    arrays ``(n_pop,)`` of the margin, the name of the failure state that sets it, and the smallest decay
    rate of all modes (1/s; with a failed damper that of the failed absorber's own lightly damped mode).
    """
    res, _, _ = beyond_failures.failure_decay_rates(
        rotor, rpm, *(np.asarray(population[v], dtype=float) for v in VARIABLES), failures, tuning_rpm=tuning_rpm,
        stop_position=stop_position, tol=tol, band_hz=band_hz)
    per_failure = res["band_decay_rate"].min(axis=-1)  # (failure, n_pop)
    return (per_failure.min(axis=0), np.asarray(failures)[per_failure.argmin(axis=0)],
            res["decay_rate"].min(axis=(0, -1)))


def gr_problem(rotor, rpm, bounds, *, objective="ground_resonance_margin", sense="maximise", constraints=None,
               **options) -> design.Problem:
    """The S3 design problem named by the vocabulary (:func:`quantities`, :data:`CONSTRAINTS`).

    ``bounds``: ``(lower, upper)`` of each of :data:`VARIABLES`; ``objective``, ``sense``,
    ``constraints`` (name -> ``{lower, upper}``) as in :func:`rotorabs.design.named_problem`,
    which refuses an unknown name with the allowed ones; ``options`` those of :func:`quantities`.
    """
    if sorted(bounds) != sorted(VARIABLES):
        raise ValueError(f"bounds must name each of {VARIABLES} once, not {sorted(bounds)}")
    return design.named_problem({v: tuple(bounds[v]) for v in VARIABLES}, quantities(rotor, rpm, **options),
                                objective, sense=sense, constraints=constraints)


def plain_quantities(rotor, rpm, designs: pd.DataFrame, *, design_rpm=720.0, tuning_rpm=750.0, label_rpm=500.0,
                     failures=None):
    """``ground_resonance_margin``, ``min_damping_ratio`` and ``min_damping_ratio_over_rpm`` of each row of
    ``designs`` (columns :data:`VARIABLES`) by the plain S3 study, :func:`rotorabs.studies.s3.rpm_sweep` (mode
    tracking and divergence masking included), one design at a time: over ``rpm`` and at ``design_rpm``. With
    ``failures`` (``{failures, failure_tol, stop_position}`` of :func:`quantities`) also
    ``failure_margin`` by the plain failure study, :func:`rotorabs.studies.beyond_failures.failure_stability`,
    one design at a time over the speeds of ``rpm`` where the tuned absorber has not diverged."""
    rpm = np.asarray(rpm, dtype=float)
    grid = np.union1d(rpm, [float(design_rpm)])
    out = {"ground_resonance_margin": [], "min_damping_ratio": [], "min_damping_ratio_over_rpm": []}
    if failures is not None:
        out["failure_margin"] = []
        kept = rpm[~model.absorber_frequency_ratio(s3.parameter_values(rotor), rpm, tuning_rpm)[1]]
    for row in designs[list(VARIABLES)].itertuples(index=False):
        sweep = s3.rpm_sweep(grid, *row, tuning_rpm=tuning_rpm, label_rpm=label_rpm, rotor=rotor)
        out["ground_resonance_margin"].append(float(sweep["decay_rate"].sel(rpm=rpm).min()))
        out["min_damping_ratio"].append(float(sweep["damping_ratio"].sel(rpm=float(design_rpm)).min()))
        out["min_damping_ratio_over_rpm"].append(float(sweep["damping_ratio"].sel(rpm=rpm).min()))
        if failures is not None:
            study = beyond_failures.failure_stability(kept, *row, failures=tuple(failures["failures"]),
                                                      tuning_rpm=tuning_rpm, stop_position=failures["stop_position"],
                                                      rotor=rotor, tol=failures["failure_tol"],
                                                      band_hz=GROUND_RESONANCE_BAND)
            out["failure_margin"].append(float(study["body_band_decay_rate"].min()))
    return {k: np.array(v) for k, v in out.items()}


def _quantity_variables(values: dict, dims, prefix: str) -> dict[str, xr.Variable]:
    return {f"{prefix}{k}": variable(values[k], dims, *attrs)
            for k, attrs in {**VARIABLE_ATTRS, **QUANTITY_ATTRS}.items() if k in values}


def ground_resonance_design(rotor, *, rpm, bounds, alpha_m_limits, thesis_cases, objective=None, constraints=None,
                            design_rpm=720.0, tuning_rpm=750.0, label_rpm=500.0, failures=ONE_ABSORBER_FAILURES,
                            failure_tol=FAILURE_TOLERANCE, stop_position=1.0, seed=0, restarts=1, tol=1e-4,
                            **solve_options) -> xr.Dataset:
    """The best absorber for the S3 objective against the absorber mass limit, the Table 3-5 cases beside it.

    ``rpm``: ascending rotor speeds of the margin (RPM); ``objective``: ``{name, sense}`` (default
    :data:`DEFAULT_OBJECTIVE`); ``bounds``, ``constraints``, ``design_rpm``, ``tuning_rpm`` as in
    :func:`gr_problem`, ``label_rpm`` as in :func:`rotorabs.studies.s3.rpm_sweep`; ``alpha_m_limits``:
    ascending upper limits of ``alpha_m`` (epsilon constraints, :func:`rotorabs.design.epsilon_sweep`;
    ``seed``, ``restarts``, ``tol`` and ``solve_options`` go there, the thesis cases are among the
    starts; a limit above the bound or the budget of ``alpha_m`` acts as that); ``thesis_cases``:
    ``{a, zeta_a, alpha_m}`` lists whose product is the Table 3-5 grid; ``failures``, ``failure_tol`` and
    ``stop_position`` those of ``failure_margin`` (:func:`quantities`).

    Variables over ``alpha_m_limit``: the front's design and both quantities, the optimiser's own
    values (``feasible`` flags the limits met), ``verified_*`` by the plain S3 study
    (:func:`plain_quantities`), and ``thesis_best_*``: the thesis case of the best verified objective
    among those with ``alpha_m`` at most the limit that meet the constraints, ``gain`` the front's
    verified objective beyond it (in the objective's sense). Over ``thesis_case``: the cases with
    their plain-study values (``thesis_*``) and ``thesis_feasible``. ``failure_margin`` and
    ``worst_failure`` (the failure state that sets it) at the front designs and the Table 3-5 cases
    (``thesis_failure_margin``, ``thesis_worst_failure``), whatever the objective; the rotor of one failed
    absorber by Floquet theory, one stacked integration for all of them.
    """
    objective = {**DEFAULT_OBJECTIVE, **(objective or {})}
    if sorted(objective) != ["name", "sense"]:
        raise ValueError(f"objective takes name and sense, not {sorted(objective)}")
    rpm, limits = np.asarray(rpm, dtype=float), np.asarray(alpha_m_limits, dtype=float)
    options = {"design_rpm": design_rpm, "tuning_rpm": tuning_rpm, "failures": tuple(failures),
               "failure_tol": failure_tol, "stop_position": stop_position}
    problem = gr_problem(rotor, rpm, bounds, objective=objective["name"], sense=objective["sense"],
                         constraints=constraints, **options)
    sense, objective = objective["sense"], objective["name"]
    plain = {"design_rpm": design_rpm, "tuning_rpm": tuning_rpm, "label_rpm": label_rpm}
    grid = np.meshgrid(*(np.asarray(thesis_cases[v], dtype=float) for v in VARIABLES), indexing="ij")
    thesis = pd.DataFrame({v: g.ravel() for v, g in zip(VARIABLES, grid)})
    thesis_values = {**thesis.to_dict("list"), **plain_quantities(rotor, rpm, thesis, **plain)}
    budget = np.minimum(limits, problem.variables["alpha_m"][1])  # a limit never widens the bounds or the budget
    swept = design.epsilon_sweep(problem, {"alpha_m": budget}, seed=seed, restarts=restarts, tol=tol,
                                 starts={v: thesis[v].to_numpy() for v in VARIABLES}, **solve_options)
    optimum = {v: swept[v] for v in VARIABLES}
    vocabulary = quantities(rotor, rpm, **options)  # failure_margin below, with the Table 3-5 cases
    front = {**optimum, **{k: f(optimum) for k, f in vocabulary.items() if k != "failure_margin"}}
    values = s3.parameter_values(rotor)
    kept = rpm[~model.absorber_frequency_ratio(values, rpm, tuning_rpm)[1]]
    both = {v: np.concatenate([optimum[v], thesis[v].to_numpy()]) for v in VARIABLES}
    margin, worst, all_modes = failure_margins(values, kept, both, failures=tuple(failures), tuning_rpm=tuning_rpm,
                                               stop_position=stop_position, tol=failure_tol)
    n_front = limits.size
    front["failure_margin"], thesis_values["failure_margin"] = margin[:n_front], margin[n_front:]
    verified = plain_quantities(rotor, rpm, pd.DataFrame(optimum), **plain,
                                failures={k: options[k] for k in ("failures", "failure_tol", "stop_position")})
    sign = 1.0 if problem.maximise else -1.0
    thesis_arrays = {k: np.asarray(v) for k, v in thesis_values.items()}
    feasible_thesis = design.meets(problem, thesis_arrays, variables=("alpha_m",))
    best, has_best, best_objective = design.best_within_limits(problem, thesis_arrays[objective], feasible_thesis,
                                                               thesis_arrays["alpha_m"], limits)
    units, name = QUANTITY_ATTRS[objective]
    labels = [f"a{a:g}_zeta{z:g}_alpha_m{m:g}" for a, z, m in thesis[list(VARIABLES)].itertuples(index=False)]
    dims, cases = ("alpha_m_limit",), ("thesis_case",)
    data = {
        **_quantity_variables(front, dims, ""),
        **_quantity_variables(verified, dims, "verified_"),
        "feasible": variable(swept["feasible"].astype("i1"), dims, "1", "the front design meets every limit",
                             flag_values=np.array([0, 1], dtype="i1"), flag_meanings="infeasible feasible"),
        "thesis_best_case": variable(np.where(has_best, np.array(labels)[best], ""), dims, "1",
                                     "Table 3-5 case of the best objective with alpha_m at most the limit, meeting "
                                     "the constraints (empty: none)"),
        "thesis_best_objective": variable(best_objective, dims, units, f"{name}, best such Table 3-5 case (plain S3)"),
        "gain": variable(sign * (verified[objective] - best_objective), dims, units,
                         f"front design beyond the best such Table 3-5 case, {objective} by the plain S3 study "
                         "(positive: better)"),
        **_quantity_variables(thesis_values, cases, "thesis_"),
        "worst_failure": variable(worst[:n_front], dims, "1", "failure state that sets failure_margin"),
        "thesis_worst_failure": variable(worst[n_front:], cases, "1", "failure state that sets thesis_failure_margin"),
        **{f"{prefix}failure_all_modes_decay_rate": variable(
            values_, dims_, "s-1", "smallest decay rate of all modes over the design rpm grid with any one absorber "
            "failed (a failed damper: the failed absorber's own mode)")
           for prefix, values_, dims_ in (("", all_modes[:n_front], dims), ("thesis_", all_modes[n_front:], cases))},
        "thesis_feasible": variable(feasible_thesis.astype("i1"), cases, "1", "the Table 3-5 case meets the "
                                    "constraints", flag_values=np.array([0, 1], dtype="i1"),
                                    flag_meanings="infeasible feasible"),
    }
    coords = {
        "alpha_m_limit": variable(limits, dims, "1", "upper limit of the absorber mass ratio alpha_m"),
        "thesis_case": labelled_coordinate("thesis_case", labels, "Table 3-5 absorber case (a, zeta_a, alpha_m)"),
        "rpm": variable(rpm, ("rpm",), "min-1", "rotor speeds of the ground-resonance margin"),
        **{k: xr.Variable((), float(v), attrs={"units": "min-1", "long_name": text}) for k, v, text in (
            ("design_rpm", design_rpm, "rotor speed of min_damping_ratio"),
            ("tuning_rpm", tuning_rpm, "rotor speed where alpha_f = 1 (Eq. 3.84)"))},
    }
    attrs = {"objective": objective, "sense": sense, **design.limits_text(problem),
             "failure_states": ", ".join(failures), "failure_decay_rate_tolerance": failure_tol,
             "ground_resonance_band_hz": GROUND_RESONANCE_BAND,
             "stop_position": stop_position,
             "optimiser_seed": seed, "optimiser_restarts": restarts, "optimiser_tol": tol,
             "optimiser_options": ", ".join(f"{k}={v}" for k, v in solve_options.items()) or "defaults",
             "optimiser_evaluations": int(swept["evaluations"].sum())}
    return xr.Dataset(data, coords=coords, attrs=attrs)


def findings(ds: xr.Dataset) -> pd.DataFrame:
    """The ground-resonance design results as statements with numbers: columns ``id, statement, value, unit,
    note``. ``ds``: :func:`ground_resonance_design`; one row group per ``alpha_m`` limit."""
    objective, units = ds.attrs["objective"], ds[ds.attrs["objective"]].attrs["units"]
    rows = [("beyond.gr_design.problem", "objective and constraints", f"{ds.attrs['sense']} {objective}", "",
             f"constraints: {ds.attrs['constraints']}; bounds: {ds.attrs['bounds']}; margin over "
             f"{float(ds['rpm'][0]):g}-{float(ds['rpm'][-1]):g} RPM ({ds.sizes['rpm']} speeds)")]
    for limit in ds["alpha_m_limit"].values:
        point, key = ds.sel(alpha_m_limit=limit), f"alpha_m_{limit:g}"
        design_text = ", ".join(f"{v} = {float(point[v]):.4f}" for v in VARIABLES)
        rows += [
            *design.front_rows(f"beyond.gr_design.{key}", point, objective, units, within=f"with alpha_m <= {limit:g}",
                               plain=f"{design_text}; plain S3 study (s3.rpm_sweep)", study="plain S3 study",
                               thesis_case="Table 3-5 case", thesis_table="Table 3-5"),
            (f"beyond.gr_design.{key}.failure_margin", "margin of that optimum with any one absorber failed",
             float(point["verified_failure_margin"]), "s-1",
             f"modes below {ds.attrs['ground_resonance_band_hz']:g} Hz, set by {point['worst_failure'].values} "
             f"({ds.attrs['failure_states']}; Floquet, plain failure study); "
             f"{'stable' if float(point['verified_failure_margin']) > 0 else 'unstable'}; intact "
             f"{float(point['verified_ground_resonance_margin']):.4g} 1/s; all modes "
             f"{float(point['failure_all_modes_decay_rate']):.4g} 1/s"),
        ]
    tolerant = ds["thesis_failure_margin"].values > 0
    weakest = int(np.argmin(ds["thesis_failure_margin"].values))
    rows.append(("beyond.gr_design.thesis_failure_tolerant", "Table 3-5 cases stable with any one absorber failed",
                 f"{int(tolerant.sum())} of {tolerant.size}", "",
                 f"least margin {float(ds['thesis_failure_margin'][weakest]):.4g} 1/s "
                 f"({ds['thesis_case'].values[weakest]}, {ds['thesis_worst_failure'].values[weakest]})"))
    return findings_frame(rows)
