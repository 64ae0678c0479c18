"""Identification of the unstated propulsive-trim inputs behind thesis Tables 5-2 (BO-105-type) and 5-4 (HART I).

The thesis gives neither the fuselage drag nor its tail-rotor model. Today's trims
(:func:`rotorabs.studies.s5_response.bo105_baseline_trim`, ``hart1_baseline_trim``) assume
``f_e / A = 0.011`` (Prouty) and an untwisted, uniform-inflow tail rotor whose thrust has no
advance-ratio term (:func:`rotorabs.models.blade.trim.tail_rotor_thrust`).

**BO-105-type, Table 5-2** (:func:`bo105_study`). Stated before fitting:

* free inputs: the flat-plate area ``f_e / A`` (:data:`FLAT_PLATE`, 0.005-0.025: clean to draggy
  light helicopters, around Prouty's 0.009 for the OH-6A and 0.013 for the UH-1B), and a tail-rotor
  thrust factor ``kappa_tr`` (:data:`TAIL_FACTOR`, 0.8-1.3) multiplying the tail rotor's lift-curve
  slope (rotor file ``tail_lift_curve_slope``), a one-number stand-in for the unstated tail-rotor
  model: tip loss (about 0.9), the omitted ``mu_tr^2 / 2`` term of the blade-element thrust (about 1.18
  at ``mu_tr = 0.35``), compressibility (up to about 1.2);
* split (:data:`BO105_SPLIT`): ``alpha_s`` identifies ``f_e / A`` (the X balance ``alpha_s ~ (C_D +
  C_HX) / C_W``), ``theta_tr`` identifies ``kappa_tr`` (the only Table 5-2 entry it moves: the tail-rotor
  thrust is fixed by the yaw balance); ``theta_75, theta_1c, theta_1s, phi_s`` validate ``f_e / A``.
  ``kappa_tr`` has no validation claim in Table 5-2;
* uncertainty: the printed precision, ``0.05 / sqrt(3)`` deg.

Cost: the trim (about 0.6-0.9 s) is computed on ``n_grid`` values of ``f_e / A`` across its bounds,
each warm-started from its neighbour, and interpolated (cubic spline) for the fit; ``kappa_tr`` needs
no trim (the tail-rotor collective for the trimmed thrust is solved directly). The estimate is then
checked by a full trim (``surrogate_error``), and the validation uses that trim.

**HART I, Table 5-4** (:func:`hart1_study`): the notional vehicle's weight and ``f_e / A``. Trims of the
20-element HART I blade cost several seconds, so instead of a fit the study evaluates the trim on a
grid across the physical bounds (:data:`HART1_WEIGHT`, :data:`FLAT_PLATE`) and reports, per Table
5-4 entry, the range reached: an entry outside it (by more than its tolerance) is a computed
counter-example, no physical value of the two inputs reproduces it.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pandas as pd
import xarray as xr

from rotorabs.claims import default_tolerance, load_thesis_claims
from rotorabs.datasets import variable
from rotorabs.identify import Identification, Parameter, Targets, identify, score_validation
from rotorabs.models.blade import trim
from rotorabs.studies import s5_response

FLAT_PLATE = Parameter("flat_plate", 0.005, 0.025, units="1")
"""Fuselage equivalent flat-plate area over disk area ``f_e / A``, with its bounds."""

TAIL_FACTOR = Parameter("tail_rotor_thrust_factor", 0.8, 1.3, units="1")
"""Factor on the tail rotor's lift-curve slope (rotor file ``tail_lift_curve_slope``), with its bounds."""

HART1_WEIGHT = Parameter("weight_n", 2000.0, 4500.0, units="N")
"""Notional HART I gross weight, N: ``C_W / sigma`` about 0.035-0.08 around the 3300 N test thrust."""

QUANTITIES = ("theta_75", "theta_1c", "theta_1s", "alpha_s", "phi_s", "theta_tr")
"""Table 5-2 entries, deg, in :data:`rotorabs.models.blade.trim.UNKNOWNS` order."""

BO105_FITTED = {FLAT_PLATE.name: ("S5.table5-2.alpha_s",), TAIL_FACTOR.name: ("S5.table5-2.theta_tr",)}
BO105_VALIDATION = {FLAT_PLATE.name: ("S5.table5-2.theta_75", "S5.table5-2.theta_1c", "S5.table5-2.theta_1s",
                                      "S5.table5-2.phi_s"), TAIL_FACTOR.name: ()}
BO105_SPLIT = ("Table 5-2: alpha_s identifies f_e/A, theta_tr the tail-rotor thrust factor; theta_75, theta_1c, "
               "theta_1s, phi_s validate f_e/A (the factor moves theta_tr only: no validation claim)")


def bo105_split() -> Identification:
    """The Table 5-2 identification / validation split (:data:`BO105_SPLIT`)."""
    return Identification(fitted=BO105_FITTED, validation=BO105_VALIDATION, split=BO105_SPLIT)


def _collective_for_thrust(thrust, mu_inf, vehicle):
    """Tail-rotor collective (rad) giving ``thrust`` (main-rotor units) with ``vehicle``'s tail rotor."""
    from scipy.optimize import brentq  # here, as CubicSpline below: the S5 tables import this module, not fit

    return brentq(lambda th: trim.tail_rotor_thrust(th, mu_inf, vehicle) - thrust, -0.5, 1.0, xtol=1e-14)


def _trim_curve(setup, vehicle, mu, flat_plates, n_harmonics):
    """Trims at each ``flat_plates`` value, warm-started in turn: ``(n, 6)`` deg and the tail-rotor thrusts."""
    values, thrust, initial = [], [], None
    for fe in flat_plates:
        v = replace(vehicle, flat_plate=float(fe))
        t = trim.trim(setup.baseline, v, mu, initial=initial, n_harmonics=n_harmonics)
        initial = t.values
        values.append(np.degrees(t.values))
        thrust.append(trim.tail_rotor_thrust(t.values[5], mu, v))
    return np.array(values), np.array(thrust)


def bo105_models(curve, mu, vehicle):
    """The two batch models of a :func:`_trim_curve` (``curve = (flat_plates, values, thrust)``, cubic
    splines in ``f_e/A``): ``f_e/A`` rows ``(k, 1)`` -> ``alpha_s`` deg ``(k, 1)``; and, for a given
    ``f_e/A``, a function making ``kappa_tr`` rows ``(k, 1)`` -> ``theta_tr`` deg ``(k, 1)`` (the
    tail-rotor collective giving the trimmed tail-rotor thrust, no re-trim)."""
    from scipy.interpolate import CubicSpline

    fe, values, thrust = curve
    alpha = CubicSpline(fe, values[:, QUANTITIES.index("alpha_s")])
    ttr = CubicSpline(fe, thrust)

    def alpha_s(theta):
        return alpha(np.asarray(theta, dtype=float)[:, :1])

    def theta_tr(flat_plate):
        need = float(ttr(flat_plate))

        def predict(theta):
            return np.array([[np.degrees(_collective_for_thrust(
                need, mu, replace(vehicle, tr_slope=k * vehicle.tr_slope)))] for k in np.asarray(theta)[:, 0]])
        return predict

    return alpha_s, theta_tr


def bo105_study(thesis_claims, mu=0.35, n_elements=6, n_modes=8, n_harmonics=5, n_grid=6, n_starts=4,
                profile_points=21, rotor="bo105", root_offset=None, root_identification=None) -> xr.Dataset:
    """Identify ``f_e / A`` on ``alpha_s``, then the tail-rotor thrust factor on ``theta_tr`` at that
    ``f_e / A`` (:data:`BO105_SPLIT`; two one-parameter fits, so that a factor stopped by its bounds
    cannot pull ``f_e / A`` through the tail-rotor thrust), and score all six entries with a full trim at
    the estimates.

    ``root_offset`` (r/R, optional): trim the rotor with that structural root
    (:func:`rotorabs.studies.identify_s5_root.rotor_variant`); ``root_identification`` (optional): the
    dataset of :func:`rotorabs.studies.identify_s5_root.study`, whose estimate is then that root (the
    drag is identified on the blade the reconciled scenario flies). Returns the
    :meth:`~rotorabs.identify.IdentificationResult.to_dataset` variables of the ``f_e / A`` fit
    (target ``alpha_s``, deg), the factor's fit as ``tail_factor_estimate``, ``tail_factor_standard_error``,
    ``tail_factor_at_bound``, ``tail_factor_profile`` (``delta chi2`` on ``tail_factor_profile_point``) and
    the attribute ``tail_factor_verdict``, plus over ``claim`` (the six Table 5-2 ids): ``thesis``,
    ``predicted`` (full trim at the estimates), ``predicted_at_default`` (today's ``f_e/A = 0.011``,
    factor 1), ``difference``, ``tolerance``, ``role``, ``status``, ``surrogate_error`` (full trim minus
    the interpolated curve); ``theta_tr_reachable`` over ``bound`` (the tail-rotor collective at the
    factor's upper and lower bound, estimated ``f_e / A``): the computed counter-example when the
    thesis' ``theta_tr`` lies outside it.
    """
    from scipy.interpolate import CubicSpline

    claims = load_thesis_claims(thesis_claims).set_index("id")
    if root_identification is not None:
        if root_offset is not None:
            raise ValueError("give root_offset or root_identification, not both")
        root_offset = float(root_identification["estimate"].sel(parameter="root_offset"))
    if root_offset is not None:
        from rotorabs.studies.identify_s5_root import rotor_variant
        rotor = rotor_variant(root_offset, rotor)
    setup = s5_response.RotorSetup(rotor, n_elements, n_modes)
    vehicle = s5_response.bo105_vehicle(setup, trim.FLAT_PLATE_AREA)
    grid = np.linspace(FLAT_PLATE.lower, FLAT_PLATE.upper, n_grid)
    values, thrust = _trim_curve(setup, vehicle, mu, grid, n_harmonics)
    spec = bo105_split()
    ids = [f"S5.table5-2.{q}" for q in QUANTITIES]
    printed = {cid: str(claims.loc[cid, "thesis_value"]) for cid in ids}
    alpha_model, tail_model = bo105_models((grid, values, thrust), mu, vehicle)
    (alpha_id,), (tr_id,) = BO105_FITTED[FLAT_PLATE.name], BO105_FITTED[TAIL_FACTOR.name]
    result = identify(alpha_model, Targets.from_printed([alpha_id], [printed[alpha_id]], units="degree"),
                      [FLAT_PLATE], n_starts=n_starts, profile_points=profile_points)
    fe = float(result.estimate[0])
    tail = identify(tail_model(fe), Targets.from_printed([tr_id], [printed[tr_id]], units="degree"),
                    [TAIL_FACTOR], n_starts=n_starts, profile_points=profile_points)
    kappa = float(tail.estimate[0])
    best = replace(vehicle, flat_plate=fe, tr_slope=kappa * vehicle.tr_slope)
    i0 = int(np.argmin(np.abs(grid - fe)))
    t = trim.trim(setup.baseline, best, mu, initial=np.radians(values[i0]), n_harmonics=n_harmonics)
    full = np.degrees(t.values)
    spline = np.array([CubicSpline(grid, values[:, j])(fe) for j in range(6)])
    spline[5] = tail_model(fe)(tail.estimate[None])[0, 0]
    default = s5_response.bo105_baseline_trim(mu, n_elements, n_modes, n_harmonics, rotor=rotor)
    today = dict(zip(default["quantity"].values, default["computed"].values))
    thr = trim.tail_rotor_thrust(t.values[5], mu, best)
    reach = [np.degrees(_collective_for_thrust(thr, mu, replace(vehicle, tr_slope=k * vehicle.tr_slope)))
             for k in (TAIL_FACTOR.upper, TAIL_FACTOR.lower)]
    scores = score_validation(spec, printed, dict(zip(ids, full))).set_index("id").loc[ids]
    C = ("claim",)
    claim_vars = {
        "thesis": variable(scores["thesis_value"], C, "degree", "trim angle, thesis Table 5-2"),
        "predicted": variable(full, C, "degree", "trim angle, full trim at the identified inputs"),
        "predicted_at_default": variable([today[q] for q in QUANTITIES], C, "degree",
                                         "trim angle at f_e/A = 0.011 and tail-rotor factor 1 (today's model)"),
        "surrogate_error": variable(full - spline, C, "degree",
                                    "full trim minus the interpolated trim curve at the estimate"),
        "difference": variable(scores["difference"], C, "degree", "predicted minus thesis"),
        "tolerance": variable(scores["tolerance"], C, "degree", "claims tolerance"),
        "role": variable(scores["role"].to_numpy(str), C, "1", "fitted (identification) or validation claim"),
        "status": variable(scores["status"].to_numpy(str), C, "1", "fitted, reproduced on validation, or differs"),
        "theta_tr_reachable": variable(reach, ("bound",), "degree",
                                       "tail-rotor collective at the factor's upper / lower bound, estimated f_e/A"),
        "tail_factor_estimate": variable(kappa, (), "1", "tail-rotor thrust factor, best fit to theta_tr"),
        "tail_factor_standard_error": variable(float(tail.standard_error[0]), (), "1",
                                               "standard error of the tail-rotor thrust factor"),
        "tail_factor_at_bound": variable(np.int8(tail.at_bound[0]), (), "1", "1 if the factor sits on a bound"),
        "tail_factor_profile": variable(tail.profile_delta_chi2[0], ("tail_factor_profile_point",), "1",
                                        "profile delta chi2 of the tail-rotor thrust factor"),
        "tail_factor_profile_value": variable(tail.profile_values[0], ("tail_factor_profile_point",), "1",
                                              "tail-rotor thrust factor of the profile"),
        "trim_grid_flat_plate": variable(grid, ("grid",), "1", "f_e/A of the trim curve"),
        "trim_grid_angles": variable(values, ("grid", "quantity"), "degree", "trim angles along the curve"),
        "max_trim_residual": variable(float(np.abs(t.residual).max()), (), "1", "largest residual of the full trim"),
    }
    ds = result.to_dataset().assign(claim_vars)
    ds = ds.assign_coords(claim=variable(np.array(ids), C, "1", "thesis claim id"),
                          bound=variable(np.array(["factor_upper", "factor_lower"]), ("bound",), "1",
                                         "tail-rotor factor bound"),
                          quantity=variable(np.array(QUANTITIES), ("quantity",), "1", "trim unknown"))
    ds.attrs.update(split=spec.split, mu_inf=mu, tail_factor_verdict=tail.verdict,
                    root_offset=np.nan if root_offset is None else float(root_offset))
    return ds


def bo105_validation_frame(identification: xr.Dataset) -> pd.DataFrame:
    """The :func:`bo105_study` dataset as a table, one row per Table 5-2 entry (deg), with the identified
    inputs and their standard errors in every row."""
    ds = identification
    est = {FLAT_PLATE.name: float(ds["estimate"].sel(parameter=FLAT_PLATE.name)),
           TAIL_FACTOR.name: float(ds["tail_factor_estimate"])}
    se = {FLAT_PLATE.name: float(ds["standard_error"].sel(parameter=FLAT_PLATE.name)),
          TAIL_FACTOR.name: float(ds["tail_factor_standard_error"])}
    frame = pd.DataFrame({
        "claim": ds["claim"].values, "role": ds["role"].values,
        "thesis_deg": ds["thesis"].values, "predicted_deg": np.round(ds["predicted"].values, 3),
        "predicted_deg_default": np.round(ds["predicted_at_default"].values, 3),
        "difference_deg": np.round(ds["difference"].values, 3), "tolerance_deg": ds["tolerance"].values,
        "status": ds["status"].values})
    for p in est:
        frame[f"{p}_identified"] = round(est[p], 5)
        frame[f"{p}_standard_error"] = round(se[p], 5)
    return frame


# ---------------------------------------------------------------- HART I: reachable ranges

HART1_IDS = tuple(f"S5.table5-4.{q}" for q in ("theta_75", "theta_1c", "theta_1s", "alpha_s", "phi_s", "T_tr"))


def hart1_study(thesis_claims, weights_n=(HART1_WEIGHT.lower, 3300.0, HART1_WEIGHT.upper),
                flat_plates=(FLAT_PLATE.lower, FLAT_PLATE.upper), mu=0.35, n_elements=20, n_modes=8,
                n_harmonics=5, rotor="hart1", reference_rotor="bo105") -> xr.Dataset:
    """HART I trim over a ``weights_n`` (N) x ``flat_plates`` (``f_e/A``) grid within the physical bounds,
    and the range of each Table 5-4 entry reached.

    Trims run in a serpentine order, each warm-started from the previous. Returns ``trim_value`` on
    ``(claim, weight_n, flat_plate)`` (deg, ``T_tr`` in lbf: the dataset keeps one unit per variable, so
    the angles are ``trim_angle`` and the thrust ``tail_rotor_thrust``), the thesis values, the
    ``reachable_min``/``reachable_max`` over the grid, ``tolerance`` and ``verdict`` per claim:
    ``reachable`` (thesis within the range widened by the tolerance) or ``not reachable``. The grid gives
    an inner estimate of the range (extremes at its points); the collective, the shaft tilt and the
    tail-rotor thrust grow monotonically with ``f_e/A``, so its bounds carry their extremes in ``f_e/A``.
    """
    claims = load_thesis_claims(thesis_claims).set_index("id")
    setup = s5_response.RotorSetup(rotor, n_elements, n_modes, reference=reference_rotor)
    weights, fes = np.asarray(weights_n, float), np.asarray(flat_plates, float)
    out = np.full((6, weights.size, fes.size), np.nan)
    initial = None
    for i, w in enumerate(weights):
        order = range(fes.size) if i % 2 == 0 else range(fes.size - 1, -1, -1)
        for j in order:
            v = s5_response.hart1_vehicle(setup, float(fes[j]), float(w), reference_rotor)
            t = trim.trim(setup.baseline, v, mu, initial=initial, n_harmonics=n_harmonics)
            initial = t.values
            out[:5, i, j] = np.degrees(t.values[:5])
            out[5, i, j] = t.values[5] * setup.disk  # lbf
    printed = [str(claims.loc[c, "thesis_value"]) for c in HART1_IDS]
    thesis = np.array([float(p) for p in printed])
    tol = np.array([default_tolerance(p) for p in printed])
    lo, hi = out.reshape(6, -1).min(1), out.reshape(6, -1).max(1)
    ok = (thesis >= lo - tol) & (thesis <= hi + tol)
    A, T = ("angle",), ("weight_n", "flat_plate")
    ds = xr.Dataset(
        {"trim_angle": variable(out[:5], A + T, "degree", "HART I trim angle"),
         "tail_rotor_thrust": variable(out[5], T, "lbf", "HART I tail-rotor thrust T_tr"),
         "thesis": variable(thesis, ("claim",), "1", "thesis Table 5-4 value (deg; T_tr lbf, see claim_unit)"),
         "claim_unit": variable(np.array(["degree"] * 5 + ["lbf"]), ("claim",), "1", "unit of the claim"),
         "reachable_min": variable(lo, ("claim",), "1", "smallest value over the grid (unit: claim_unit)"),
         "reachable_max": variable(hi, ("claim",), "1", "largest value over the grid (unit: claim_unit)"),
         "tolerance": variable(tol, ("claim",), "1", "claims tolerance (unit: claim_unit)"),
         "verdict": variable(np.where(ok, "reachable", "not reachable"), ("claim",), "1",
                             "thesis value within the reached range widened by the tolerance")},
        coords={"claim": variable(np.array(HART1_IDS), ("claim",), "1", "thesis claim id"),
                "angle": variable(np.array(QUANTITIES[:5]), A, "1", "trim angle"),
                "weight_n": variable(weights, ("weight_n",), "N", "notional HART I gross weight"),
                "flat_plate": variable(fes, ("flat_plate",), "1", "fuselage flat-plate area / disk area")})
    ds.attrs.update(mu_inf=mu, bounds=f"weight {HART1_WEIGHT.lower:g}-{HART1_WEIGHT.upper:g} N, f_e/A "
                    f"{FLAT_PLATE.lower:g}-{FLAT_PLATE.upper:g}")
    return ds


def hart1_frame(ds: xr.Dataset) -> pd.DataFrame:
    """The :func:`hart1_study` ranges as a table, one row per Table 5-4 entry."""
    return pd.DataFrame({"claim": ds["claim"].values, "unit": ds["claim_unit"].values,
                         "thesis": ds["thesis"].values, "reachable_min": np.round(ds["reachable_min"].values, 3),
                         "reachable_max": np.round(ds["reachable_max"].values, 3),
                         "tolerance": ds["tolerance"].values, "verdict": ds["verdict"].values})
