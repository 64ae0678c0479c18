"""Issue #13, study S4: what explains the constant ratio ~0.93 of the chordwise damping maxima.

Section 4.2 prints the largest chordwise lag-mode damping over ``alpha_f`` at ``zeta_a = 0.3``,
``alpha_m = 0.05`` as 1.1, 3.3 and 7.5 % for ``a = 0.3, 0.5, 0.7`` (claims ``S4.chordwise_max.a=*``);
the model (:func:`rotorabs.studies.s4.comparison`, ``e = c_a = 0``, ``nu_zeta = 0.7``) gives 1.19,
3.52 and 8.01 %, the same ratio ~0.93 at every station.

Candidates (:data:`CANDIDATES`), each a single continuous input with bounds stated before fitting:

* ``e``, the lag hinge offset / R (config ``s4.e``, 0 today), bounds 0-0.1;
* ``c_a``, the chordwise offset of the damper from the feathering axis / R (``s4.c_a``), 0-0.04;
* ``alpha_m_scale``, the mass ratio on another basis (effective ``alpha_m = scale x 0.05``), 0.5-1.5;
* ``zeta_a_scale``, the damping normalisation (``zeta_a`` referred to another frequency: effective
  ``zeta_a = scale x 0.3``), 0.8-1.5 (below ~0.8 the "lag" label jumps branch at the veering, which is
  a labelling artefact, not a candidate).

Split (stated before fitting): ``a = 0.5`` identifies, ``a = 0.3`` and ``a = 0.7`` validate. Uncertainty:
the printed precision (one decimal, percent). Definitions that are no continuous input are
computed alongside (:func:`definitions`): ``nu_zeta`` (no effect with ``e = c_a = 0``), damping
``-Re/Im`` instead of ``-Re/|s|``, and a coarse ``alpha_f`` grid (step 0.1) for "max over alpha_f".
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import xarray as xr

from rotorabs.claims import load_thesis_claims
from rotorabs.datasets import variable
from rotorabs.identify import (
    Identification,
    Parameter,
    Targets,
    chi2_survival,
    identify,
    rounding_sigma,
    score_validation,
)
from rotorabs.studies import s4

CANDIDATES = {
    "e": Parameter("e", 0.0, 0.1, units="1"),
    "c_a": Parameter("c_a", 0.0, 0.04, units="1"),
    "alpha_m_scale": Parameter("alpha_m_scale", 0.5, 1.5, units="1"),
    "zeta_a_scale": Parameter("zeta_a_scale", 0.8, 1.5, units="1"),
}
"""The single inputs tried, with their bounds (all nondimensional)."""
CONFIG_KEY = {"e": "s4.e", "c_a": "s4.c_a", "alpha_m_scale": "s4.grid.alpha_m (x scale)",
              "zeta_a_scale": "s4.grid.zeta_a (x scale)"}
STATIONS = (0.3, 0.5, 0.7)
CLAIM_IDS = tuple(f"S4.chordwise_max.a={a:g}" for a in STATIONS)
FIT_STATION = 0.5
SPLIT = "a = 0.5 identifies; a = 0.3 and a = 0.7 validate (stated before fitting)"
CASE = {"zeta_a": 0.3, "alpha_m": 0.05, "nu_zeta": 0.7, "e": 0.0, "c_a": 0.0}


def _peak(values, x):
    """Maximum of samples ``values`` (last axis) over the uniform grid ``x``, refined by the parabola through
    the largest sample and its neighbours (smooth in the model inputs, unlike the raw grid maximum)."""
    i = np.clip(np.argmax(values, axis=-1), 1, values.shape[-1] - 2)
    take = np.take_along_axis
    y0, y1, y2 = (take(values, (i + k)[..., None], -1)[..., 0] for k in (-1, 0, 1))
    denom = y0 - 2 * y1 + y2
    with np.errstate(invalid="ignore", divide="ignore"):
        shift = np.where(denom < 0, 0.5 * (y0 - y2) / denom, 0.0)
        peak = np.where(denom < 0, y1 - 0.25 * (y0 - y2) * shift, y1)
    h = x[1] - x[0]
    return peak, x[i] + shift * h


def chordwise_maxima(a=STATIONS, n_alpha_f=1001, **inputs):
    """Largest chordwise lag-mode damping ratio (fraction) over ``alpha_f`` in [0.5, 1.5] at stations ``a``,
    and the ``alpha_f`` of each maximum. ``inputs``: ``e``, ``c_a``, ``nu_zeta``, ``zeta_a``, ``alpha_m`` or
    the scales ``alpha_m_scale``, ``zeta_a_scale`` (others at :data:`CASE`)."""
    v = {**CASE, **{k: inputs[k] for k in CASE if k in inputs}}
    alpha_m = v["alpha_m"] * inputs.get("alpha_m_scale", 1.0)
    zeta_a = v["zeta_a"] * inputs.get("zeta_a_scale", 1.0)
    af = np.linspace(0.5, 1.5, n_alpha_f)
    ds = s4.comparison(list(a), zeta_a, alpha_m, af, nu_zeta=v["nu_zeta"], e=v["e"], c_a=v["c_a"])
    lag = ds["damping_ratio"].sel(mode="lag", absorber="chordwise").transpose("a", "alpha_f").values
    return _peak(lag, af)


def maxima_model(candidate: str, a=STATIONS, n_alpha_f=1001):
    """Batch model ``theta (k, 1) -> chordwise maxima (k, len(a))`` (fractions) of one candidate input."""
    def model(theta):
        return np.array([chordwise_maxima(a, n_alpha_f, **{candidate: float(t[0])})[0]
                         for t in np.atleast_2d(theta)])
    return model


def split(candidate: str) -> Identification:
    fit = f"S4.chordwise_max.a={FIT_STATION:g}"
    return Identification(fitted={candidate: (fit,)}, validation={candidate: tuple(c for c in CLAIM_IDS if c != fit)},
                          split=SPLIT)


def definitions(n_alpha_f=1001) -> pd.DataFrame:
    """Chordwise maxima (percent) under definitions that are no continuous input: the baseline, ``nu_zeta``
    0.6 and 0.8, damping ``-Re(s)/Im(s)``, and the max over a coarse ``alpha_f`` grid (step 0.1).
    Columns: ``definition`` and one per station."""
    af = np.linspace(0.5, 1.5, n_alpha_f)
    rows = {}
    for name, nu in (("baseline (e = c_a = 0, nu_zeta = 0.7)", 0.7), ("nu_zeta = 0.6", 0.6), ("nu_zeta = 0.8", 0.8)):
        rows[name] = chordwise_maxima(STATIONS, n_alpha_f, nu_zeta=nu)[0]
    ds = s4.comparison(list(STATIONS), CASE["zeta_a"], CASE["alpha_m"], af, nu_zeta=CASE["nu_zeta"])
    sel = {"mode": "lag", "absorber": "chordwise"}
    re, im = (ds[f"eigenvalue_{p}"].sel(**sel).transpose("a", "alpha_f").values for p in ("real", "imag"))
    rows["damping -Re/Im"] = _peak(-re / np.abs(im), af)[0]
    lag = ds["damping_ratio"].sel(**sel).transpose("a", "alpha_f").values
    coarse = np.isclose((af - 0.5) * 10, np.round((af - 0.5) * 10))
    rows["max over alpha_f = 0.5, 0.6, ..., 1.5"] = lag[:, coarse].max(axis=1)
    return pd.DataFrame([{"definition": k, **{f"a={a:g}": round(100 * float(x), 4) for a, x in zip(STATIONS, v)}}
                         for k, v in rows.items()])


def study(thesis_claims, candidates=tuple(CANDIDATES), bounds=None, n_alpha_f: int = 1001, n_starts: int = 4,
          profile_points: int = 11) -> xr.Dataset:
    """Fit each candidate input on ``a = 0.5`` and predict ``a = 0.3, 0.7``.

    ``bounds``: ``{candidate: (lower, upper)}`` overriding :data:`CANDIDATES`. Returns a Dataset over
    ``candidate`` and ``claim`` (the three ids): ``estimate``, ``standard_error``, ``lower_bound``,
    ``upper_bound``, ``at_bound``, ``identifiable`` (per candidate); ``thesis_lag_damping_ratio`` (claim),
    ``predicted_lag_damping_ratio``, ``prediction_standard_error``, ``alpha_f_at_max``, ``difference``,
    ``tolerance`` (candidate, claim; fractions), ``status`` and ``role``; the baseline maxima
    ``baseline_lag_damping_ratio`` and ``ratio_thesis_to_baseline`` (claim); and, over ``definition`` x
    ``claim``, ``definition_lag_damping_ratio`` (:func:`definitions`). ``verdict`` text per candidate;
    attributes ``fitted_claims``, ``validation_claims``, ``split``, ``explained_by`` (candidates whose
    validation claims are all reproduced).
    """
    claims = load_thesis_claims(thesis_claims)
    printed = claims.set_index("id")["thesis_value"]
    fit_id = f"S4.chordwise_max.a={FIT_STATION:g}"
    targets = Targets.from_printed([fit_id], [printed[fit_id]], scale=0.01)
    out = {k: [] for k in ("estimate", "se", "lo", "hi", "at_bound", "identifiable", "verdict", "pred", "pred_se",
                           "af", "diff", "tol", "status")}
    for name in candidates:
        p = CANDIDATES[name]
        lo, hi = (bounds or {}).get(name, (p.lower, p.upper))
        result = identify(maxima_model(name, (FIT_STATION,), n_alpha_f), targets, [Parameter(name, lo, hi)],
                          n_starts=n_starts, profile_points=profile_points)
        pred, pred_se = result.predict(maxima_model(name, STATIONS, n_alpha_f))
        af_at = chordwise_maxima(STATIONS, n_alpha_f, **{name: float(result.estimate[0])})[1]
        scores = score_validation(split(name), printed.to_dict(), dict(zip(CLAIM_IDS, 100 * pred)))
        scores = scores.set_index("id").loc[list(CLAIM_IDS)]
        for k, v in (("estimate", result.estimate[0]), ("se", result.standard_error[0]), ("lo", lo), ("hi", hi),
                     ("at_bound", int(result.at_bound[0])), ("identifiable", int(result.identifiable)),
                     ("verdict", result.verdict), ("pred", pred), ("pred_se", pred_se), ("af", af_at),
                     ("diff", scores["difference"].to_numpy() / 100), ("tol", scores["tolerance"].to_numpy() / 100),
                     ("status", scores["status"].to_numpy(str))):
            out[k].append(v)
    base, base_af = chordwise_maxima(STATIONS, n_alpha_f)
    thesis = np.array([float(printed[c]) for c in CLAIM_IDS]) / 100
    defs = definitions(n_alpha_f)
    P, PC, C = ("candidate",), ("candidate", "claim"), ("claim",)
    ds = xr.Dataset(
        {
            "estimate": variable(out["estimate"], P, "1", "candidate input fitted on a = 0.5"),
            "standard_error": variable(out["se"], P, "1", "standard error of the fitted input"),
            "lower_bound": variable(out["lo"], P, "1", "lower bound stated before fitting"),
            "upper_bound": variable(out["hi"], P, "1", "upper bound stated before fitting"),
            "at_bound": variable(np.array(out["at_bound"], np.int8), P, "1", "1 where the estimate sits on a bound"),
            "identifiable": variable(np.array(out["identifiable"], np.int8), P, "1",
                                     "1 if identifiable by the rotorabs.identify verdict rules"),
            "verdict": variable(np.array(out["verdict"]), P, "1", "identifiability verdict"),
            "config_key": variable(np.array([CONFIG_KEY[c] for c in candidates]), P, "1",
                                   "config key the input replaces"),
            "thesis_lag_damping_ratio": variable(thesis, C, "1", "largest chordwise lag damping, thesis Section 4.2"),
            "baseline_lag_damping_ratio": variable(base, C, "1",
                                                   "largest chordwise lag damping, e = c_a = 0 (today's model)"),
            "baseline_alpha_f_at_max": variable(base_af, C, "1", "alpha_f of the baseline maximum"),
            "ratio_thesis_to_baseline": variable(thesis / base, C, "1", "thesis / baseline chordwise maximum"),
            "predicted_lag_damping_ratio": variable(np.array(out["pred"]), PC, "1",
                                                    "largest chordwise lag damping at the fitted input"),
            "prediction_standard_error": variable(np.array(out["pred_se"]), PC, "1",
                                                  "standard error of the prediction"),
            "alpha_f_at_max": variable(np.array(out["af"]), PC, "1", "alpha_f of the maximum at the fitted input"),
            "difference": variable(np.array(out["diff"]), PC, "1", "predicted minus thesis"),
            "tolerance": variable(np.array(out["tol"]), PC, "1",
                                  "claims tolerance (5 % of the value or half its last printed digit)"),
            "status": variable(np.array(out["status"]), PC, "1", "fitted, reproduced on validation, or differs"),
            "role": variable(np.array(["validation" if c != fit_id else "fitted" for c in CLAIM_IDS]), C, "1",
                             "fitted or validation claim"),
            "definition_lag_damping_ratio": variable(defs[[f"a={a:g}" for a in STATIONS]].to_numpy() / 100,
                                                     ("definition", "claim"), "1",
                                                     "largest chordwise lag damping under another definition"),
        },
        coords={"candidate": variable(np.array(candidates), P, "1", "candidate input"),
                "claim": variable(np.array(CLAIM_IDS), C, "1", "thesis claim id"),
                "station": variable(np.array(STATIONS), C, "1", "absorber station a / R of the claim"),
                "definition": variable(defs["definition"].to_numpy(str), ("definition",), "1",
                                       "definition of the maximum")},
    )
    explained = [c for c, st in zip(candidates, out["status"]) if all(s != "differs" for s in st)]
    sigma = np.array([rounding_sigma(printed[c]) for c in CLAIM_IDS]) / 100
    half_digit = np.sqrt(3.0) * sigma
    validation = np.array([c != fit_id for c in CLAIM_IDS])
    diff = np.array(out["diff"])
    chi2 = np.sum((diff[:, validation] / sigma[validation]) ** 2, axis=1)
    ds["within_printed_precision"] = variable((np.abs(diff) <= half_digit + 1e-12).astype(np.int8), PC, "1",
                                              "1 if the prediction rounds to the printed value (+-half a digit)")
    ds["validation_chi2"] = variable(chi2, P, "1",
                                     "sum over the validation claims of (difference / rounding sigma)^2")
    ds["validation_p_value"] = variable(chi2_survival(chi2, int(validation.sum())), P, "1",
                                        "chi-square p-value of validation_chi2 (dof: validation claims)")
    consistent = [c for c, pv in zip(candidates, ds["validation_p_value"].values) if c in explained and pv >= 0.05]
    ds.attrs.update(fitted_claims=fit_id, validation_claims=" ".join(c for c in CLAIM_IDS if c != fit_id),
                    split=SPLIT, explained_by=" ".join(explained) or "none",
                    consistent_with_printed_precision=" ".join(consistent) or "none")
    return ds


def validation_frame(identification: xr.Dataset) -> pd.DataFrame:
    """One row per (candidate, claim): the fitted input and its standard error, thesis and predicted
    maximum (percent, as printed), difference and tolerance (points), status and verdict."""
    ds = identification
    rows = []
    for c in ds["candidate"].values:
        d = ds.sel(candidate=c)
        for k, cid in enumerate(ds["claim"].values):
            rows.append({"candidate": str(c), "estimate": round(float(d["estimate"]), 6),
                         "standard_error": round(float(d["standard_error"]), 6), "claim": str(cid),
                         "role": str(ds["role"].values[k]),
                         "thesis_percent": round(100 * float(ds["thesis_lag_damping_ratio"][k]), 3),
                         "predicted_percent": round(100 * float(d["predicted_lag_damping_ratio"][k]), 3),
                         "difference_points": round(100 * float(d["difference"][k]), 3),
                         "tolerance_points": round(100 * float(d["tolerance"][k]), 3),
                         "status": str(d["status"].values[k]),
                         "within_printed_precision": bool(d["within_printed_precision"].values[k]),
                         "validation_p_value": round(float(d["validation_p_value"]), 4),
                         "verdict": str(d["verdict"].values)})
    return pd.DataFrame(rows)
