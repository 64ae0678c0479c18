"""Input scenarios (rotorabs.scenarios): the reconciled scenario file against a fresh identification,
refusals of bad scenario files, and the scorecard columns on constructed claims tables."""

from decimal import Decimal
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import xarray as xr
import yaml
from repository import rotors_read_by_study

from rotorabs import config as config_files
from rotorabs import report, scenarios
from rotorabs.studies import identify_s2, identify_s4, identify_s5_root, identify_s5_trim

REPO = Path(__file__).resolve().parents[1]
RECONCILED = "config/scenarios/reconciled.yaml"


def default_config():
    return config_files.validate(config_files.load(REPO / "config/config.yaml"), REPO)


def test_reconciled_scenario_loads_and_sets_each_identified_value():
    scenario = scenarios.load("reconciled", RECONCILED, default_config(), REPO)
    assert scenario.config["scenarios"] == {}  # a scenario has no scenarios of its own
    for entry in scenario.identified:
        assert scenarios.value_at(scenario.config, entry["key"], REPO) == entry["value"]
    assert not scenario.fitted_ids & scenario.validation_ids


def identification_settings(config, study, section, cross_key):
    """A configuration's identification section as its job passes it (without the cross-validation's split)."""
    return {k: v for k, v in config[study][section].items() if k != cross_key}


def identification_now(key, config):
    """(estimate, standard error, fitted ids, validation ids) of the identification job behind ``key``."""
    claims = REPO / "data/thesis_claims.csv"
    root_settings = identification_settings(config, "s5", "root_identification", "cross_validation_split")
    if key == "s2.table_5_3.nu_zeta":
        ds = identify_s2.study(claims, **identification_settings(config, "s2", "nu_zeta_identification",
                                                                 "cross_validation_fold"))
        roles = dict(zip(ds["claim"].values.astype(str), ds["role"].values.astype(str)))
        estimate, error = float(ds["estimate"][0]), float(ds["standard_error"][0])
    elif key == "rotors.bo105.structural_root":
        ds = identify_s5_root.study(claims, **root_settings)
        roles = dict(zip(ds["claim"].values.astype(str), ds["role"].values.astype(str)))
        estimate, error = float(ds["estimate"][0]), float(ds["standard_error"][0])
    elif key == "s5.response.bo105_trim.flat_plate":
        response = config["s5"]["response"]
        trim = {k: response["bo105_trim"][k] for k in ("mu", "n_elements", "n_modes", "n_harmonics")}
        root = identify_s5_root.study(claims, **root_settings)
        ds = identify_s5_trim.bo105_study(claims, **trim, **response["trim_identification"], root_identification=root)
        estimate, error = float(ds["estimate"][0]), float(ds["standard_error"][0])
        name = identify_s5_trim.FLAT_PLATE.name  # the split of f_e/A alone (the tail-rotor factor is not carried)
        return (estimate, error, set(identify_s5_trim.BO105_FITTED[name]),
                set(identify_s5_trim.BO105_VALIDATION[name]))
    else:
        assert key == "s4.e", key
        kwargs = {k: v for k, v in config["s4"]["identification"].items() if k != "candidates"}
        ds = identify_s4.study(claims, candidates=("e",), **kwargs)
        roles = dict(zip(ds["claim"].values.astype(str), ds["role"].values.astype(str)))
        estimate, error = float(ds["estimate"].sel(candidate="e")), float(ds["standard_error"].sel(candidate="e"))
    return (estimate, error, {c for c, r in roles.items() if r == "fitted"},
            {c for c, r in roles.items() if r == "validation"})


@pytest.mark.parametrize("entry", scenarios.identified(REPO / RECONCILED), ids=lambda e: e["key"])
def test_each_identified_input_is_what_its_identification_finds_now(entry):
    """The scenario file's value, uncertainty and claim split are those the identification job computes
    from the thesis claims (the file cannot drift from the method), to the digits written."""
    estimate, error, fitted, validation = identification_now(entry["key"], default_config())
    def half_digit(x):  # half a unit of the last digit written (0.70724 -> 5e-6, 8e-05 -> 5e-6)
        return 0.5 * 10.0 ** Decimal(repr(x)).as_tuple().exponent

    assert abs(entry["value"] - estimate) <= half_digit(entry["value"])
    assert abs(entry["uncertainty"] - error) <= half_digit(entry["uncertainty"])
    assert set(entry["fitted"]) == fitted and set(entry["validation"]) == validation


def test_the_scenario_rotor_file_is_the_package_file_with_the_identified_root():
    """config/scenarios/reconciled_bo105.yaml is what write_rotor_variant writes for the identified root, and
    apart from that root (value, source, the description's note) it holds the package rotor file's data."""
    entry = next(e for e in scenarios.identified(REPO / RECONCILED) if e["key"] == "rotors.bo105.structural_root")
    variant_file = REPO / yaml.safe_load((REPO / RECONCILED).read_text())["overlay"]["rotors"]["bo105"]
    variant = yaml.safe_load(variant_file.read_text())
    assert variant == identify_s5_root.rotor_variant_mapping(entry["value"])
    package = yaml.safe_load((REPO / "rotorabs/rotors/bo105.yaml").read_text())
    for data in (variant, package):
        data["parameters"].pop("structural_root")
        data.pop("description")
    assert variant == package


def test_each_thesis_study_lists_the_rotor_files_its_rules_read():
    """workflow/scenario.smk's THESIS_STUDIES rotors (what a scenario's rotor file change reruns) are the rotors
    the study's rule files take as inputs (rules/<study>.smk and rules/<study>_*.smk)."""
    import re

    text = (REPO / "workflow/scenario.smk").read_text()
    declared = {m[0]: set(re.findall(r'"(\w+)"', m[1])) for m in
                re.findall(r'"(\w+)": \{"claims": "\w+", "targets": \w+, "rotors": \[([^\]]*)\]\}', text)}
    assert set(declared) == {"s2", "s3", "s4", "s5", "se", "s6", "s7"}
    for study, rotors in declared.items():
        assert rotors_read_by_study(study) == rotors, study


def write_scenario(tmp_path, **changes):
    data = yaml.safe_load((REPO / RECONCILED).read_text())
    for key, value in changes.items():
        data = value(data) if callable(value) else {**data, key: value}
    path = tmp_path / "scenario.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


@pytest.mark.parametrize("change, words", [
    (lambda d: {**d, "overlay": {"s2": {"table_5_3": {"nu_zeta": 0.71}}}}, ["overlay sets 0.71"]),
    (lambda d: {**d, "identified": [{**d["identified"][0],
                                     "validation": d["identified"][0]["fitted"][:1]}]}, ["fitted", "and validation"]),
    (lambda d: {**d, "identified": [d["identified"][0], {**d["identified"][1],
                                    "validation": d["identified"][0]["fitted"][:1]}]}, ["another identified input"]),
    (lambda d: {**d, "identified": [{**d["identified"][0], "key": "s2.table_5_3.nu_zta"}]}, ["no key 'nu_zta'"]),
    (lambda d: {**d, "colour": "red"}, ["colour"]),
    (lambda d: {**d, "explained": [{**d["explained"][0], "claims": d["identified"][0]["validation"][:1]}]},
     ["explained[0]", "also fitted or validation"]),
    (lambda d: {**d, "explained": [{**d["explained"][0], "dataset": "results/s6/s6_nonlinear_spring.nc"}]},
     ["dataset"]),
    (lambda d: {**d, "identified": [{**d["identified"][0], "uncertainty": 0.0}]}, ["uncertainty"]),
    (lambda d: {**d, "overlay": {"s2": {"table_5_3": {"nu_zeta": -1.0}}},
                "identified": [{**d["identified"][0], "value": -1.0}]}, ["s2.table_5_3.nu_zeta"]),
])
def test_bad_scenario_files_are_refused_with_the_reason(tmp_path, change, words):
    path = write_scenario(tmp_path, change=change)
    with pytest.raises(config_files.ConfigError) as error:
        scenarios.load("bad", path, default_config(), REPO)
    for word in words:
        assert word in str(error.value)


def claims_table(rows):
    return pd.DataFrame([{"id": i, "computed_value": v, "unit": "%", "difference": "", "tolerance": "",
                          "status": s, "note": n} for i, v, s, n in rows])


def test_scenario_scorecard_columns_follow_the_fitted_and_validation_sets(tmp_path):
    thesis = pd.DataFrame({"id": ["A.1", "A.2", "A.3", "A.4"], "study": "A", "quantity": "q", "thesis_value": 1.0,
                           "unit": "%", "where": "2.1"})
    scenario = tmp_path / "s.yaml"
    scenario.write_text(yaml.safe_dump({"description": "d", "overlay": {"x": 1}, "identified": [
        {"key": "a.b", "value": 1.0, "uncertainty": 0.1, "unit": "1", "identified_by": "t",
         "fitted": ["A.1"], "validation": ["A.2", "A.3"]}]}))
    stated = claims_table([("A.1", 2, "differs", ""), ("A.2", 2, "differs", ""), ("A.3", 1, "reproduced", ""),
                           ("A.4", 2, "differs", "")])
    theirs = claims_table([("A.1", 1, "reproduced", "fit"), ("A.2", 1, "reproduced", ""),
                           ("A.3", 2, "differs", "moved"), ("A.4", 2, "differs", "")])
    card = report.scenario_scorecard_frame(thesis, scenario, A=stated, reconciled_A=theirs).set_index("id")
    assert card["stated_status"].tolist() == ["differs", "differs", "reproduced", "differs"]
    assert card["reconciled_status"].tolist() == ["fitted", "reproduced on validation", "differs", "differs"]
    assert card.loc["A.1", "identified_input"] == "a.b (fitted)"
    counts = report.scenario_counts_frame(thesis, scenario, A=stated, reconciled_A=theirs).set_index("study")
    # reproduced as stated (A.3) or on validation (A.2); the fitted A.1 does not count
    assert counts.loc["A", "reproduced_as_stated_or_on_validation"] == 2
    assert counts.loc["all", "reconciled_fitted"] == 1 and counts.loc["all", "total"] == 4


def evidence(claims, statuses):
    return xr.Dataset({"status": ("claim", np.array(statuses))}, coords={"claim": np.array(claims)})


def test_explained_claims_take_the_status_their_dataset_computes(tmp_path):
    """A claim of an explained entry takes its evidence dataset's status where the scenario does not
    reproduce it, unless the dataset computed ``differs``; a reproduced claim stays reproduced; a claim
    the file names and no dataset holds is an error."""
    thesis = pd.DataFrame({"id": ["B.1", "B.2", "B.3", "B.4"], "study": "B", "quantity": "q", "thesis_value": 1.0,
                           "unit": "%", "where": "6.2"})
    scenario = tmp_path / "s.yaml"
    data = {"description": "d", "overlay": {"x": 1}, "identified": [
        {"key": "a.b", "value": 1.0, "uncertainty": 0.1, "unit": "1", "identified_by": "t", "fitted": ["B.4"],
         "validation": []}],
        "explained": [{"claims": ["B.1", "B.2", "B.3"], "shown_by": "rule r",
                       "dataset": "results/identification/r.nc", "note": "n"}]}
    scenario.write_text(yaml.safe_dump(data))
    run = claims_table([("B.1", 2, "differs", ""), ("B.2", 2, "differs", ""), ("B.3", 1, "reproduced", ""),
                        ("B.4", 1, "reproduced", "")])
    shown = evidence(["B.1", "B.2", "B.3"], ["explained: thesis inconsistency", "differs",
                                             "explained: thesis inconsistency"])
    card = report.scenario_scorecard_frame(thesis, scenario, B=run, reconciled_B=run, evidence_0=shown)
    assert card["reconciled_status"].tolist() == ["explained: thesis inconsistency", "differs", "reproduced", "fitted"]
    assert card["identified_input"].tolist()[:3] == ["rule r (results/identification/r.nc)"] * 3
    counts = report.scenario_counts_frame(thesis, scenario, B=run, reconciled_B=run, evidence_0=shown)
    counts = counts.set_index("study")
    assert counts.loc["B", "reconciled_explained_thesis_inconsistency"] == 1
    assert counts.loc["B", "reproduced_as_stated_or_on_validation"] == 2  # B.3 and B.4 as stated
    assert counts.loc["B", "reproduced_or_explained"] == 3
    with pytest.raises(KeyError, match="B.3"):
        report.scenario_scorecard_frame(thesis, scenario, B=run, reconciled_B=run,
                                        evidence_0=evidence(["B.1", "B.2"], ["differs", "differs"]))


def test_fitted_claims_take_their_cross_validation_status(tmp_path):
    """A claim an identified input was fitted to takes the status the complementary split's fit gives it; it
    is counted apart from validation, and a cross-validation dataset that does not test every fitted claim is
    refused."""
    thesis = pd.DataFrame({"id": ["C.1", "C.2", "C.3", "C.4"], "study": "C", "quantity": "q", "thesis_value": 1.0,
                           "unit": "%", "where": "5.8"})
    scenario = tmp_path / "s.yaml"
    scenario.write_text(yaml.safe_dump({"description": "d", "overlay": {"x": 1}, "identified": [
        {"key": "a.b", "value": 1.0, "uncertainty": 0.1, "unit": "1", "identified_by": "t",
         "fitted": ["C.1", "C.2", "C.3"], "validation": ["C.4"],
         "cross_validation": {"shown_by": "rule cv", "dataset": "results/identification/cv.nc"}}]}))
    stated = claims_table([("C.1", 2, "differs", ""), ("C.2", 1, "reproduced", ""), ("C.3", 2, "differs", ""),
                           ("C.4", 2, "differs", "")])
    theirs = claims_table([(c, 1, "reproduced", "") for c in ("C.1", "C.2", "C.3", "C.4")])

    def fold(statuses, roles=("validation",) * 3 + ("fitted",)):
        return xr.Dataset({"status": ("claim", np.array(statuses)), "role": ("claim", np.array(roles))},
                          coords={"claim": np.array(["C.1", "C.2", "C.3", "C.4"])})

    other = fold(["reproduced on validation", "reproduced on validation", "differs", "fitted"])
    card = report.scenario_scorecard_frame(thesis, scenario, C=stated, reconciled_C=theirs, cross_validation_0=other)
    assert card["reconciled_status"].tolist() == ["fitted"] * 3 + ["reproduced on validation"]
    assert card["cross_validation_status"].tolist() == ["reproduced on cross-validation"] * 2 + [
        "differs on cross-validation", ""]
    counts = report.scenario_counts_frame(thesis, scenario, C=stated, reconciled_C=theirs,
                                          cross_validation_0=other).set_index("study")
    assert counts.loc["C", "reproduced_as_stated_or_on_validation"] == 2  # C.2 as stated, C.4 on validation
    assert counts.loc["C", "reproduced_on_cross_validation_only"] == 1  # C.1 (C.2 already counts as stated)
    assert counts.loc["C", "reproduced_as_stated_on_validation_or_cross_validation"] == 3
    with pytest.raises(ValueError, match="C.3"):  # a fold that fitted C.3 cannot test it
        report.scenario_scorecard_frame(thesis, scenario, C=stated, reconciled_C=theirs, cross_validation_0=fold(
            ["reproduced on validation"] * 2 + ["fitted", "fitted"], ("validation", "validation", "fitted", "fitted")))


def test_index_groups_the_counts_by_scenario():
    """The index table heads the counts with their scenario: As stated, each scenario, then the totals of both."""
    counts = pd.DataFrame([{"study": "A", "stated_reproduced": 1, "stated_differs": 2, "reconciled_fitted": 1,
                            "reconciled_explained_thesis_inconsistency": 1, "reproduced_or_explained": 2, "total": 3}])
    view = report._scenario_counts_view(counts)
    assert view["groups"] == [["As stated", 2], ["Reconciled scenario", 2], ["Claims", 2]]
    assert view["columns"] == ["study", "reproduced", "differs", "fitted", "explained thesis inconsistency",
                               "reproduced or explained", "total"]
    assert sum(n for _, n in view["groups"]) == len(view["rows"][0]) - 1
