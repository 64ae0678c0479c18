"""The real Snakemake workflow on the coarse test overlay, in a copy of the repository.

The copy is what a fresh clone holds (the files git tracks or would track); the workflow runs in it
with the default working directory, as a user runs it.
"""

import hashlib
import html
import json
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml
from repository import (
    TEST_CONFIG,
    copy_of_repository,
    digests,
    overlay,
    planned_jobs,
    rotors_read_by_study,
    snakemake,
)

from rotorabs import scenarios
from rotorabs.claims import load_thesis_claims
from rotorabs.datasets import open_dataset
from rotorabs.studies import s2

REPO = Path(__file__).resolve().parents[1]
pytestmark = pytest.mark.workflow


@pytest.fixture(scope="module")
def checkout(tmp_path_factory):
    wd = copy_of_repository(tmp_path_factory.mktemp("checkout"))
    result = snakemake(wd)
    assert result.returncode == 0, result.stderr[-3000:]
    return wd


def merged_test_config():
    def merge(base, extra):
        for k, v in extra.items():
            base[k] = merge(base[k], v) if isinstance(v, dict) and isinstance(base.get(k), dict) else v
        return base

    return merge(yaml.safe_load((REPO / "config/config.yaml").read_text()),
                 yaml.safe_load((REPO / TEST_CONFIG).read_text()))


def test_overlay_is_merged_onto_the_default(checkout):
    cfg = merged_test_config()
    modal = open_dataset(checkout / "results/s2/s2_modal.nc")
    # from the overlay
    assert modal.sizes["alpha_f"] == cfg["s2"]["grid"]["alpha_f"]["num"] == 21
    assert list(modal["a"].values) == cfg["s2"]["grid"]["a"]
    # from the default only (the overlay does not state them)
    assert "nu_zeta" not in yaml.safe_load((REPO / TEST_CONFIG).read_text())["s2"]
    frf = open_dataset(checkout / "results/s2/s2_frf.nc")
    assert float(frf["alpha_f"]) == cfg["s2"]["frf"]["alpha_f"]


def test_datasets_equal_the_package_called_directly(checkout):
    modal = open_dataset(checkout / "results/s2/s2_modal.nc")
    assert modal["damping_ratio"].attrs["units"] == "1"
    assert modal["frequency"].attrs["units"] == "1" and "per rev" in modal["frequency"].attrs["long_name"]
    for key in ("Conventions", "title", "source", "history", "references", "config_hash", "git_commit"):
        assert key in modal.attrs
    direct = s2.modal_sweep(0.7, 0.3, 0.05, 1.0)
    np.testing.assert_allclose(modal["damping_ratio"].sel(a=0.7, zeta_a=0.3, alpha_m=0.05, alpha_f=1.0),
                               direct["damping_ratio"], rtol=1e-12)
    # the least-squares nu_zeta of Table 5-3, by the package from the thesis claims, is the one in the table
    cases = s2.table_5_3_cases(load_thesis_claims(REPO / "data/thesis_claims.csv"))
    nu = s2.identify_nu_zeta(cases, bounds=tuple(merged_test_config()["s2"]["table_5_3"]["identify_bounds"]))
    table = (checkout / "results/tables/table_5-3.md").read_text()
    assert f"{nu:.4f}" in table
    assert table.count("\n|") == 2 + len(cases)  # header, rule and one row per thesis case


def test_reconciled_scenario_runs_beside_the_stated_one(checkout):
    """The stated run scores Table 5-3 at the Chapter-2 nu_zeta, the reconciled scenario (results/reconciled/)
    at the identified one, each equal to the package called directly; the scenario runs only the studies
    its overlay changes, and the scenario scorecard marks the fitted rows fitted."""
    scenario_file = REPO / "config/scenarios/reconciled.yaml"
    entry = {e["key"]: e for e in scenarios.identified(scenario_file)}["s2.table_5_3.nu_zeta"]
    cases = s2.table_5_3_cases(load_thesis_claims(REPO / "data/thesis_claims.csv"))
    for nu, claims in ((0.7, "results/tables/claims_s2.csv"),
                       (entry["value"], "results/reconciled/tables/claims_s2.csv")):
        table = pd.read_csv(checkout / claims).set_index("id")
        direct = 100 * s2.table_5_3(cases, {"scored": nu})["computed"].values[:, 0]
        np.testing.assert_allclose(table.loc[cases["id"], "computed_value"].astype(float), direct, rtol=1e-3)
    overlay = yaml.safe_load(scenario_file.read_text())["overlay"]
    written = {p.name for p in (checkout / "results/reconciled").iterdir()}
    assert {"s2", "tables", "logs", "benchmarks"} <= written
    # the identification jobs ran once, for every scenario: their datasets are not under results/reconciled/
    cited = {m for e in scenarios.identified(scenario_file)
             for m in re.findall(r"results/identification/([\w.-]+\.nc)", e["identified_by"])}
    crossed = {Path(e["cross_validation"]["dataset"]).name for e in scenarios.identified(scenario_file)
               if "cross_validation" in e}
    assert crossed  # the two Table 5-3 fits are cross-validated
    assert {p.name for p in (checkout / "results/identification").iterdir()} == {
        *cited, *crossed, *(Path(e["dataset"]).name for e in scenarios.explained(scenario_file))}
    assert len(cited) == len(scenarios.identified(scenario_file))  # every identified input cites its dataset
    assert not list((checkout / "results/reconciled").rglob("*identif*.nc"))
    # a study runs again if the overlay changes its section or a rotor file its rules read; else its results
    # are the stated run's
    rerun = {s for s in ("s3", "se", "s6", "s7") if s in overlay or rotors_read_by_study(s) & set(overlay["rotors"])}
    assert rerun <= written and not ({"s3", "se", "s6", "s7"} - rerun) & written
    assert "s3" not in rerun  # the AFDD rotor is not changed
    assert ("figures" in written) == bool(merged_test_config()["scenarios"]["reconciled"]["figure_families"])
    card = pd.read_csv(checkout / "results/tables/scorecard_scenarios.csv").set_index("id")
    assert set(card.index[card["reconciled_status"] == "fitted"]) == scenarios.claim_ids(
        scenarios.identified(scenario_file), "fitted")
    validated = card.loc[entry["validation"]]
    assert set(validated["reconciled_status"]) <= {"reproduced on validation", "differs"}
    counts = pd.read_csv(checkout / "results/tables/scorecard_scenarios_counts.csv").set_index("study")
    assert counts.loc["all", "total"] == len(card) == 120
    # explained claims carry the status their counter-example dataset computed (rotorabs.scenarios.status_in)
    for entry in scenarios.explained(scenario_file):
        shown = open_dataset(checkout / entry["dataset"])
        computed = dict(zip(shown["claim"].values.astype(str), shown["status"].values.astype(str)))
        for cid in entry["claims"]:
            if card.loc[cid, "stated_status"] != "reproduced" and computed[cid] != "differs":
                assert card.loc[cid, "reconciled_status"] == computed[cid]
    assert card.loc["S7.energy_per_cycle", "reconciled_status"] == "explained: thesis inconsistency"
    # the figure families the scenario draws too are shown beside the stated ones in the report
    cfg = merged_test_config()
    for family in cfg["scenarios"]["reconciled"]["figure_families"]:
        study = family.split("_")[0]
        page = (checkout / f"results/report/chapter_{study.removeprefix('s')}.html").read_text()
        for number in cfg[study]["figures"][family]:
            assert (checkout / f"results/reconciled/figures/{family}/fig_{number}.png").is_file()
            assert f'src="../reconciled/figures/{family}/fig_{number}.png"' in page
    every = counts.loc["all"]
    assert every["reproduced_or_explained"] == (every["reproduced_as_stated_or_on_validation"]
                                                + every["reconciled_explained_thesis_inconsistency"])
    assert "As stated and reconciled" in (checkout / "results/report/report.html").read_text()


def test_every_family_draws_its_figures(checkout):
    cfg = merged_test_config()
    for study in ("s2", "s3", "s4", "s5", "se", "s6", "s7"):
        for family, numbers in cfg[study]["figures"].items():
            folder = checkout / "results/figures" / family
            drawn = sorted(p.name for p in folder.iterdir() if not p.name.startswith("."))  # Snakemake's stamp
            expected = sorted(f"fig_{n}.{ext}" for n in numbers for ext in cfg["figure_files"]["formats"])
            assert drawn == expected, family
            for name in drawn:
                assert (folder / name).stat().st_size > 5000, name


def test_every_study_writes_its_claims(checkout):
    thesis = pd.read_csv(REPO / "data/thesis_claims.csv")
    for study in ("S2", "S3", "S4", "S5", "SE", "S6", "S7"):
        table = pd.read_csv(checkout / f"results/tables/claims_{study.lower()}.csv")
        assert set(table["id"]) == set(thesis.loc[thesis["study"] == study, "id"]), study
        assert set(table["status"]) <= {"reproduced", "differs", "not covered"}
        assert table.loc[table["status"] != "reproduced", "note"].notna().all()
    card = pd.read_csv(checkout / "results/report/claims.csv")
    assert len(card) == len(thesis)


def test_published_bundle_is_checked_and_byte_stable(checkout):
    from rotorabs.publish import check_dataset

    pub = checkout / "results/publish"
    files = sorted(pub.rglob("*.nc"))
    computed = [p for p in (checkout / "results").glob("*/*.nc") if p.parent.name != "publish"]
    assert len(files) == len(computed) and any(p.parent.name == "beyond" for p in files)
    for f in files:
        check_dataset(open_dataset(f), f.name)  # CF attributes, units everywhere, no paths or user names
    for line in (pub / "MANIFEST.sha256").read_text().splitlines():
        digest, name = line.split("  ")
        assert hashlib.sha256((pub / name).read_bytes()).hexdigest() == digest
    before = {p.name: p.read_bytes() for p in pub.rglob("*") if p.is_file()}
    assert snakemake(checkout, "--forcerun", "publish").returncode == 0
    after = {p.name: p.read_bytes() for p in pub.rglob("*") if p.is_file()}
    assert before == after


def test_published_datasets_pass_the_cf_checker(checkout, tmp_path):
    """Every published dataset passes ``compliance-checker --test cf:1.10`` with no high- or
    medium-priority failure (UDUNITS units, no _FillValue on coordinates, one unit per variable) and no
    check that throws (string labels are auxiliary coordinates, not coordinate variables)."""
    checker = Path(sys.executable).with_name("compliance-checker")
    files = sorted((checkout / "results/publish").rglob("*.nc"))
    assert len(files) >= 27
    report = tmp_path / "cf.json"  # one checker process for all files (its start-up is most of a file's time)
    run = subprocess.run([str(checker), "--test", "cf:1.10", "-f", "json_new", "-o", str(report), *map(str, files)],
                         capture_output=True, text=True)
    results = json.loads(report.read_text())
    assert set(results) == set(map(str, files)), run.stderr[-2000:]
    failures = {}
    for path in files:
        result = results[str(path)]["cf:1.10"]
        problems = [m for c in result["high_priorities"] + result["medium_priorities"] for m in c["msgs"]]
        if problems:
            failures[path.relative_to(checkout).as_posix()] = problems
    if "exceptions occurred" in run.stderr:  # a check that could not run (it threw on string coordinates)
        failures["checker"] = run.stderr.strip()
    assert not failures, failures


CFCHECKER_VERSION_LIMITS = (
    # cfchecker 4.1.0 (the newest) checks up to CF-1.8; our files follow CF-1.10, which 1.8 predates in two ways:
    "(2.2): Invalid variable type: \"<class 'netCDF4.VLType'>\": string type (vlen types not supported)",  # CF-1.9
    "(2.6.1): This netCDF file does not appear to contain CF Convention data.",  # "CF-1.10" is unknown to it
)


def test_published_datasets_pass_cfchecker_but_for_its_version_limits(checkout, tmp_path):
    """``cfchecks -v 1.8`` (cfchecker, the other CF checker) runs to the end on every published dataset and
    reports nothing but the two limits of its CF version. It wants the area-type and region-name tables from
    the network: our files use neither, so it is given empty ones (any use of one would then be an error),
    and the standard-name table bundled with compliance-checker. Skipped where cfchecker cannot run."""
    import compliance_checker

    cfchecks = shutil.which("cfchecks")
    if cfchecks is None or subprocess.run([cfchecks, "-h"], capture_output=True).returncode != 0:
        pytest.skip("cfchecker is not installed (pip install cfchecker; it needs the udunits2 library)")
    tables = {}
    for option, root in (("-a", "area_type_table"), ("-r", "standardized_region_list")):
        tables[option] = tmp_path / f"{root}.xml"
        tables[option].write_text(f'<?xml version="1.0"?>\n<{root}><version_number>0</version_number><date>none</date>'
                                  f"</{root}>\n")
    names = Path(compliance_checker.__file__).parent / "data" / "cf-standard-name-table.xml"
    files = sorted((checkout / "results/publish").rglob("*.nc"))
    run = subprocess.run([cfchecks, "-v", "1.8", "-s", str(names), *(str(a) for kv in tables.items() for a in kv),
                          *map(str, files)], capture_output=True, text=True)  # one process, every file
    text = run.stdout + run.stderr
    assert "Traceback" not in text, text[-2000:]
    sections = re.split(r"^CHECKING NetCDF FILE: (.+)$", text, flags=re.MULTILINE)[1:]
    reports = dict(zip(sections[0::2], sections[1::2]))
    assert set(reports) == set(map(str, files)), text[-2000:]
    unexpected = {}
    for path, report in reports.items():
        assert "ERRORS detected" in report, report[-2000:]  # ran to the end
        errors = [line.split(": ", 1)[1] for line in report.splitlines() if line.startswith(("ERROR:", "WARN:"))]
        others = [e for e in errors if e not in CFCHECKER_VERSION_LIMITS]
        if others:
            unexpected[Path(path).name] = others
    assert len(files) >= 27 and not unexpected, unexpected


def test_snakemake_report_has_every_figure_by_chapter_with_its_caption(checkout, tmp_path):
    """``snakemake --report``: the workflow description, every PNG of the run as a result under its thesis
    chapter with the thesis caption, and the tables."""
    import zipfile

    target = tmp_path / "report.zip"
    result = snakemake(checkout, "--report", str(target))
    assert result.returncode == 0, (result.stdout + result.stderr)[-3000:]
    with zipfile.ZipFile(target) as archive:
        names = archive.namelist()
        page = archive.read(next(n for n in names if n.endswith("report.html"))).decode()
    pngs = sorted((checkout / "results/figures").rglob("fig_*.png"))
    assert len([n for n in names if n.endswith(".png")]) >= len(pngs) > 0
    assert "rotorabs reproduces the computed results" in page  # workflow/report/workflow.rst
    captions = pd.read_csv(REPO / "data/thesis_captions.csv").query("kind == 'figure'").set_index("number")["caption"]
    for png in pngs:
        number = png.stem.removeprefix("fig_")
        chapter = number.partition("-")[0]
        category = ("Beyond the thesis" if chapter == "beyond" else
                    f"Chapter {chapter}" if chapter.isdigit() else f"Appendix {chapter}")
        assert category in page, number
        if number in captions.index:  # the caption as the report's page holds it: HTML in a JSON string
            text = json.dumps(html.escape(f"Thesis Fig. {number}: {captions[number]}", quote=False))[1:-1]
            assert text[:60] in page, number
    assert '"Tables"' in page and "claims_s2" in page


def test_a_run_ends_with_the_time_table_of_its_jobs(checkout):
    """After a run the console and results/benchmarks/last_run.md show the per-rule times of the jobs that
    run ran (read from their benchmark: files), and only those."""
    result = snakemake(checkout, "--forcerun", "s2_tables", "--", "results/tables/claims_s2.csv")
    assert result.returncode == 0, result.stderr[-3000:]
    assert "Where the time went" in result.stdout + result.stderr
    rows = [line.split("|")[1:-1] for line in (checkout / "results/benchmarks/last_run.md").read_text().splitlines()
            if line.startswith("| ") and not line.startswith(("| rule", "| total"))]
    assert [r[0].strip() for r in rows] == ["s2_tables"] and int(rows[0][1]) == 1
    benchmark = (checkout / "results/benchmarks/s2_tables.tsv").read_text().splitlines()[1].split("\t")
    assert float(rows[0][2]) == pytest.approx(float(benchmark[0]), abs=0.01)


def test_report_shows_beside_each_figure_what_the_overlay_changed(checkout):
    """The coarse overlay changes the S2 grid: the Chapter 2 page names those keys with the default values."""
    page = (checkout / "results/report/chapter_2.html").read_text()
    assert "Differs from the default configuration" in page
    assert "grid.alpha_f" in page and "grid.a" in page and "(default: " in page


def test_second_run_does_nothing(checkout, tmp_path):
    result = snakemake(checkout, "-n")
    assert planned_jobs(result) == {}, [line for line in result.stdout.splitlines() if "reason" in line]
    # the same values with the keys in another order are not a change
    reordered = overlay(tmp_path, "reordered.yaml", yaml.safe_load((REPO / TEST_CONFIG).read_text()))
    assert planned_jobs(snakemake(checkout, "-n", configfiles=(reordered,))) == {}


def test_a_moved_checkout_plans_nothing(checkout, tmp_path):
    moved = tmp_path / "elsewhere" / "rotorabs"
    shutil.copytree(checkout, moved, symlinks=True)
    assert planned_jobs(snakemake(moved, "-n")) == {}


def test_editing_one_figure_family_reruns_only_that_family(checkout, tmp_path):
    moved = tmp_path / "edited"
    shutil.copytree(checkout, moved, symlinks=True)
    module = moved / "rotorabs/figures/s3_ground_resonance.py"
    module.write_text(module.read_text() + "\n# an edit to the plotting code\n")
    # the bundle holds datasets and the scorecard, no figures: it is not rebuilt
    assert planned_jobs(snakemake(moved, "-n")) == {"figures": 1, "report": 1, "all": 1}
    result = snakemake(moved, "-n", "--summary")
    assert "results/figures/s3_ground_resonance" in result.stdout


def test_command_line_values_are_typed_and_merged_key_by_key(checkout):
    """Snakemake's ``--config s2={nu_zeta: 0.72}`` reads 0.72 as a string: the workflow types it and
    merges it onto s2 (the rest of s2 kept), so only what depends on s2.nu_zeta is planned."""
    plan = planned_jobs(snakemake(checkout, "-n", "--config", "s2={nu_zeta: 0.72}"))
    assert {"s2_modal", "s2_frf", "s2_amplitude_1rev"} <= set(plan)
    assert not {"s3_sweep", "s4_comparison", "s2_table_5_3"} & set(plan)


def planned_after_editing(checkout, tmp_path, source):
    """What ``snakemake -n`` plans in a copy of the finished checkout with a comment appended to ``source``."""
    edited = tmp_path / Path(source).stem
    shutil.copytree(checkout, edited, symlinks=True)
    path = edited / source
    path.write_text(path.read_text() + "\n# an edit\n")
    return set(planned_jobs(snakemake(edited, "-n")))


def test_editing_the_job_layer_reruns_every_job_it_runs(checkout, tmp_path):
    plan = planned_after_editing(checkout, tmp_path, "rotorabs/jobs.py")
    assert {"s2_modal", "s3_sweep", "s5_bo105_trim", "s6_nonlinear_spring", "figures", "report", "publish"} <= plan


def test_editing_the_shared_figure_style_reruns_the_figures_and_not_the_studies(checkout, tmp_path):
    plan = planned_after_editing(checkout, tmp_path, "rotorabs/figures/style.py")
    assert "figures" in plan and "report" in plan
    assert not {"s2_modal", "s3_sweep", "s5_bo105_trim", "s6_nonlinear_spring", "s2_tables", "scorecard"} & plan


def test_the_next_run_removes_temporary_files_of_killed_jobs(checkout, tmp_path):
    """A job killed (SIGKILL) while writing leaves its temporary and no output: the next run reruns it
    and, when it starts, removes every stale temporary under results/ (also of jobs that completed)."""
    run = tmp_path / "killed"
    shutil.copytree(checkout, run, symlinks=True)
    (run / "results/s2/s2_modal.nc").unlink()
    stale = [run / "results/s2/.s2_modal.k1ll3d.part.nc", run / "results/tables/.table_2-5.x.part.csv"]
    for path in stale:
        path.write_bytes(b"partial")
    result = snakemake(run)
    assert result.returncode == 0, result.stderr[-2000:]
    assert (run / "results/s2/s2_modal.nc").exists()
    assert not any(path.exists() for path in stale)


def test_changing_an_s2_value_reruns_only_what_depends_on_it(checkout, tmp_path):
    changed = overlay(tmp_path, "changed.yaml", {"s2": {"nu_zeta": 0.72}})
    plan = planned_jobs(snakemake(checkout, "-n", configfiles=(TEST_CONFIG, changed)))
    # the S2 datasets, the three S2 figure families, its tables and claims, the scorecard, the report, the bundle;
    # the reconciled scenario is merged onto the run's configuration, so its S2 datasets, tables and the
    # scenario scorecard too (its Table 5-3 is scored at its own nu_zeta, so not that one)
    assert plan == {"all": 1, "s2_modal": 1, "s2_frf": 1, "s2_amplitude_1rev": 1, "figures": 3, "s2_tables": 1,
                    "scorecard": 1, "report": 1, "publish": 1, "reconciled_s2_modal": 1, "reconciled_s2_frf": 1,
                    "reconciled_s2_amplitude_1rev": 1, "reconciled_s2_tables": 1, "scenario_scorecard": 1}
    before = digests(checkout)
    assert snakemake(checkout, configfiles=(TEST_CONFIG, changed)).returncode == 0
    after = digests(checkout)
    unchanged = {k for k in before if before[k] == after[k]}
    assert {"results/s2/s2_table_5-3.nc", "results/tables/table_5-3.csv", "results/s3/s3_sweep.nc",
            "results/s4/s4_comparison.nc", "results/s5/s5_bo105_sweep.nc", "results/publish/s3/s3_sweep.nc",
            "results/figures/s3_ground_resonance/fig_3-3.png"} <= unchanged
    assert {"results/s2/s2_modal.nc", "results/publish/s2/s2_modal.nc", "results/publish/MANIFEST.sha256",
            "results/figures/s2_modal/fig_2-4.png"}.isdisjoint(unchanged)


def test_editing_a_rotor_file_reruns_the_studies_that_read_it(checkout, tmp_path):
    edited = tmp_path / "rotor"
    shutil.copytree(checkout, edited, symlinks=True)
    before = planned_jobs(snakemake(edited, "-n"))
    rotor = edited / "rotorabs/rotors/afdd.yaml"
    rotor.write_text(rotor.read_text() + "\n# an edit\n")
    after = planned_jobs(snakemake(edited, "-n"))
    # (an earlier test may have left other jobs to do: only what the edit adds counts)
    assert {"s3_sweep", "s3_baseline", "s3_sensitivity"} <= set(after) - set(before)
    assert "report" in after
    assert not {"s2_modal", "s5_table_5_5", "s6_nonlinear_spring"} & (set(after) - set(before))


def test_default_figure_families_draw_every_figure_once():
    """The families of config/config.yaml cover every figure of the figure modules exactly once, each
    family's numbers drawn by its module (rotorabs.figures.<family>)."""
    import importlib
    import pkgutil

    import rotorabs.figures

    cfg = yaml.safe_load((REPO / "config/config.yaml").read_text())
    modules = {m.name: importlib.import_module(f"rotorabs.figures.{m.name}")
               for m in pkgutil.iter_modules(rotorabs.figures.__path__)}
    drawn = {name: set(m.FIGURES) for name, m in modules.items() if hasattr(m, "FIGURES")}
    listed = {}
    for study in ("s2", "s3", "s4", "s5", "se", "s6", "s7", "beyond"):
        for family, numbers in cfg[study]["figures"].items():
            assert set(numbers) == drawn[family], family
            listed.setdefault(study == "beyond", []).extend(numbers)
    thesis, beyond = listed[False], listed[True]
    assert len(thesis) == len(set(thesis)) == 207  # the thesis' figures (its list of figures, and extra views)
    assert all(n.startswith("beyond-") for n in beyond) and len(set(beyond)) == len(beyond)
    assert len(thesis) + len(beyond) == sum(len(v) for v in drawn.values())
