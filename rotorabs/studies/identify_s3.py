"""Issue #13, study S3: the AFDD lag-frequency inputs behind the thesis' ``alpha_f`` range (Eq. 3.84).

Section 3.5 states that, with the absorber tuned to ``alpha_f = 1`` at 750 RPM, "rotational speeds
of 540 RPM to 830 RPM correspond to an alpha_f range of 1.5 - 0.5" (claims ``S3.alpha_f.at_540rpm``,
``S3.alpha_f.at_830rpm``). Eq. 3.84,

    alpha_f(Omega)^2 = (k_a/m_a - Omega^2) / (omega_zeta0^2 + e S* Omega^2),
    k_a/m_a = omega_zeta0^2 + (1 + e S*) Omega_t^2,

depends on two inputs the thesis does not print (:mod:`rotorabs.models.ground_resonance`): the
non-rotating lag frequency ``omega_zeta0`` (rotor-file ``lag_frequency_nonrotating``, assumed 6.70 Hz)
and the blade mass distribution through ``S* = S_beta (R - e) / I_beta`` (1.5, a uniform blade).

Stated before fitting:

* parameters (:data:`LAG_FREQUENCY_FACTOR`, :data:`S_BETA_STAR`): ``omega_zeta0`` as a factor on the
  rotor file's value, bounds 0.5-2 (3.35-13.4 Hz, a soft-inplane model rotor); ``S*`` in 1-2.5
  (``S* >= 1`` for any blade whose mass lies between hinge and tip, since ``r <= R - e`` there;
  2.5: a strongly root-heavy blade);
* uncertainty: the printed precision of 1.5 and 0.5 (one decimal, :func:`rotorabs.identify.rounding_sigma`);
* split: the two ``alpha_f`` statements identify; the Table 3-5 sweep outcome validates
  (``S3.cases_stabilized``, ``S3.unstabilized_case``): the 18 cases run at the identified inputs with
  the plain S3 sweep (:func:`rotorabs.studies.s3.rpm_sweep`, :func:`rotorabs.studies.s3.stability_table`).

Besides the fit, :func:`exact_solution` solves the two statements exactly (two linear equations in
``omega_zeta0^2`` and ``e S*``): it needs ``e S* < 0``, i.e. no blade reproduces both, which is why the
two-parameter fit ends on the bound ``S* = 1`` (verdict "not identifiable").
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import xarray as xr

from rotorabs.claims import default_tolerance, load_thesis_claims
from rotorabs.datasets import variable
from rotorabs.identify import (
    DIFFERS,
    FITTED,
    REPRODUCED_ON_VALIDATION,
    Identification,
    Parameter,
    Targets,
    identify,
    score_validation,
)
from rotorabs.models import ground_resonance as gr
from rotorabs.scenarios import THESIS_INCONSISTENCY
from rotorabs.studies import s3

LAG_FREQUENCY_FACTOR = Parameter("lag_frequency_factor", 0.5, 2.0, units="1")
"""Non-rotating lag frequency / the rotor file's ``lag_frequency_nonrotating`` (6.70 Hz for ``afdd``)."""
S_BETA_STAR = Parameter("s_beta_star", 1.0, 2.5, units="1")
"""Blade first-moment parameter ``S* = S_beta (R - e) / I_beta`` (1.5: uniform blade)."""
PARAMETERS = {p.name: p for p in (LAG_FREQUENCY_FACTOR, S_BETA_STAR)}
DEFAULT_S_BETA_STAR = 1.5

FITTED_IDS = ("S3.alpha_f.at_540rpm", "S3.alpha_f.at_830rpm")
VALIDATION_IDS = ("S3.cases_stabilized", "S3.unstabilized_case")
TARGET_RPM = (540.0, 830.0)
TABLE_3_5 = {"a": (0.3, 0.5, 0.7), "zeta_a": (0.3, 0.5), "alpha_m": (0.01, 0.03, 0.05)}
SPLIT = ("the two alpha_f statements of Section 3.5 identify; the outcome of the 18 Table 3-5 cases "
         "(count stabilised, the one case not stabilised) validates")


def split(free=("lag_frequency_factor", "s_beta_star")) -> Identification:
    """The identification / validation split: every free input fitted on both ``alpha_f`` claims."""
    return Identification(fitted={n: FITTED_IDS for n in free}, validation={n: VALIDATION_IDS for n in free},
                          split=SPLIT)


def _theta_dict(theta, free, fixed):
    """``{name: column}`` of all parameters from a batch ``theta (k, len(free))`` and the fixed values."""
    theta = np.atleast_2d(np.asarray(theta, dtype=float))
    out = {n: np.full(theta.shape[0], float(v)) for n, v in fixed.items()}
    out |= {n: theta[:, i] for i, n in enumerate(free)}
    return out


def alpha_f_model(rotor="afdd", rpm=TARGET_RPM, tuning_rpm=750.0, free=("lag_frequency_factor", "s_beta_star"),
                  fixed=None):
    """Batch model ``theta (k, len(free)) -> alpha_f (k, len(rpm))`` by Eq. 3.84
    (:func:`rotorabs.models.ground_resonance.absorber_frequency_ratio`); the parameters not ``free``
    take ``fixed`` (default: factor 1, ``S* = 1.5``). A diverged point (``alpha_f`` undefined) gives 0."""
    values = s3.parameter_values(rotor)
    fixed = {"lag_frequency_factor": 1.0, "s_beta_star": DEFAULT_S_BETA_STAR, **(fixed or {})}
    fixed = {k: v for k, v in fixed.items() if k not in free}
    rpm = np.asarray(rpm, dtype=float)

    def model(theta):
        p = _theta_dict(theta, free, fixed)
        rows = []
        for f, s in zip(p["lag_frequency_factor"], p["s_beta_star"]):
            v = {**values, "lag_frequency_nonrotating": values["lag_frequency_nonrotating"] * f}
            af, _ = gr.absorber_frequency_ratio(v, rpm, tuning_rpm, s_beta_star=s)
            rows.append(np.nan_to_num(af, nan=0.0))
        return np.array(rows)
    return model


def exact_solution(rotor="afdd", rpm=TARGET_RPM, alpha_f=(1.5, 0.5), tuning_rpm=750.0) -> dict:
    """The inputs that give exactly ``alpha_f`` at ``rpm`` (Eq. 3.84 as two linear equations).

    With ``w = omega_zeta0^2`` and ``b = e S*``, ``alpha^2 (w + b W^2) = w + (1 + b) W_t^2 - W^2`` at each
    speed ``W`` (rad/s): linear in ``(w, b)``. Returns ``lag_frequency_hz`` (NaN when ``w < 0``),
    ``omega_zeta0_squared`` (rad^2/s^2), ``e_s_star`` (``e S*``), ``s_beta_star`` (``b / e``) and ``e``.
    """
    values = s3.parameter_values(rotor)
    e = values["hinge_offset"] / (values["radius"] - values["hinge_offset"])
    W = np.asarray(rpm, dtype=float) * np.pi / 30
    Wt = tuning_rpm * np.pi / 30
    al2 = np.asarray(alpha_f, dtype=float) ** 2
    A = np.column_stack([al2 - 1.0, al2 * W**2 - Wt**2])
    rhs = Wt**2 - W**2
    w, b = np.linalg.solve(A, rhs)
    return {"omega_zeta0_squared": float(w), "lag_frequency_hz": float(np.sqrt(w) / (2 * np.pi)) if w >= 0 else np.nan,
            "e_s_star": float(b), "s_beta_star": float(b / e), "e": float(e)}


def alpha_f_counterexample(thesis_claims, rotor="afdd", tuning_rpm=750.0) -> xr.Dataset:
    """Whether any blade gives both ``alpha_f`` statements of Section 3.5 (the computed counter-example).

    :func:`exact_solution` solves Eq. 3.84 for the two statements together; a physical blade has
    ``S* >= 1`` (:data:`S_BETA_STAR`'s lower bound: its mass lies between hinge and tip). Over ``claim``
    (:data:`FITTED_IDS`): ``thesis_value``, ``model_value`` (Eq. 3.84 at the rotor file's inputs and
    ``S* = 1.5``), ``tolerance`` and ``status``: ``reproduced`` within tolerance, else
    ``explained: thesis inconsistency`` when the joint solution needs ``S* < 1`` (or an imaginary
    non-rotating lag frequency), else ``differs``. Scalars: the joint solution's
    ``required_s_beta_star``, ``required_lag_frequency`` (Hz) and ``e_s_star``. ``tuning_rpm``: alpha_f = 1 there.
    """
    printed = load_thesis_claims(thesis_claims).set_index("id")["thesis_value"]
    thesis = np.array([float(printed[c]) for c in FITTED_IDS])
    model = alpha_f_model(rotor, TARGET_RPM, tuning_rpm, free=())(np.empty((1, 0)))[0]
    joint = exact_solution(rotor, TARGET_RPM, thesis, tuning_rpm)
    impossible = joint["s_beta_star"] < S_BETA_STAR.lower or not np.isfinite(joint["lag_frequency_hz"])
    tol = np.array([default_tolerance(str(printed[c])) for c in FITTED_IDS])
    within = np.abs(model - thesis) <= tol + 1e-12
    status = np.where(within, "reproduced", THESIS_INCONSISTENCY if impossible else DIFFERS)
    C = ("claim",)
    ds = xr.Dataset(
        {
            "thesis_value": variable(thesis, C, "1", "alpha_f stated in thesis Section 3.5"),
            "model_value": variable(model, C, "1", "alpha_f by Eq. 3.84 at the rotor file's inputs, S* = 1.5"),
            "tolerance": variable(tol, C, "1", "claims tolerance"),
            "status": variable(status, C, "1", "reproduced, explained: thesis inconsistency, or differs"),
            "required_s_beta_star": variable(joint["s_beta_star"], (), "1",
                                             "S* = S_beta (R - e) / I_beta that gives both statements"),
            "required_lag_frequency": variable(joint["lag_frequency_hz"], (), "Hz",
                                               "non-rotating lag frequency that gives both statements"),
            "e_s_star": variable(joint["e_s_star"], (), "1", "e S* that gives both statements"),
            "minimum_s_beta_star": variable(S_BETA_STAR.lower, (), "1", "smallest S* of a physical blade"),
        },
        coords={"claim": variable(np.array(FITTED_IDS), C, "1", "thesis claim id"),
                "rotor_speed": variable(np.array(TARGET_RPM), C, "min-1", "rotor speed of the statement")},
    )
    ds["tuning_rpm"] = variable(float(tuning_rpm), (), "min-1", "rotor speed where alpha_f = 1")
    return ds


def validation_sweep(lag_frequency_factor=1.0, s_beta_star=DEFAULT_S_BETA_STAR, rotor="afdd", rpm=None,
                     tuning_rpm=750.0, label_rpm=500.0, grid=None) -> pd.DataFrame:
    """The plain S3 sweep of the Table 3-5 cases at the given inputs: :func:`rotorabs.studies.s3.stability_table`
    (one row per case, ``instability_removed``) with the baseline at the same inputs."""
    rpm = np.linspace(200.0, 1000.0, 321) if rpm is None else np.asarray(rpm, dtype=float)
    grid = TABLE_3_5 if grid is None else grid
    values = s3.parameter_values(rotor)
    values = {**values, "lag_frequency_nonrotating": values["lag_frequency_nonrotating"] * lag_frequency_factor}
    sweep = s3.rpm_sweep(rpm, grid["a"], grid["zeta_a"], grid["alpha_m"], tuning_rpm=tuning_rpm,
                         label_rpm=label_rpm, s_beta_star=s_beta_star, rotor=values)
    baseline = s3.rpm_sweep(rpm, tuning_rpm=tuning_rpm, label_rpm=label_rpm, s_beta_star=s_beta_star, rotor=values)
    return s3.stability_table(sweep, baseline)


def _case_text(table: pd.DataFrame) -> str:
    """The cases not stabilised, as the claims table prints them (``"none"`` if every one is)."""
    kept = table[~table["instability_removed"]]
    return " ".join(f"{r.a:g} {r.zeta_a:g} {r.alpha_m:g}" for r in kept.itertuples()) or "none"


def study(thesis_claims, rotor="afdd", free=("lag_frequency_factor", "s_beta_star"), bounds=None, fixed=None,
          tuning_rpm=750.0, label_rpm=500.0, rpm=None, n_starts: int = 8, profile_points: int = 21) -> xr.Dataset:
    """Identify the ``free`` inputs (names of :data:`PARAMETERS`) on the two ``alpha_f`` claims, then run the
    18 Table 3-5 cases at the estimate and score the two validation claims.

    ``bounds``: ``{name: (lower, upper)}`` overriding :data:`PARAMETERS` (stated before fitting); ``fixed``:
    values of the inputs not free (default factor 1, ``S* = 1.5``); ``rpm``: the sweep's speeds (default
    the configured 200-1000 RPM, 321 points).

    Returns the :meth:`rotorabs.identify.IdentificationResult.to_dataset` variables plus: over ``claim``
    (the four ids) ``thesis_value`` and ``predicted_value`` (text, as printed), ``role``, ``status``;
    over ``case`` (18) ``min_decay_rate``, ``instability_removed``; scalars ``lag_frequency_nonrotating``
    (Hz, the identified value) and its standard error, the exact two-claim solution
    (``exact_lag_frequency_nonrotating``, ``exact_e_s_star``, ``exact_s_beta_star``) and
    ``baseline_min_decay_rate``. Attributes: ``fitted_claims``, ``validation_claims``, ``split``, ``verdict``.
    """
    claims = load_thesis_claims(thesis_claims)
    printed = claims.set_index("id")["thesis_value"]
    free = tuple(free)
    params = [Parameter(n, *(bounds or {}).get(n, (PARAMETERS[n].lower, PARAMETERS[n].upper)))
              for n in free]
    spec = split(free)
    targets = Targets.from_printed(FITTED_IDS, [printed[c] for c in FITTED_IDS])
    model = alpha_f_model(rotor, TARGET_RPM, tuning_rpm, free, fixed)
    result = identify(model, targets, params, n_starts=n_starts, profile_points=profile_points)
    full = {"lag_frequency_factor": 1.0, "s_beta_star": DEFAULT_S_BETA_STAR, **(fixed or {}),
            **dict(zip(free, result.estimate))}
    se = dict(zip(free, result.standard_error))
    table = validation_sweep(full["lag_frequency_factor"], full["s_beta_star"], rotor, rpm, tuning_rpm, label_rpm)
    removed = int(table["instability_removed"].sum())
    kept = _case_text(table)
    numeric = score_validation(
        Identification(fitted={"x": FITTED_IDS}, validation={"x": ("S3.cases_stabilized",)}),
        printed.to_dict(), {**dict(zip(FITTED_IDS, result.prediction)), "S3.cases_stabilized": removed},
        tolerance={**{c: default_tolerance(printed[c]) for c in FITTED_IDS}, "S3.cases_stabilized": 0.0},
    ).set_index("id")
    predicted_text = {**{c: f"{p:.4g}" for c, p in zip(FITTED_IDS, result.prediction)},
                      "S3.cases_stabilized": str(removed), "S3.unstabilized_case": kept}
    status = {c: numeric.loc[c, "status"] for c in (*FITTED_IDS, "S3.cases_stabilized")}
    status["S3.unstabilized_case"] = REPRODUCED_ON_VALIDATION if kept == printed["S3.unstabilized_case"] else DIFFERS
    ids = list(FITTED_IDS + VALIDATION_IDS)
    C = ("claim",)
    exact = exact_solution(rotor, TARGET_RPM, [float(printed[c]) for c in FITTED_IDS], tuning_rpm)
    base_hz = s3.parameter_values(rotor)["lag_frequency_nonrotating"]
    K = ("case",)
    case_labels = [f"a={r.a:g} zeta_a={r.zeta_a:g} alpha_m={r.alpha_m:g}" for r in table.itertuples()]
    extra = {
        "thesis_value": variable(np.array([str(printed[c]) for c in ids]), C, "1", "thesis value as printed"),
        "predicted_value": variable(np.array([predicted_text[c] for c in ids]), C, "1",
                                    "model value at the identified inputs (alpha_f; count; cases not stabilised)"),
        "role": variable(np.array(["fitted"] * 2 + ["validation"] * 2), C, "1", "fitted or validation claim"),
        "status": variable(np.array([status[c] for c in ids]), C, "1",
                           "fitted, reproduced on validation, or differs"),
        "case_min_decay_rate": variable(table["min_decay_rate_per_s"].to_numpy(float), K, "s-1",
                                        "least-stable decay rate over the sweep at the identified inputs"),
        "case_instability_removed": variable(table["instability_removed"].to_numpy(np.int8), K, "1",
                                             "1 if the case removes the baseline instability"),
        "baseline_min_decay_rate": variable(float(table["baseline_min_decay_rate_per_s"].iloc[0]), (), "s-1",
                                            "least-stable baseline decay rate at the identified inputs"),
        "cases_stabilized": variable(removed, (), "1", "Table 3-5 cases that remove the baseline instability"),
        "lag_frequency_nonrotating": variable(base_hz * full["lag_frequency_factor"], (), "Hz",
                                              "non-rotating lag frequency at the estimate"),
        "lag_frequency_nonrotating_standard_error": variable(
            base_hz * se.get("lag_frequency_factor", 0.0), (), "Hz",
            "standard error of the non-rotating lag frequency (0: held fixed)"),
        "s_beta_star_used": variable(full["s_beta_star"], (), "1", "S* = S_beta (R - e) / I_beta at the estimate"),
        "exact_lag_frequency_nonrotating": variable(exact["lag_frequency_hz"], (), "Hz",
                                                    "non-rotating lag frequency solving both alpha_f claims exactly"),
        "exact_e_s_star": variable(exact["e_s_star"], (), "1",
                                   "e S* solving both alpha_f claims exactly (physical blades: >= e)"),
        "exact_s_beta_star": variable(exact["s_beta_star"], (), "1", "S* solving both alpha_f claims exactly"),
    }
    ds = result.to_dataset().assign(extra)
    ds = ds.assign_coords(claim=variable(np.array(ids), C, "1", "thesis claim id"),
                          case=variable(np.array(case_labels), K, "1", "Table 3-5 absorber case"))
    ds.attrs.update(fitted_claims=" ".join(FITTED_IDS), validation_claims=" ".join(VALIDATION_IDS),
                    split=spec.split, free_parameters=" ".join(free),
                    rotor=str(rotor) if isinstance(rotor, str) else "")
    return ds


def stabilization_scan(lag_frequency_factors, s_beta_star=DEFAULT_S_BETA_STAR, rotor="afdd", rpm=None,
                       tuning_rpm=750.0, label_rpm=500.0, thesis_claims=None) -> xr.Dataset:
    """The Table 3-5 outcome against the non-rotating lag frequency (not a fit: the validation claims'
    dependence on the input, to show how far the identified value is from reproducing them).

    Over ``lag_frequency_factor`` (factors on the rotor file's value): ``lag_frequency_nonrotating`` (Hz),
    ``cases_stabilized``, ``unstabilized_cases`` (text), ``reproduces_validation`` (1 if both S3 sweep claims
    hold), ``baseline_min_decay_rate`` (1/s), ``baseline_rpm_at_min`` (RPM) and ``alpha_f`` at 540 and
    830 RPM (``target_rpm``). ``thesis_claims`` (optional) supplies the printed count and case.
    """
    printed = {"S3.cases_stabilized": "17", "S3.unstabilized_case": "0.3 0.5 0.01"}
    if thesis_claims is not None:
        table = load_thesis_claims(thesis_claims).set_index("id")["thesis_value"]
        printed = {c: table[c] for c in printed}
    factors = np.asarray(lag_frequency_factors, dtype=float)
    rows = [validation_sweep(f, s_beta_star, rotor, rpm, tuning_rpm, label_rpm) for f in factors]
    count = np.array([int(t["instability_removed"].sum()) for t in rows])
    kept = np.array([_case_text(t) for t in rows])
    ok = (count == int(printed["S3.cases_stabilized"])) & (kept == printed["S3.unstabilized_case"])
    af = alpha_f_model(rotor, TARGET_RPM, tuning_rpm, ("lag_frequency_factor",),
                       {"s_beta_star": s_beta_star})(factors[:, None])
    F = ("lag_frequency_factor",)
    base_hz = s3.parameter_values(rotor)["lag_frequency_nonrotating"]
    return xr.Dataset(
        {"lag_frequency_nonrotating": variable(base_hz * factors, F, "Hz", "non-rotating lag frequency"),
         "cases_stabilized": variable(count, F, "1", "Table 3-5 cases that remove the baseline instability"),
         "unstabilized_cases": variable(kept, F, "1", "cases not stabilised (a zeta_a alpha_m)"),
         "reproduces_validation": variable(ok.astype(np.int8), F, "1",
                                           "1 if S3.cases_stabilized and S3.unstabilized_case both hold"),
         "baseline_min_decay_rate": variable([float(t["baseline_min_decay_rate_per_s"].iloc[0]) for t in rows], F,
                                             "s-1", "least-stable baseline decay rate"),
         "baseline_rpm_at_min": variable([float(t["baseline_rpm_at_min"].iloc[0]) for t in rows], F, "min-1",
                                         "rotor speed of the least-stable baseline point"),
         "alpha_f": variable(af, F + ("target_rpm",), "1", "absorber frequency ratio, Eq. 3.84")},
        coords={"lag_frequency_factor": variable(factors, F, "1", "factor on the rotor file's lag frequency"),
                "target_rpm": variable(np.array(TARGET_RPM), ("target_rpm",), "min-1", "rotor speed"),
                "s_beta_star": variable(float(s_beta_star), (), "1", "S* = S_beta (R - e) / I_beta")},
    )


def validation_frame(identification: xr.Dataset) -> pd.DataFrame:
    """One row per S3 claim of :func:`study`: role, thesis and predicted value (as printed), status, and
    the inputs at the estimate (Hz, ``S*``) with the verdict, so the table stands alone."""
    ds = identification
    return pd.DataFrame({
        "claim": ds["claim"].values, "role": ds["role"].values, "thesis": ds["thesis_value"].values,
        "predicted": ds["predicted_value"].values, "status": ds["status"].values,
        "lag_frequency_nonrotating_hz": round(float(ds["lag_frequency_nonrotating"]), 4),
        "lag_frequency_standard_error_hz": round(float(ds["lag_frequency_nonrotating_standard_error"]), 4),
        "s_beta_star": round(float(ds["s_beta_star_used"]), 4),
        "verdict": ds.attrs["verdict"],
    })


def overlay(identification: xr.Dataset) -> dict:
    """The reconciled inputs as config data: ``{"rotor_parameters": {...}, "s3": {...}}`` (see the docs)."""
    ds = identification
    return {"rotor_parameters": {"lag_frequency_nonrotating": round(float(ds["lag_frequency_nonrotating"]), 3)},
            "s3": {"s_beta_star": round(float(ds["s_beta_star_used"]), 4)}}


__all__ = ["FITTED", "LAG_FREQUENCY_FACTOR", "S_BETA_STAR", "alpha_f_model", "exact_solution", "overlay",
           "split", "stabilization_scan", "study", "validation_frame", "validation_sweep"]
