"""The reproduction report and the publishable bundle."""

import csv
import dataclasses
import hashlib
import html
import re
import subprocess
import sys
from collections import Counter
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote

import numpy as np
import pandas as pd
import pytest
import xarray as xr
import yaml
from PIL import Image

from rotorabs import publish, report, report_pages, rotors
from rotorabs.claims import claim_row, load_thesis_claims
from rotorabs.datasets import finalize, variable, write_netcdf
from rotorabs.figures import s2_modal

REPO = Path(__file__).resolve().parents[1]
THESIS = load_thesis_claims(REPO / "data/thesis_claims.csv")
CAPTIONS = pd.read_csv(REPO / "data/thesis_captions.csv")
PUBLISH = yaml.safe_load((REPO / "config" / "config.yaml").read_text())["publish"]


def tiny_dataset(title="t"):
    ds = xr.Dataset({"x": variable([1.0, 2.0], ("a",), "1", "something")},
                    coords={"a": variable([0.3, 0.5], ("a",), "1", "position")})
    return finalize(ds, title=title, study="s2", config={"k": 1})


def with_radius(rotor, value):
    """``rotor`` with another radius (same units), so the report's radius can only come from it."""
    old = rotor.parameters["radius"]
    return dataclasses.replace(rotor, parameters={**rotor.parameters,
                                                  "radius": rotors.Parameter(value, old.units, "test")})


def report_inputs(tmp_path, radius=20.0, rcas_e1="10.27"):
    """Rotors, datasets and Tables 5-5/E-1 for the inconsistencies; the BO-105 radius is ``radius`` ft.

    The S6 constant-spring displacements are 2 ft at a = 0.3 (on the blade) and 11 ft at a = 0.7
    (a R + x = 0.7 * 20 + 11 = 25 ft > R: past the tip).
    """
    loaded = {n: rotors.load(n) for n in report.ROTORS}
    loaded["bo105"] = with_radius(loaded["bo105"], radius)
    spring = xr.Dataset(
        {"constant_spring_static_displacement": variable([2.0, 11.0], ("station",), "ft", "static displacement"),
         "static_displacement": variable([0.1, 3.0], ("case",), "ft", "static displacement at a")},
        coords={"case": ["piecewise", "constant_tuned"], "station": variable([0.3, 0.7], ("station",), "1", "a/R"),
                "a": variable(0.3, (), "1", "station"), "nu_zeta": variable(0.7, (), "1", "lag frequency")})
    datasets = {"s6_nonlinear_spring": spring,
                "s3_baseline": xr.Dataset({"uniform_blade_flap_inertia": variable(0.0367, (), "kg m2", "I")}),
                "s5_table_5-5": xr.Dataset({"blade_mass_integral": variable(2.4426, (), "kg", "mass")}),
                "s5_hart1_tail_counterexample": xr.Dataset(
                    {"shaft_power": variable([[4.0e4, 9.0e4]], ("weight", "case"), "W", "power"),
                     "power_for_thesis_thrust": variable(2.5e5, (), "W", "power"),
                     "bound_value": variable([80.0], ("claim",), "lbf", "bound")},
                    coords={"weight": variable([3000.0], ("weight",), "N", "weight")}),
                "s5_hart1_collective_counterexample": xr.Dataset(
                    {"collective": variable([6.5, 7.4], ("weight",), "degree", "collective"),
                     "validation_collective": variable(9.8, (), "degree", "collective"),
                     "validation_thesis": variable(9.7, (), "degree", "collective")},
                    coords={"weight": variable([2000.0, 3300.0], ("weight",), "N", "weight")})}
    tables = []
    for number, rcas in (("5-5", "10.2"), ("E-1", rcas_e1)):
        csv = tmp_path / f"table_{number}.csv"
        csv.write_text(f"mode,thesis_hz,rcas_hz,computed_hz\nlag1,10.1,{rcas},10.2\nlag2,75.3,,75.6\n")
        tables.append({"number": number, "caption": f"Table {number}", "csv": csv, "dataset": "x.nc"})
    return loaded, datasets, tables


def test_scorecard_lists_every_claim_and_summarises():
    rows = pd.DataFrame([claim_row("S2.peak_alpha_f", "1.0", 0.99, "1"),
                         claim_row("S2.amp_1rev.max", "4.3", 3.0, "%R/deg", note="why")])
    card = report.scorecard({"S2": rows}, THESIS)
    assert list(card["id"]) == list(THESIS["id"])
    status = card.set_index("id")["status"]
    assert status["S2.peak_alpha_f"] == "reproduced" and status["S2.amp_1rev.max"] == "differs"
    assert (status.drop(["S2.peak_alpha_f", "S2.amp_1rev.max"]) == "not covered").all()
    counts = report.summary(card)
    assert counts.loc["all", "total"] == len(THESIS)
    assert counts.loc["S2", "reproduced"] == 1 and counts.loc["S2", "differs"] == 1


def test_inconsistencies_take_every_number_from_the_inputs(tmp_path):
    loaded, datasets, tables = report_inputs(tmp_path)
    rows = {p["where"]: p for p in report.inconsistencies(loaded, datasets, tables, THESIS)}
    static = rows["Section 5.8.1.2 vs Chapter 6"]["evidence"]
    assert "R = 20 ft" in static  # the rotor given, not Table C-2's 16.2 ft
    assert "2.0 ft at a = 0.3 (on the blade)" in static and "11.0 ft at a = 0.7 (past the tip)" in static
    assert "3.0 ft" not in static  # the stations' variable, not the simulated case's static_displacement
    assert "nu_zeta = 0.7" in static
    chapter_6 = THESIS.set_index("id").loc["S6.constant_spring.static"]
    assert f"Chapter 6 quotes {chapter_6['thesis_value']} {chapter_6['unit']}" in static
    quoted = THESIS.set_index("id").loc["S5.constant_spring_static.a=0.3"]
    assert f"{quoted['thesis_value']} {quoted['unit']} for a=0.3" in rows["Section 5.8.1.2 vs Chapter 6"]["statement"]
    afdd = loaded["afdd"]
    c1 = rows["Table C-1"]
    assert f"{afdd.value('blade_mass'):g} kg" in c1["statement"] and f"{afdd.value('lock_number'):g}" in c1["statement"]
    assert "0.0367 kg m2" in c1["evidence"]
    assert f"{loaded['hart1'].value('blade_mass'):g} kg" in rows["Tables C-4, C-5"]["statement"]
    assert rows["Tables C-4, C-5"]["evidence"].endswith(" from r = 0 to R is 2.443 kg")
    assert rows["Tables 5-5, E-1"]["evidence"] == "10.2 Hz in Table 5-5, 10.27 Hz in Table E-1"
    collective = rows["Table 5-4 (collective)"]
    assert "6.5 deg at 2000 N, 7.4 deg at 3300 N" in collective["evidence"]
    assert "as 9.8 deg (thesis 9.7 deg)" in collective["evidence"]
    printed = THESIS.set_index("id").loc["S5.table5-4.theta_75", "thesis_value"]
    assert f"theta_75 {printed} deg" in collective["statement"]


def test_inconsistencies_say_when_the_thesis_claims_quote_no_rcas_value(tmp_path):
    loaded, datasets, tables = report_inputs(tmp_path, rcas_e1="")
    rows = {p["where"]: p for p in report.inconsistencies(loaded, datasets, tables, THESIS)}
    assert rows["Tables 5-5, E-1"]["evidence"].endswith("not quoted in the thesis claims in Table E-1")


def test_inconsistencies_name_the_study_of_missing_evidence(tmp_path):
    loaded, datasets, tables = report_inputs(tmp_path)
    datasets["s5_table_5-5"] = xr.Dataset()
    rows = {p["where"]: p for p in report.inconsistencies(loaded, datasets, tables, THESIS)}
    assert rows["Tables C-4, C-5"]["evidence"] == ("not computed yet: study S5 is to add `blade_mass_integral` "
                                                   "to s5_table_5-5")
    assert "0.0367 kg m2" in rows["Table C-1"]["evidence"]
    assert rows["Table 5-4"]["evidence"].startswith("the main-rotor shaft power at that tilt is 40-90 kW")
    assert "at most 80 lbf" in rows["Table 5-4"]["evidence"] and "needs 250 kW" in rows["Table 5-4"]["evidence"]
    assert "220 lbf" in rows["Table 5-4"]["statement"] and "5.0 deg" in rows["Table 5-4"]["statement"]


def test_inconsistencies_refuse_mismatched_length_units(tmp_path):
    loaded, datasets, tables = report_inputs(tmp_path)
    datasets["s6_nonlinear_spring"]["constant_spring_static_displacement"].attrs["units"] = "m"
    with pytest.raises(ValueError, match="rotor radius in ft"):
        report.inconsistencies(loaded, datasets, tables, THESIS)


def _png(path, size, colour):
    path.parent.mkdir(parents=True, exist_ok=True)
    Image.new("RGB", size, colour).save(path, "PNG")
    return path


REPORT_FIGURES = (("s2_modal", "2-10"), ("s2_modal", "2-4"), ("s3_ground_resonance", "3-13"), ("s4_amplitude", "4-17"),
                  ("s6_fluid_elastic", "6-fluid-elastic-map"), ("se_response", "E-4"))
"""(family, number) of the synthetic report's figures: five chapters, out of thesis order, one not a thesis figure."""
REPORT_CONTEXT = {"nu_zeta": 0.7, "grid": {"a": [0.3, 0.5], "alpha_f": {"start": 0.5, "stop": 1.5, "num": 401},
                                           "alpha_m": [0.01 * k for k in range(1, 9)]}}


def synthetic_report(tmp_path):
    """Build a report from small inputs into ``tmp_path/out``: the figures of :data:`REPORT_FIGURES`, Tables
    5-5 and E-1, a table named after study S3, claims of S2, S4 (naming Fig 4-17) and S6 (from a CSV).

    Returns the index path, the figures, the tables and the scorecard CSV path.
    """
    loaded, datasets, tables = report_inputs(tmp_path)
    named = tmp_path / "s3_demo.csv"
    named.write_text("a,zeta_a,computed_percent_nu0.6500_thesis_chapter_3,min_decay_rate_620_872.5_rpm_per_s\n"
                     "0.3,0.3,1.5,0.2\n")
    tables.append({"number": "s3_demo", "caption": "S3 demo: lag-mode damping (% critical)", "csv": named,
                   "dataset": "results/s3/s3_demo.nc"})
    figures = [{"number": n, "module": f"rotorabs.figures.{family}", "family": family, "context": REPORT_CONTEXT,
                "png": _png(tmp_path / "figures" / family / f"fig_{n}.png", (40 + i, 30), (40 * i, 90, 0)),
                "dataset": f"results/{family}.nc"} for i, (family, n) in enumerate(REPORT_FIGURES)]
    claims_s6 = tmp_path / "claims_s6.csv"
    pd.DataFrame([claim_row("S6.constant_spring.static", "9.9", 30.0, "ft")]).to_csv(claims_s6, index=False)
    claims = {"S2": pd.DataFrame([claim_row("S2.peak_alpha_f", "1.0", 0.99, "1"),
                                  claim_row("S2.amp_1rev.max", "4.3", 3.0, "%R/deg")]),
              "S4": pd.DataFrame([claim_row("S4.chordwise_stroke.a=0.7", "1.0", 1.01, "1"),
                                  claim_row("S4.radial_stroke.a=0.7", "1.0", 2.0, "1")]),
              "S6": claims_s6}
    html_path, csv_path = tmp_path / "out" / report_pages.INDEX, tmp_path / "out" / "claims.csv"
    report.build(figures, tables, claims, REPO / "data/thesis_claims.csv", REPO / "data/thesis_captions.csv",
                 loaded, datasets, html_path, csv_path)
    return html_path, figures, tables, csv_path


class Page(HTMLParser):
    """The element ids, links, navigation-bar links and images of one HTML page."""

    def __init__(self, path):
        super().__init__()
        self.ids, self.links, self.navigation, self.images, self._in_navigation = set(), [], [], [], False
        self.feed(Path(path).read_text())

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        self.ids.update([attrs["id"]] if "id" in attrs else [])
        if tag == "nav":
            self._in_navigation = "pages" in attrs.get("class", "").split()
        if tag == "a" and "href" in attrs:
            self.links.append(attrs["href"])
            self.navigation += [attrs["href"]] if self._in_navigation else []
        if tag == "img":
            self.images.append(attrs)

    def handle_endtag(self, tag):
        self._in_navigation = self._in_navigation and tag != "nav"


def unresolved(out_dir, page, href):
    """Why the link ``href`` of ``page`` (a file in ``out_dir``) does not resolve, or ``None``: its file
    must exist and its fragment must be an element id of that file."""
    target, _, fragment = href.partition("#")
    path = (out_dir / page if not target.split("?")[0] else out_dir / unquote(target.split("?")[0])).resolve()
    if not path.is_file():
        return f"{page}: {href} (no file {path})"
    if fragment and unquote(fragment) not in Page(path).ids:
        return f"{page}: {href} (no id {unquote(fragment)!r} in {path.name})"
    return None


def _block(page_text, anchor, end):
    """The text of ``page_text`` from the element with id ``anchor`` to the next ``end``."""
    start = page_text.index(f'id="{anchor}"')
    return page_text[start:page_text.index(end, start)]


def test_report_pages_are_named_from_the_figure_and_table_numbers():
    figures = [{"number": n} for n in ("E-3", "2-4", "6-fluid-elastic-map", "10-1")]
    tables = [{"number": n} for n in ("s3_stability", "5-3", "SD_notes")]
    assert report_pages.pages(figures, tables) == [
        "report.html", "chapter_2.html", "chapter_3.html", "chapter_5.html", "chapter_6.html", "chapter_10.html",
        "appendix_D.html", "appendix_E.html", "claims.html"]
    assert [report_pages.chapter_of_study(s) for s in ("S2", "SE", "S10")] == ["2", "E", "10"]
    with pytest.raises(ValueError, match="'beyond_map'"):
        report_pages.pages([{"number": "beyond_map"}], [])
    with pytest.raises(ValueError, match="'study'"):
        report_pages.chapter_of_study("study")


def test_report_pages_import_nothing_but_the_standard_library():
    code = ("import sys, rotorabs.report_pages; "
            "print(sorted(m for m in ('numpy', 'pandas', 'xarray', 'jinja2', 'matplotlib') if m in sys.modules))")
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert run.stdout.strip() == "[]"


def test_headers_are_human_by_rule():
    cases = {
        ("computed_percent_nu0.7000_thesis_chapter_2", "% critical"):
            "computed (% critical), nu_zeta = 0.7000, Chapter 2",
        ("computed_percent_nu0.6123_thesis_chapter_3", "% critical"):  # a name no table has today
            "computed (% critical), nu_zeta = 0.6123, Chapter 3",
        ("difference_points_nu0.7167_justified", "%"): "difference (percentage points), nu_zeta = 0.7167, justified",
        ("thesis_rigid_percent", "% critical"): "thesis rigid (% critical)",
        ("computed_percent_r00.0250_nu0.7049", "% critical"): "computed (% critical), r0 = 0.0250, nu_zeta = 0.7049",
        ("chordwise_max_damping_percent_a0.3", "%"): "chordwise max damping (% critical), a = 0.3",
        ("chordwise_max_stroke_percent_c_a1", "%"): "chordwise max stroke (% chord), a = 1",
        ("min_decay_rate_620_872.5_rpm_per_s", "%"): "min decay rate (1/s), 620–872.5 RPM",
        ("baseline_rpm_at_min", "%"): "baseline RPM at min",
        ("rcas_hz", "%"): "RCAS (Hz)",
        ("difference_percent", "%"): "difference (%)",
        ("computed_per_rev", "%"): "computed (/rev)",
        ("nu_zeta_rigid", "%"): "nu_zeta rigid",
        ("thesis_statement", "%"): "thesis statement",
    }
    assert {k: report.header(*k) for k in cases} == cases
    assert [report.header(s) for s in ("a", "c_a", "zeta_a", "alpha_m", "e")] == ["a", "c_a", "zeta_a", "alpha_m", "e"]


def test_parameters_are_flattened_and_compact():
    rows = dict(report.flatten({"nu_zeta": 0.7000000001, "grid": {"alpha_f": {"start": 0.5, "stop": 1.5, "num": 401},
                                                                "mu_t": {"start": 0.001, "stop": 1.0, "num": 61,
                                                                         "spacing": "log"},
                                                                "a": [0.3, 0.5], "m": list(range(9))},
                                "response": {"trim": {"mu": 0.35}}}))
    assert rows == {"nu_zeta": "0.7", "grid.alpha_f": "401 values from 0.5 to 1.5",
                    "grid.mu_t": "61 values from 0.001 to 1 (log)", "grid.a": "0.3, 0.5",
                    "grid.m": "9 values from 0 to 8", "response.trim.mu": "0.35"}


def test_build_writes_every_page_and_the_scorecard(tmp_path):
    html_path, figures, tables, csv_path = synthetic_report(tmp_path)
    written = sorted(p.name for p in html_path.parent.glob("*.html"))
    assert written == sorted(report_pages.pages(figures, tables))
    card = pd.read_csv(csv_path)
    assert list(card["id"]) == list(THESIS["id"])
    for page in written:
        text = (html_path.parent / page).read_text()
        assert "data:image" not in text and "http://" not in text and "https://" not in text  # embeds, fetches nothing
        assert "{'" not in text  # no dumped mapping


def test_every_figure_is_on_its_chapter_page_with_caption_case_and_claims(tmp_path):
    html_path, figures, _, _ = synthetic_report(tmp_path)
    out = html_path.parent
    titles = CAPTIONS.query("kind == 'figure'").set_index("number")["caption"]
    for fig in figures:
        page_path = out / report_pages.page_of(report_pages.chapter_of(fig["number"]))
        text = page_path.read_text()
        block = html.unescape(_block(text, f"fig_{fig['number']}", "</figure>"))
        image = {i["alt"].partition(":")[0]: i for i in Page(page_path).images}[f"Figure {fig['number']}"]
        assert (out / image["src"]).resolve() == fig["png"].resolve() and image["loading"] == "lazy"
        with Image.open(fig["png"]) as png:
            assert (int(image["width"]), int(image["height"])) == png.size
        if fig["number"] in titles:
            assert titles[fig["number"]] in block
        else:
            assert "not a thesis figure" in block
    chapter_2 = (out / "chapter_2.html").read_text()
    assert chapter_2.index('id="fig_2-4"') < chapter_2.index('id="fig_2-10"')  # thesis order
    case = _block(chapter_2, "fig_2-4", "</table>")  # the case the figure shows, as its family module draws it
    assert all(f"<th scope=\"row\">{k}</th><td>{s2_modal.FIGURES['2-4'][k]:g}</td>" in case for k in ("a", "zeta_a"))
    fig_4_17 = _block((out / "chapter_4.html").read_text(), "fig_4-17", "</figure>")
    assert 'href="claims.html#claim-S4.chordwise_stroke.a=0.7"' in fig_4_17
    assert 'href="claims.html#claim-S4.radial_stroke.a=0.7"' in fig_4_17
    assert "1 reproduced" in html.unescape(re.sub(r"<[^>]+>", "", fig_4_17))
    parameters = (out / "chapter_2.html").read_text()
    assert "401 values from 0.5 to 1.5" in parameters and "8 values from 0.01 to 0.08" in parameters


def test_tables_have_human_headers_and_the_claims_naming_them(tmp_path):
    html_path, _, _, _ = synthetic_report(tmp_path)
    chapter_3 = (html_path.parent / "chapter_3.html").read_text()
    demo = _block(chapter_3, "table_s3_demo", "</section>")
    assert "<th>computed (% critical), nu_zeta = 0.6500, Chapter 3</th>" in demo
    assert "<th>min decay rate (1/s), 620–872.5 RPM</th>" in demo
    table_5_5 = _block((html_path.parent / "chapter_5.html").read_text(), "table_5-5", "</section>")
    assert "<th>RCAS (Hz)</th>" in table_5_5
    named = THESIS[THESIS["where"].str.contains(r"\bTable 5-5\b")]["id"]
    assert len(named) and all(f'href="claims.html#claim-{i}"' in table_5_5 for i in named)


def test_navigation_is_the_same_on_every_page_and_every_link_resolves(tmp_path):
    html_path, figures, tables, _ = synthetic_report(tmp_path)
    out = html_path.parent
    pages = report_pages.pages(figures, tables)
    navigation = {page: Page(out / page).navigation for page in pages}
    assert all(nav == navigation[report_pages.INDEX] for nav in navigation.values())
    assert {href.partition("#")[0] for href in navigation[report_pages.INDEX]} == set(pages)
    problems = [unresolved(out, page, href) for page in pages for href in Page(out / page).links]
    assert [p for p in problems if p] == []


def test_scorecard_at_a_glance_counts_equal_the_claims_csv(tmp_path):
    html_path, _, _, csv_path = synthetic_report(tmp_path)
    with open(csv_path, newline="") as f:
        rows = list(csv.DictReader(f))
    expected = Counter((r["study"], r["status"]) for r in rows)
    index = html_path.read_text()
    for study in [*sorted({r["study"] for r in rows}), "all"]:
        start = index.index(f'<tr data-study="{study}"')
        cells = dict(re.findall(r'data-status="([^"]+)">(?:<a [^>]*>)?(\d+)', index[start:index.index("</tr>", start)]))
        want = {s: sum(n for (owner, status), n in expected.items() if status == s and study in (owner, "all"))
                for s in report.STATUSES}
        assert {s: int(cells[s]) for s in report.STATUSES} == want, study
        assert int(cells["total"]) == sum(want.values())
    claims_page = Page(html_path.parent / report_pages.CLAIMS)
    assert {f"claim-{i}" for i in THESIS["id"]} <= claims_page.ids


def test_build_names_missing_inputs(tmp_path):
    loaded, datasets, tables = report_inputs(tmp_path)
    del datasets["s3_baseline"], loaded["hart1"]
    with pytest.raises(KeyError, match="hart1, s3_baseline, table E-1"):
        report.build([], tables[:1], {}, THESIS, CAPTIONS, loaded, datasets, tmp_path / "r.html", tmp_path / "c.csv")


def test_build_refuses_another_index_name(tmp_path):
    loaded, datasets, tables = report_inputs(tmp_path)
    with pytest.raises(ValueError, match="index is report.html"):
        report.build([], tables, {}, THESIS, CAPTIONS, loaded, datasets, tmp_path / "index.html")


def test_check_dataset_refuses_paths_and_missing_units():
    publish.check_dataset(tiny_dataset(), "ok.nc")
    bad = tiny_dataset()
    bad.attrs["history"] = "written from /home/someone/results"
    with pytest.raises(publish.PublishError, match="absolute path"):
        publish.check_dataset(bad, "bad.nc")
    bad = tiny_dataset()
    bad["y"] = ("a", np.zeros(2))
    with pytest.raises(publish.PublishError, match="y: no units"):
        publish.check_dataset(bad, "bad.nc")


def test_bundle_is_byte_stable_and_its_manifest_checks_out(tmp_path):
    src = tmp_path / "results" / "s2"
    write_netcdf(tiny_dataset("one"), src / "s2_one.nc")
    extra = tmp_path / "claims.csv"
    extra.write_text("id\nx\n")
    digests = []
    for out in ("pub1", "pub2"):
        files, _ = publish.assemble([src / "s2_one.nc"], [extra], tmp_path / out, PUBLISH, "0.1.0")
        digests.append({f.name: hashlib.sha256(f.read_bytes()).hexdigest() for f in files})
    assert digests[0] == digests[1]
    out = tmp_path / "pub1"
    for line in (out / "MANIFEST.sha256").read_text().splitlines():
        digest, name = line.split("  ")
        assert hashlib.sha256((out / name).read_bytes()).hexdigest() == digest
    assert "Byers" in (out / "CITATION.cff").read_text() and "Byers" in (out / ".zenodo.json").read_text()
    assert "`x` (variable)" in (out / "README.md").read_text()



def test_a_figure_lists_the_parameters_that_differ_from_the_default_configuration():
    default = {"nu_zeta": 0.7, "grid": {"a": [0.3, 0.5], "alpha_f": {"start": 0.5, "stop": 1.5, "num": 401}}}
    changed = {"nu_zeta": 0.72, "grid": {"a": [0.3, 0.5], "alpha_f": {"start": 0.5, "stop": 1.5, "num": 101}}}
    rows = dict(report.changed_parameters(changed, default))
    assert set(rows) == {"nu_zeta", "grid.alpha_f"}
    assert rows["nu_zeta"].startswith("0.72") and "(default: 0.7)" in rows["nu_zeta"]
    assert report.changed_parameters(default, default) == []
    assert report.changed_parameters(changed, None) is None
