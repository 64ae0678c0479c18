"""Worked example of :mod:`rotorabs.identify`: the lag frequency ``nu_zeta`` behind the Table 5-3 rigid column.

Table 5-3 compares the rigid blade with radial absorber (S2 model, ``alpha_f = 1``, ``zeta_L = 0``)
against the elastic BO-105-type blade, whose first lag frequency (the rigid model's ``nu_zeta``,
/rev) the thesis does not print. :func:`rotorabs.studies.s2.identify_nu_zeta` fits it to all 27
printed values; here it is identified on half of them and tested on the other half.

Stated before fitting:

* split (:data:`SPLIT`): alternate printed rows. Rows 1, 3, ..., 27 of Table 5-3 (14 cases) identify
  ``nu_zeta``; rows 2, 4, ..., 26 (13 cases) validate it. The table runs ``alpha_m`` fastest, then
  ``a``, then ``zeta_a``, so each subset holds every level of ``a``, ``zeta_a`` and ``alpha_m``;
* bounds 0.6-0.85 /rev (:data:`NU_ZETA`): a soft-inplane hingeless rotor, the range of
  :func:`rotorabs.studies.s2.identify_nu_zeta`;
* uncertainty (``sigma``, :data:`rotorabs.identify.SIGMA_MODELS`): ``"tolerance"`` (default), each
  value's claims tolerance, 5 % of it or 0.05 points (:func:`rotorabs.identify.tolerance_sigma`);
  ``"rounding"``, the printed precision alone, ``0.05 / sqrt(3) = 0.029`` points for every value
  (:func:`rotorabs.identify.rounding_sigma`). The rounding fit was the first one run (chi2/dof 55: the
  model misses by far more than the printing, and one strongly coupled case carries 62 % of the
  chi2); the tolerance weights were chosen after it, before any validation claim was looked at again,
  because they score every residual in the band the claims are judged by. ``docs/identification.md``
  keeps both results.

Validation claims are scored, in percent as printed, with the claims table's default tolerance
(5 % of the value or half a unit of the last printed digit). The dataset keeps damping ratios as
fractions of critical (units ``1``), as every study dataset does.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import xarray as xr

from rotorabs.claims import load_thesis_claims
from rotorabs.datasets import variable
from rotorabs.identify import Identification, Parameter, Targets, identify, score_validation
from rotorabs.studies import s2

NU_ZETA = Parameter("nu_zeta", 0.6, 0.85, units="1")
"""The unstated input, rotating lag frequency in /rev, with its bounds."""

FOLDS = {
    "odd": ("alternate printed rows of Table 5-3: rows 1, 3, ..., 27 identify, rows 2, 4, ..., 26 validate "
            "(each subset spans every level of a, zeta_a and alpha_m)"),
    "even": ("alternate printed rows of Table 5-3, the other way round (cross-validation of the odd fold): rows "
             "2, 4, ..., 26 identify, rows 1, 3, ..., 27 validate"),
}
"""The two halves of the alternate-row split: ``"odd"`` is the reconciled scenario's; ``"even"`` tests the odd
rows, which the scenario's ``nu_zeta`` was fitted to, on a fit that has not seen them."""
SPLIT = FOLDS["odd"]


def split(cases: pd.DataFrame, fold: str = "odd") -> Identification:
    """The identification / validation split ``fold`` (:data:`FOLDS`) of the Table 5-3 cases
    (:func:`s2.table_5_3_cases`, printed order)."""
    if fold not in FOLDS:
        raise ValueError(f"fold must be one of {sorted(FOLDS)}, got {fold!r}")
    ids = cases["id"].tolist()
    odd, even = tuple(ids[0::2]), tuple(ids[1::2])
    fitted, validation = (odd, even) if fold == "odd" else (even, odd)
    return Identification(fitted={NU_ZETA.name: fitted}, validation={NU_ZETA.name: validation}, split=FOLDS[fold])


def damping_model(cases: pd.DataFrame):
    """Batch model: ``nu_zeta`` vectors ``(k, 1)`` -> rigid-blade lag damping ratios (fractions) of ``cases``,
    ``(k, n)``."""
    return lambda theta: s2.case_damping(cases, np.asarray(theta)[:, 0]) / 100.0  # percent -> fraction


def study(thesis_claims, bounds=(NU_ZETA.lower, NU_ZETA.upper), n_starts: int = 8,
          profile_points: int = 51, sigma: str = "tolerance", fold: str = "odd") -> xr.Dataset:
    """Identify ``nu_zeta`` (within ``bounds``, /rev, stated before fitting) on the identification rows of
    ``fold`` (:data:`FOLDS`), with the ``sigma`` model of the printed values (module docstring), then score
    every Table 5-3 rigid case.

    Returns the :meth:`rotorabs.identify.IdentificationResult.to_dataset` variables (targets: the
    identification claims, lag damping ratios) plus, over ``claim`` (all 27 ids): ``thesis_lag_damping_ratio``,
    ``predicted_lag_damping_ratio`` and its ``prediction_standard_error``, ``difference``, ``tolerance``
    (all fractions of critical), ``role`` (``fitted``/``validation``) and ``status``. ``thesis_claims``:
    the claims CSV path or frame.
    """
    claims = load_thesis_claims(thesis_claims)
    cases = s2.table_5_3_cases(claims)
    spec = split(cases, fold)
    printed = claims.set_index("id")["thesis_value"]
    fitted = cases[cases["id"].isin(spec.fitted_ids)]
    targets = Targets.from_printed(fitted["id"], printed[fitted["id"]], scale=0.01, sigma=sigma)
    parameter = Parameter(NU_ZETA.name, *bounds, units=NU_ZETA.units)
    result = identify(damping_model(fitted), targets, [parameter], n_starts=n_starts, profile_points=profile_points)
    predicted, se = result.predict(damping_model(cases))
    scores = score_validation(spec, printed.to_dict(), dict(zip(cases["id"], 100.0 * predicted)))
    scores = scores.set_index("id").loc[cases["id"]]
    C = ("claim",)
    claim_vars = {
        "thesis_lag_damping_ratio": variable(scores["thesis_value"] / 100.0, C, "1",
                                             "rigid-blade lag damping ratio, thesis Table 5-3"),
        "predicted_lag_damping_ratio": variable(predicted, C, "1",
                                                "rigid-blade lag damping ratio at the identified nu_zeta"),
        "prediction_standard_error": variable(se, C, "1", "standard error of the predicted damping ratio"),
        "difference": variable(scores["difference"] / 100.0, C, "1", "predicted minus thesis lag damping ratio"),
        "tolerance": variable(scores["tolerance"] / 100.0, C, "1",
                              "claims tolerance (5 % of the value or half its last printed digit)"),
        "role": variable(scores["role"].to_numpy(str), C, "1", "fitted (identification) or validation claim"),
        "status": variable(scores["status"].to_numpy(str), C, "1", "fitted, reproduced on validation, or differs"),
    }
    ds = result.to_dataset().assign(claim_vars)
    ds = ds.assign_coords(claim=variable(cases["id"].to_numpy(str), C, "1", "thesis claim id"))
    ds.attrs.update(split=spec.split, fold=fold, sigma_model=sigma)
    return ds


def validation_frame(identification: xr.Dataset) -> pd.DataFrame:
    """The :func:`study` dataset as a table: one row per Table 5-3 rigid case, its role (``fitted`` or
    ``validation``), thesis and predicted lag damping (percent of critical, as printed), the difference
    and tolerance (points) and the status; the identified ``nu_zeta`` (/rev) and its standard error in
    every row, so the table stands alone."""
    ds = identification
    nu = float(ds["estimate"].sel(parameter="nu_zeta"))
    se = float(ds["standard_error"].sel(parameter="nu_zeta"))
    return pd.DataFrame({
        "claim": ds["claim"].values,
        "role": ds["role"].values,
        "thesis_percent": np.round(100 * ds["thesis_lag_damping_ratio"].values, 2),
        "predicted_percent": np.round(100 * ds["predicted_lag_damping_ratio"].values, 3),
        "difference_points": np.round(100 * ds["difference"].values, 3),
        "tolerance_points": np.round(100 * ds["tolerance"].values, 3),
        "status": ds["status"].values,
        "nu_zeta_identified": round(nu, 5),
        "nu_zeta_standard_error": round(se, 5),
    })
