"""Identification of the BO-105-type structural root offset ``r0`` behind the Table 5-3 elastic column.

The BO-105-type blade of thesis Table C-2 is uniform and the thesis does not say where its
elastic beam is cantilevered. The rotor file (``rotorabs/rotors/bo105.yaml``, key
``structural_root``) assumes ``r0 = 0``; :func:`rotorabs.studies.s5_modes.root_offset_sensitivity`
shows that ``r0`` moves the Table 5-3 elastic column most. Here ``r0`` (r/R) is identified with
:mod:`rotorabs.identify` on one set of claims and tested on claims it was not fitted to.

Stated before fitting:

* bounds 0-0.1 R (:data:`ROOT_OFFSET`): from the rotation axis to a hub radius of 10 % R, the range
  of the ``root_offset_sensitivity`` study (config ``s5.root_offset_sensitivity.root_offsets``);
* splits (:data:`SPLITS`):

  - ``"rigid"`` (default): the 27 rigid-blade values of Table 5-3 (``S2.table5-3.rigid.*``) identify
    ``r0`` through the elastic blade's first lag frequency ``nu_L1(r0)`` (the rigid model, S2, at
    ``nu_zeta = nu_L1(r0)``: the thesis sets the rigid blade's lag frequency to that of the elastic
    blade it compares with); all 27 elastic values (``S5.table5-3.elastic.*``) validate it. No
    elastic number shapes ``r0``, so the whole elastic column tests the elastic model.
  - ``"alternate"``: elastic rows 1, 3, ..., 27 (printed order) identify ``r0`` directly through the
    elastic model; elastic rows 2, 4, ..., 26 and the 27 rigid values validate it.
  - ``"rigid_odd"``: the split of the reconciled scenario's ``nu_zeta``
    (:mod:`rotorabs.studies.identify_s2`): rigid rows 1, 3, ..., 27 identify ``r0`` through
    ``nu_L1(r0)``, the 27 elastic values validate it; the even rigid rows, which validate that
    ``nu_zeta``, are neither.
  - ``"elastic_odd"`` (the reconciled scenario's, :data:`SCENARIO_SPLIT`): elastic rows 1, 3, ..., 27
    identify ``r0`` through the elastic model, elastic rows 2, 4, ..., 26 validate it. No rigid row is
    used, so the split is disjoint from that of ``nu_zeta``, and the rigid blade keeps its own lag
    frequency (the thesis does not say that the two blades share one).
  - ``"elastic_even"``: the other way round, the cross-validation of ``"elastic_odd"``: the odd rows, which
    the scenario's ``r0`` was fitted to, are tested on a fit to the even rows alone.

* uncertainty (``sigma``, :data:`rotorabs.identify.SIGMA_MODELS`): ``"rounding"``, the printed precision
  (one decimal, percent of critical: ``0.05 / sqrt(3)`` points, :func:`rotorabs.identify.rounding_sigma`),
  or ``"tolerance"``, each value's claims tolerance (:func:`rotorabs.identify.tolerance_sigma`); the
  covariance is inflated by the Birge ratio when the residuals are larger. The rounding fits came
  first (chi2/dof 44-1670: the largest values dominate); the scenario uses the tolerance weights.

Not moved by ``r0``: Table 5-6 (HART I, its own tabulated blade, rotor file ``hart1``), so it is no
validation claim here. The S5 response percentages (Section 5.8.1) depend on ``r0`` through the
BO-105-type rotor; :func:`response_validation` recomputes them at the identified value (a trim and
the 27-case sweep, twice: about 8 s, so it is a separate function).

Damping ratios are fractions of critical in the dataset (units ``1``); the claims are scored in
percent as printed with the claims table's tolerance (:func:`rotorabs.identify.score_validation`).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import xarray as xr

from rotorabs import rotors
from rotorabs.claims import load_thesis_claims
from rotorabs.datasets import variable
from rotorabs.identify import Identification, Parameter, Targets, identify, score_validation
from rotorabs.studies import s2, s5_modes

ROOT_OFFSET = Parameter("root_offset", 0.0, 0.1, units="1")
"""The unstated input, cantilever root station of the BO-105-type blade / R, with its bounds."""

RIGID, ELASTIC = "S2.table5-3.rigid.", "S5.table5-3.elastic."

SPLITS = {
    "rigid": ("the 27 rigid values of Table 5-3 (S2.table5-3.rigid.*) identify r0 through the elastic "
              "blade's first lag frequency nu_L1(r0) in the rigid model; the 27 elastic values "
              "(S5.table5-3.elastic.*) validate it"),
    "alternate": ("elastic rows 1, 3, ..., 27 of Table 5-3 identify r0 through the elastic model; elastic "
                  "rows 2, 4, ..., 26 and the 27 rigid values validate it"),
    "rigid_odd": ("rigid rows 1, 3, ..., 27 of Table 5-3 (the reconciled nu_zeta's identification rows) identify "
                  "r0 through nu_L1(r0) in the rigid model; the 27 elastic values validate it"),
    "elastic_odd": ("elastic rows 1, 3, ..., 27 of Table 5-3 identify r0 through the elastic model; elastic rows "
                    "2, 4, ..., 26 validate it (no rigid row is used)"),
    "elastic_even": ("elastic rows 2, 4, ..., 26 of Table 5-3 identify r0 through the elastic model; elastic rows "
                     "1, 3, ..., 27 validate it (the cross-validation of elastic_odd)"),
}

SCENARIO_SPLIT = "elastic_odd"
"""The split of the reconciled scenario's ``r0`` (config ``s5.root_identification``)."""

RESPONSE_CLAIMS = ("S5.stiffness_ratio.min", "S5.stiffness_ratio.max", "S5.absorber_amp.min", "S5.absorber_amp.max",
                   "S5.flap_p2p.max_increase",
                   "S5.root_drag_shear.increase.a=0.7.zeta_a=0.3.alpha_m=0.05", "S5.hub_4p.outboard_decrease")
"""S5 response claims (BO-105-type sweep, value claims) that move with ``r0``: :func:`response_validation`."""


def cases(thesis_claims) -> pd.DataFrame:
    """Both Table 5-3 columns as one frame, rigid then elastic, printed order: columns ``id, column``
    (``rigid``/``elastic``), ``a, zeta_a, alpha_m, printed`` (the value as printed, percent)."""
    claims = load_thesis_claims(thesis_claims)
    out = []
    for column, prefix in (("rigid", RIGID), ("elastic", ELASTIC)):
        rows = claims[claims["id"].str.startswith(prefix)]
        p = rows["id"].str.extract(r"a=([\d.]+)\.zeta_a=([\d.]+)\.alpha_m=([\d.]+)$").astype(float)
        out.append(pd.DataFrame({"id": rows["id"].to_numpy(), "column": column, "a": p[0].to_numpy(),
                                 "zeta_a": p[1].to_numpy(), "alpha_m": p[2].to_numpy(),
                                 "printed": rows["thesis_value"].astype(str).to_numpy()}))
    return pd.concat(out, ignore_index=True)


def split(table: pd.DataFrame, name: str = "rigid") -> Identification:
    """The identification / validation split ``name`` (:data:`SPLITS`) of the :func:`cases` frame."""
    rigid = table.loc[table["column"] == "rigid", "id"].tolist()
    elastic = table.loc[table["column"] == "elastic", "id"].tolist()
    if name == "rigid":
        fitted, validation = rigid, elastic
    elif name == "alternate":
        fitted, validation = elastic[0::2], elastic[1::2] + rigid
    elif name == "rigid_odd":
        fitted, validation = rigid[0::2], elastic
    elif name == "elastic_odd":
        fitted, validation = elastic[0::2], elastic[1::2]
    elif name == "elastic_even":
        fitted, validation = elastic[1::2], elastic[0::2]
    else:
        raise ValueError(f"split must be one of {sorted(SPLITS)}, got {name!r}")
    return Identification(fitted={ROOT_OFFSET.name: tuple(fitted)}, validation={ROOT_OFFSET.name: tuple(validation)},
                          split=SPLITS[name])


def lag_frequency(root_offsets, rotor="bo105", n_elements=6, collective_deg=None) -> np.ndarray:
    """Baseline first rotating lag frequency (/rev) of the blade cantilevered at each of ``root_offsets``
    (r/R), one batched eigen-analysis (:func:`s5_modes.root_offset_sensitivity` on a one-case grid)."""
    ds = s5_modes.root_offset_sensitivity(np.atleast_1d(root_offsets), a=(0.5,), zeta_a=(0.3,), alpha_m=(0.03,),
                                          rotor=rotor, n_elements=n_elements, collective_deg=collective_deg)
    return ds["lag_frequency_baseline"].values


def model(table: pd.DataFrame, rotor="bo105", n_elements=6, static_offset=s5_modes.STATIC_OFFSET,
          collective_deg=None):
    """Batch model: ``r0`` vectors ``(k, 1)`` -> lag damping ratios (fractions) of the rows of ``table``
    (:func:`cases` rows), ``(k, n)``: rigid rows by the two-dof rigid blade at ``nu_zeta = nu_L1(r0)``,
    elastic rows by the elastic blade cantilevered at ``r0`` with the absorber tuned to ``nu_L1(r0)``.
    All ``k`` root offsets in one eigen-analysis per column."""
    rigid = (table["column"] == "rigid").to_numpy()
    # the elastic rows' grid; rigid rows only need nu_L1(r0): a one-case grid then
    grid = [np.unique(table[k].to_numpy()[~rigid]) if (~rigid).any() else np.array([v])
            for k, v in (("a", 0.5), ("zeta_a", 0.3), ("alpha_m", 0.03))]
    index = tuple(np.searchsorted(g, table[k].to_numpy()[~rigid]) for g, k in zip(grid, ("a", "zeta_a", "alpha_m")))

    def predict(theta):
        r0 = np.asarray(theta, dtype=float)[:, 0]
        ds = s5_modes.root_offset_sensitivity(r0, *grid, rotor=rotor, n_elements=n_elements,
                                              static_offset=static_offset, collective_deg=collective_deg)
        out = np.empty((r0.size, len(table)))
        out[:, ~rigid] = ds["lag_damping_ratio"].values[(slice(None),) + index]
        if rigid.any():
            nu = ds["lag_frequency_baseline"].values
            out[:, rigid] = s2.case_damping(table[rigid], nu) / 100.0  # percent -> fraction
        return out

    return predict


def study(thesis_claims, split_name: str = "rigid", bounds=(ROOT_OFFSET.lower, ROOT_OFFSET.upper),
          n_starts: int = 4, profile_points: int = 21, rotor="bo105", n_elements: int = 6,
          static_offset: float = s5_modes.STATIC_OFFSET, collective_deg=None, sigma: str = "rounding") -> xr.Dataset:
    """Identify ``r0`` (r/R, within ``bounds``, stated before fitting) on the ``split_name`` identification
    claims (:data:`SPLITS`) with the ``sigma`` model of the printed values (module docstring), then score
    the split's Table 5-3 claims (all 54; 41 for ``"rigid_odd"``, 27 for ``"elastic_odd"`` and ``"elastic_even"``).

    Returns the :meth:`rotorabs.identify.IdentificationResult.to_dataset` variables (targets: the
    identification claims, lag damping ratios) plus, over ``claim`` (the scored ids, rigid then elastic):
    ``thesis_lag_damping_ratio``, ``predicted_lag_damping_ratio`` and its ``prediction_standard_error``,
    ``predicted_at_rotor_file`` (at the rotor file's ``structural_root``, today's model), ``difference``,
    ``tolerance``, ``column``, ``role`` and ``status``; scalars ``lag_frequency_at_estimate`` (/rev) and
    ``rotor_file_root_offset``; counts ``n_validation``, ``n_reproduced_on_validation`` and
    ``n_reproduced_at_rotor_file`` (validation claims within tolerance today).
    """
    claims = load_thesis_claims(thesis_claims)
    table = cases(claims)
    spec = split(table, split_name)
    table = table[table["id"].isin(spec.fitted_ids | spec.validation_ids)].reset_index(drop=True)  # scored claims
    printed = dict(zip(table["id"], table["printed"]))
    fitted = table[table["id"].isin(spec.fitted_ids)]
    targets = Targets.from_printed(fitted["id"], fitted["printed"], scale=0.01, sigma=sigma)
    parameter = Parameter(ROOT_OFFSET.name, *bounds, units=ROOT_OFFSET.units)
    kw = dict(rotor=rotor, n_elements=n_elements, static_offset=static_offset, collective_deg=collective_deg)
    result = identify(model(fitted, **kw), targets, [parameter], n_starts=n_starts, profile_points=profile_points)
    full = model(table, **kw)
    predicted, se = result.predict(full)
    r_file = float(rotors.load(rotor).value("structural_root"))
    today = full(np.array([[r_file]]))[0]
    scores = score_validation(spec, printed, dict(zip(table["id"], 100.0 * predicted))).set_index("id").loc[table["id"]]
    before = score_validation(spec, printed, dict(zip(table["id"], 100.0 * today))).set_index("id").loc[table["id"]]
    validation = (scores["role"] == "validation").to_numpy()
    nu_estimate = float(lag_frequency(result.estimate[:1], rotor, n_elements, collective_deg)[0])
    C = ("claim",)
    claim_vars = {
        "thesis_lag_damping_ratio": variable(scores["thesis_value"] / 100.0, C, "1",
                                             "lag damping ratio, thesis Table 5-3"),
        "predicted_lag_damping_ratio": variable(predicted, C, "1", "lag damping ratio at the identified root offset"),
        "prediction_standard_error": variable(se, C, "1", "standard error of the predicted damping ratio"),
        "predicted_at_rotor_file": variable(today, C, "1",
                                            "lag damping ratio at the rotor file's structural_root (today's model)"),
        "difference": variable(scores["difference"] / 100.0, C, "1", "predicted minus thesis lag damping ratio"),
        "tolerance": variable(scores["tolerance"] / 100.0, C, "1",
                              "claims tolerance (5 % of the value or half its last printed digit)"),
        "column": variable(table["column"].to_numpy(str), C, "1", "Table 5-3 column: rigid (S2) or elastic (S5)"),
        "role": variable(scores["role"].to_numpy(str), C, "1", "fitted (identification) or validation claim"),
        "status": variable(scores["status"].to_numpy(str), C, "1", "fitted, reproduced on validation, or differs"),
        "lag_frequency_at_estimate": variable(nu_estimate, (), "1",
                                              "baseline first lag frequency at the estimate (/rev)"),
        "rotor_file_root_offset": variable(r_file, (), "1", "structural_root of the rotor file / R (today's model)"),
        "n_validation": variable(int(validation.sum()), (), "1", "number of validation claims"),
        "n_reproduced_on_validation": variable(int((scores["status"] == "reproduced on validation").sum()), (), "1",
                                               "validation claims within tolerance at the estimate"),
        "n_reproduced_at_rotor_file": variable(int((before["status"] == "reproduced on validation").sum()), (), "1",
                                               "validation claims within tolerance at the rotor file's root offset"),
    }
    ds = result.to_dataset().assign(claim_vars)
    ds = ds.assign_coords(claim=variable(table["id"].to_numpy(str), C, "1", "thesis claim id"))
    ds.attrs.update(split=spec.split, split_name=split_name, sigma_model=sigma, rotor=str(rotors.load(rotor).name))
    return ds


def validation_frame(identification: xr.Dataset) -> pd.DataFrame:
    """The :func:`study` dataset as a table: one row per Table 5-3 claim, its column and role, thesis and
    predicted damping (percent, as printed), the prediction at the rotor file's root offset, the difference
    and tolerance (points) and the status; the identified ``r0`` (/R), its standard error and ``nu_L1``
    (/rev) in every row, so the table stands alone."""
    ds = identification
    return pd.DataFrame({
        "claim": ds["claim"].values,
        "column": ds["column"].values,
        "role": ds["role"].values,
        "thesis_percent": np.round(100 * ds["thesis_lag_damping_ratio"].values, 2),
        "predicted_percent": np.round(100 * ds["predicted_lag_damping_ratio"].values, 3),
        "predicted_percent_rotor_file": np.round(100 * ds["predicted_at_rotor_file"].values, 3),
        "difference_points": np.round(100 * ds["difference"].values, 3),
        "tolerance_points": np.round(100 * ds["tolerance"].values, 3),
        "status": ds["status"].values,
        "root_offset_identified": round(float(ds["estimate"].sel(parameter=ROOT_OFFSET.name)), 5),
        "root_offset_standard_error": round(float(ds["standard_error"].sel(parameter=ROOT_OFFSET.name)), 5),
        "lag_frequency_identified": round(float(ds["lag_frequency_at_estimate"]), 5),
    })


def _variant_source(root_offset: float, split_name: str) -> str:
    return (f"identified: rotorabs.studies.identify_s5_root (split '{split_name}'), r0 = {root_offset:.5g} R; "
            "the rotor file's value is the stated run's assumption")


def rotor_variant(root_offset: float, rotor="bo105", split_name: str = SCENARIO_SPLIT) -> rotors.Rotor:
    """``rotor`` (a package rotor name or a rotor file) with ``structural_root`` set to ``root_offset`` (r/R),
    its source naming this identification (split ``split_name``): :func:`rotor_variant_mapping`, loaded."""
    return rotors.load(rotor_variant_mapping(root_offset, rotor, split_name))


def rotor_variant_mapping(root_offset: float, rotor="bo105", split_name: str = SCENARIO_SPLIT) -> dict:
    """The rotor file mapping of :func:`rotor_variant`: ``rotor``'s file (a package name or a path) read as
    written, with ``structural_root``'s value and source replaced and the description saying so."""
    from rotorabs.config import read_yaml

    file = rotors.path(rotor) if rotor in rotors.NAMES else Path(rotor)
    data = read_yaml(file, "rotor file")
    data["description"] = f"{data['description']}; structural root identified (r0 = {root_offset:.5g} R)"
    data["parameters"]["structural_root"] = {**data["parameters"]["structural_root"], "value": float(root_offset),
                                             "source": _variant_source(root_offset, split_name)}
    return data


def write_rotor_variant(root_offset: float, path, rotor="bo105", split_name: str = SCENARIO_SPLIT) -> Path:
    """Write :func:`rotor_variant_mapping` to ``path`` (a scenario's rotor file, e.g.
    ``config/scenarios/reconciled_bo105.yaml``, which config ``rotors.bo105`` of the scenario overlay names).

        python -c "from rotorabs.studies.identify_s5_root import write_rotor_variant as w; \
                   w(0.03812, 'config/scenarios/reconciled_bo105.yaml')"
    """
    import yaml

    from rotorabs.datasets import write_text

    header = ("# A scenario's variant of a rotor file, written by\n"
              "# rotorabs.studies.identify_s5_root.write_rotor_variant (do not edit by hand; tests/test_scenarios.py\n"
              "# checks it against the package rotor file): the same data with the identified structural root.\n")
    text = header + yaml.safe_dump(rotor_variant_mapping(root_offset, rotor, split_name), sort_keys=False, width=110)
    write_text(text, path)
    return Path(path)


def response_validation(root_offset: float, thesis_claims, rotor="bo105", claim_ids=RESPONSE_CLAIMS,
                        flat_plate=None, **sweep) -> pd.DataFrame:
    """The S5 response claims ``claim_ids`` recomputed at ``root_offset`` (r/R) and at the rotor file's
    ``structural_root``: the baseline trim and the 27-case sweep of :mod:`rotorabs.studies.s5_response`
    (``sweep``: keyword arguments of :func:`~rotorabs.studies.s5_response.bo105_absorber_sweep`) for each.
    ``flat_plate`` (``f_e / A``, optional, e.g. :func:`rotorabs.studies.identify_s5_trim.bo105_study`'s
    estimate) is used for the identified case's trim; the rotor-file case keeps today's default.
    Columns ``claim, thesis, printed, tolerance, computed_rotor_file, computed_identified,
    status_rotor_file, status_identified`` (``reproduced``/``differs``, the claims tolerance)."""
    from rotorabs.claims import default_tolerance
    from rotorabs.studies import s5_response

    claims = load_thesis_claims(thesis_claims).set_index("id")
    out = {}
    from rotorabs.models.blade.trim import FLAT_PLATE_AREA

    cases_ = (("rotor_file", rotors.load(rotor), FLAT_PLATE_AREA),
              ("identified", rotor_variant(root_offset, rotor), FLAT_PLATE_AREA if flat_plate is None else flat_plate))
    for label, rot, fe in cases_:
        t = s5_response.bo105_baseline_trim(flat_plate=fe, rotor=rot)
        # the unrounded values behind s5_response.percentages_frame (which rounds to 2 decimals)
        quantities = s5_response.thesis_percentages(s5_response.bo105_absorber_sweep(trim=t, rotor=rot, **sweep))
        out[label] = pd.Series({q["claim"]: q["computed"] for q in quantities if q["claim"]})
    rows = []
    for cid in claim_ids:
        printed = str(claims.loc[cid, "thesis_value"])
        tol = default_tolerance(printed)
        row = dict(claim=cid, thesis=float(printed), tolerance=tol)
        for label, values in out.items():
            row[f"computed_{label}"] = float(values.loc[cid])
            row[f"status_{label}"] = "reproduced" if abs(float(values.loc[cid]) - float(printed)) <= tol + 1e-12 \
                else "differs"
        rows.append(row)
    return pd.DataFrame(rows)
