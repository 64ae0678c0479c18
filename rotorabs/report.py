"""The reproduction report: static HTML pages in one directory, built from Jinja2 templates, that open
offline.

The index (``report.html``) shows the claims scorecard at a glance (per study, counts and bars by
status), links to one page per thesis chapter and lists the known inconsistencies of the thesis with
the evidence the studies computed. A chapter page shows its reproduced figures and tables in thesis
order: each figure (a lazy-loaded PNG referenced by its relative path, nothing embedded) beside its
thesis caption, the case it shows, the claims naming it and its datasets; each table with human
column headers (:func:`header`); the study parameters once per distinct set; the chapter's claims.
The claims page lists every thesis claim (``not covered`` where no study computes it yet) with a
filter by study, status and text. :mod:`rotorabs.report_pages` names the pages.

:func:`build` is the entry point: it is given every input (figure and table lists, claims
tables, captions, rotor files, datasets) and writes the pages and the scorecard CSV. The report
computes no physics: every number on the pages comes from a dataset, a table, a rotor file or
the thesis claims.
"""

from __future__ import annotations

import functools
import importlib
import os
import re
import struct
from pathlib import Path

import jinja2
import pandas as pd
import xarray as xr

from rotorabs import report_pages, scenarios
from rotorabs import rotors as rotor_files
from rotorabs.claims import COLUMNS, DIFFERS, NOT_COVERED, REPRODUCED, load_thesis_claims
from rotorabs.datasets import open_dataset, write_text

STATUSES = (REPRODUCED, DIFFERS, NOT_COVERED)
ROTORS = ("bo105", "afdd", "hart1")
"""Rotor names :func:`build` needs in ``rotors`` (the inconsistency statements and evidence)."""
DATASETS = ("s6_nonlinear_spring", "s3_baseline", "s5_table_5-5", "s5_hart1_tail_counterexample",
            "s5_hart1_collective_counterexample")
"""Dataset names :func:`build` needs in ``datasets`` (the inconsistency evidence)."""
TABLES = ("5-5", "E-1")
"""Table numbers :func:`build` needs in ``tables`` (their ``rcas_hz`` column is inconsistency evidence)."""
_ORDER = {c: i for i, c in enumerate("123456789ABCDE")}


def thesis_order(number: str):
    """Sort key of a figure/table number such as ``2-4``, ``5-113``, ``E-3``; named extras of a
    chapter (e.g. ``6-fluid-elastic-map``, not thesis figures) follow its numbered ones."""
    chapter, _, index = number.partition("-")
    return (_ORDER.get(chapter, 99), int(index), "") if index.isdigit() else (_ORDER.get(chapter, 99), 10**6, index)


def scorecard(claims_tables: dict, thesis_claims: pd.DataFrame) -> pd.DataFrame:
    """Every thesis claim with its computed row from the study tables (``not covered`` otherwise).

    ``claims_tables`` maps a study name to its claims DataFrame (columns of
    :data:`rotorabs.claims.COLUMNS`).
    """
    computed = pd.concat(list(claims_tables.values()), ignore_index=True) if claims_tables else \
        pd.DataFrame(columns=COLUMNS)
    computed = computed.drop_duplicates("id").set_index("id")
    rows = []
    for claim in thesis_claims.itertuples():
        base = {"id": claim.id, "study": claim.study, "chapter": claim.where, "quantity": claim.quantity,
                "thesis_value": claim.thesis_value, "unit": claim.unit}
        if claim.id in computed.index:
            got = computed.loc[claim.id]
            rows.append({**base, **{k: got[k] for k in ("computed_value", "difference", "tolerance", "status",
                                                         "note")}})
        else:
            rows.append({**base, "computed_value": "", "difference": "", "tolerance": "", "status": NOT_COVERED,
                         "note": "no study computes this claim yet"})
    columns = ["id", "study", "chapter", "quantity", "thesis_value", "computed_value", "unit", "difference",
               "tolerance", "status", "note"]
    return pd.DataFrame(rows, columns=columns)


def summary(card: pd.DataFrame) -> pd.DataFrame:
    """Count of claims per study and status."""
    table = pd.crosstab(card["study"], card["status"]).reindex(columns=list(STATUSES), fill_value=0)
    table["total"] = table.sum(axis=1)
    table.loc["all"] = table.sum()
    return table


def _rotor_value(rotor, name: str) -> str:
    """Parameter ``name`` of a :class:`rotorabs.rotors.Rotor` with its units, e.g. ``16.2 ft`` (``7.37``
    for units ``1``)."""
    p = rotor.parameters[name]
    return f"{p.value:g}" if p.units == "1" else f"{p.value:g} {p.units}"


def _claims_with(thesis_claims: pd.DataFrame, prefix: str) -> pd.DataFrame:
    return thesis_claims[thesis_claims["id"].str.startswith(prefix)]


def _computed(datasets: dict, name: str, variable: str, study: str, text: str) -> str:
    """``text`` and the scalar ``variable`` of dataset ``name`` with its units (``... 0.0367 kg m2``), or,
    while the dataset lacks it, which study is to add it."""
    ds = datasets[name]
    if variable not in ds:
        return f"not computed yet: study {study} is to add `{variable}` to {name}"
    return f"{text} {float(ds[variable]):.4g} {ds[variable].attrs['units']}"


def _rcas_lag1(tables: list[dict], number: str) -> str:
    """The RCAS first lag frequency of the report table ``number`` (its ``rcas_hz`` column)."""
    frame = pd.read_csv({t["number"]: t["csv"] for t in tables}[number]).set_index("mode")
    hz = frame.loc["lag1", "rcas_hz"]
    return "not quoted in the thesis claims" if pd.isna(hz) else f"{hz:g} Hz"


def _quoted(thesis_claims: pd.DataFrame, claim_id: str) -> str:
    """A thesis claim's value and unit as printed (``220 lbf``)."""
    row = thesis_claims.set_index("id").loc[claim_id]
    return f"{row['thesis_value']} {row['unit']}"


def _tail_thrust_bound(ds) -> str:
    """The evidence sentence of the HART I tail-rotor thrust counter-example dataset
    (:func:`rotorabs.studies.identify_s5_hart1.tail_thrust_counterexample`), or what is missing from it."""
    if "bound_value" not in ds:
        return "not computed yet: study S5 is to add `bound_value` to s5_hart1_tail_counterexample"
    power, needed = ds["shaft_power"], ds["power_for_thesis_thrust"]
    return (f"the main-rotor shaft power at that tilt is {float(power.min()) / 1e3:.0f}-{float(power.max()) / 1e3:.0f} "
            f"kW for weights of {float(ds['weight'].min()):.0f}-{float(ds['weight'].max()):.0f} N (induced and profile "
            f"power up to doubled), a tail-rotor thrust of at most {float(ds['bound_value'][0]):.0f} "
            f"{ds['bound_value'].attrs['units']}; the thesis' thrust needs {float(needed) / 1e3:.0f} kW")


def _collective_bound(ds) -> str:
    """The evidence sentence of the HART I collective counter-example dataset
    (:func:`rotorabs.studies.identify_s5_hart1.collective_counterexample`)."""
    weight, collective = ds["weight"].values, ds["collective"].values
    lift = ", ".join(f"{c:.1f} deg at {w:.0f} N" for w, c in zip(weight, collective))
    return (f"at those cyclic and tilts the HART I blade needs a collective of {lift} to lift the notional "
            f"vehicle; the same calculation at Table 5-2's controls gives the BO-105-type collective as "
            f"{float(ds['validation_collective']):.1f} deg (thesis {float(ds['validation_thesis']):g} deg)")


def inconsistencies(rotors: dict, datasets: dict, tables: list[dict], thesis_claims: pd.DataFrame) -> list[dict]:
    """The known inconsistencies of the thesis, each with the evidence the studies computed.

    Every number comes from the rotor files (``rotors``: name -> :class:`rotorabs.rotors.Rotor`, see
    :data:`ROTORS`), the study datasets (``datasets``: name -> :class:`xarray.Dataset`, see
    :data:`DATASETS`), the report tables (``tables``: dicts with ``number`` and ``csv``; Tables 5-5
    and E-1 give the RCAS frequencies) and the thesis claims. Evidence that no study computes yet
    says which study is to add which variable.
    """
    bo105, afdd, hart1 = (rotors[name] for name in ROTORS)
    radius = bo105.parameters["radius"]
    spring = datasets["s6_nonlinear_spring"]
    static = spring["constant_spring_static_displacement"]
    if static.attrs["units"] != radius.units:
        raise ValueError(f"static displacement in {static.attrs['units']}, rotor radius in {radius.units}")
    positions = []
    for a, x in zip(static["station"].values, static.values):
        tip = "past the tip" if (a * radius.value + x) > radius.value else "on the blade"
        positions.append(f"{x:.1f} {radius.units} at a = {a:g} ({tip})")
    prefix = "S5.constant_spring_static."
    quoted = _claims_with(thesis_claims, prefix)
    chapter_6 = thesis_claims.set_index("id").loc["S6.constant_spring.static"]
    return [
        {"where": "Section 5.8.1.2 vs Chapter 6",
         "statement": "constant-spring static deflections of about "
                      + ", ".join(f"{c.thesis_value} {c.unit} for {c.id.removeprefix(prefix)}"
                                  for c in quoted.itertuples()),
         "evidence": "static balance with the constant tuned spring (S6, nu_zeta = "
                     f"{float(spring['nu_zeta']):g}): " + "; ".join(positions)
                     + f" of R = {_rotor_value(bo105, 'radius')} (rotor file {bo105.name}); Chapter 6 quotes "
                       f"{chapter_6['thesis_value']} {chapter_6['unit']}"},
        {"where": "Table C-1",
         "statement": f"blade mass {_rotor_value(afdd, 'blade_mass')}, flap inertia "
                      f"{_rotor_value(afdd, 'flap_inertia')}, Lock number {_rotor_value(afdd, 'lock_number')}",
         "evidence": _computed(datasets, "s3_baseline", "uniform_blade_flap_inertia", "S3",
                               "a uniform blade of that mass from e to R has a flap inertia of")},
        {"where": "Tables C-4, C-5",
         "statement": f"HART I blade mass {_rotor_value(hart1, 'blade_mass')}",
         "evidence": _computed(datasets, "s5_table_5-5", "blade_mass_integral", "S5",
                               "the integral of the Table C-5 mass distribution from r = 0 to R is")},
        {"where": "Table 5-4",
         "statement": f"HART I tail-rotor thrust {_quoted(thesis_claims, 'S5.table5-4.T_tr')} with the shaft tilt "
                      f"alpha_s {_quoted(thesis_claims, 'S5.table5-4.alpha_s')}",
         "evidence": _tail_thrust_bound(datasets["s5_hart1_tail_counterexample"])},
        {"where": "Table 5-4 (collective)",
         "statement": f"HART I collective theta_75 {_quoted(thesis_claims, 'S5.table5-4.theta_75')} with the cyclic "
                      f"theta_1s {_quoted(thesis_claims, 'S5.table5-4.theta_1s')} and the shaft tilts alpha_s "
                      f"{_quoted(thesis_claims, 'S5.table5-4.alpha_s')}, phi_s "
                      f"{_quoted(thesis_claims, 'S5.table5-4.phi_s')}",
         "evidence": _collective_bound(datasets["s5_hart1_collective_counterexample"])},
        {"where": "Tables 5-5, E-1",
         "statement": "RCAS first lag frequency",
         "evidence": f"{_rcas_lag1(tables, '5-5')} in Table 5-5, {_rcas_lag1(tables, 'E-1')} in Table E-1"},
    ]


# ---------------------------------------------------------------- human column headers
_GREEK = ("alpha", "beta", "gamma", "delta", "zeta", "eta", "theta", "lambda", "mu", "nu", "xi", "rho", "sigma",
          "psi", "omega")
_SYMBOL = re.compile(rf"^([a-z]|{'|'.join(_GREEK)})(_[A-Za-z0-9]+)?$")
"""A whole name that is a symbol of the thesis' notation (``a``, ``c_a``, ``zeta_a``, ``alpha_m``): kept as it is."""
_ABBREVIATED = {"nu": "nu_zeta"}
"""Symbols abbreviated in column names (``computed_percent_nu0.7000_...``: the lag frequency nu_zeta)."""
_ACRONYMS = {"rcas": "RCAS", "rpm": "RPM"}
_BOUND = r"(?=_|$)"
_QUALIFIERS = (
    (re.compile(r"_thesis_chapter_(\w+?)" + _BOUND), lambda m: f"Chapter {m[1]}"),
    (re.compile(r"_(\d+(?:\.\d+)?)_(\d+(?:\.\d+)?)_rpm" + _BOUND), lambda m: f"{m[1]}–{m[2]} RPM"),
    (re.compile(r"_([a-z]+\d?)(\d+(?:\.\d+)?)" + _BOUND), lambda m: f"{_ABBREVIATED.get(m[1], m[1])} = {m[2]}"),
)
"""Name parts that qualify a column (the case or variant it holds), with their text."""
_UNITS = (("_percent_c", "% chord"), ("_percent", "%"), ("_points", "percentage points"), ("_hz", "Hz"),
          ("_per_rev", "/rev"), ("_per_s", "1/s"))
"""Name parts that give a column's unit, with their text (the first found applies)."""


def _words(text: str) -> str:
    """Underscore-separated words as text, a Greek letter joined to the subscript after it (``nu_zeta``)."""
    tokens = [t for t in text.split("_") if t]
    words = []
    while tokens:
        token = tokens.pop(0)
        if token in _GREEK and tokens:
            token = f"{token}_{tokens.pop(0)}"
        words.append(_ACRONYMS.get(token, token))
    return " ".join(words)


def _qualifiers(name: str) -> tuple[str, list[str]]:
    """``name`` without its :data:`_QUALIFIERS` parts, and their texts in the order of the name (a part
    an earlier pattern took is not matched again)."""
    spans = []
    for pattern, text in _QUALIFIERS:
        spans += [(m.start(), m.end(), text(m)) for m in pattern.finditer(name)
                  if not any(m.start() < end and start < m.end() for start, end, _ in spans)]
    spans.sort()
    ends = [0, *(end for _, end, _ in spans)]
    starts = [*(start for start, _, _ in spans), len(name)]
    return "".join(name[e:s] for e, s in zip(ends, starts)), [text for _, _, text in spans]


def _unit(name: str, percent: str) -> tuple[str, str, str]:
    """``name`` split at its first :data:`_UNITS` part: the words before it, the unit text (a ``%`` is
    ``percent``, or ``% critical`` for a damping) and the words after it (empty strings when it has none)."""
    for part, text in _UNITS:
        match = re.search(re.escape(part) + _BOUND, name)
        if match:
            before = _words(name[:match.start()])
            if text == "%":
                text = "% critical" if "damping" in before.split() else percent
            return before, text, _words(name[match.end():])
    return _words(name), "", ""


def header(name: str, percent: str = "%") -> str:
    """Human header of a table column named by the table writers' convention
    ``<what>_<unit>[_<variant>...]``: ``<what> (<unit>), <variant>, ...``.

    ``computed_percent_nu0.7000_thesis_chapter_2`` -> ``computed (% critical), nu_zeta = 0.7000, Chapter 2``
    (with ``percent="% critical"``, the unit of a percent in a lag-damping table; a ``damping`` percent is
    always % critical); ``min_decay_rate_620_872.5_rpm_per_s`` -> ``min decay rate (1/s), 620–872.5 RPM``;
    a symbol (``zeta_a``) stays as it is.
    """
    if _SYMBOL.match(name):
        return name
    rest, qualifiers = _qualifiers(f"_{name}")
    what, unit, variant = _unit(rest, percent)
    head = " ".join(filter(None, [what, f"({unit})" if unit else ""]))
    return ", ".join(filter(None, [head, *qualifiers, variant]))


# ---------------------------------------------------------------- compact parameters
_LONG_LIST = 6
"""Lists longer than this show as ``n values from x to y``."""


def _number(value) -> str:
    """A parameter value as short text: floats to 4 significant digits."""
    return f"{value:.4g}" if isinstance(value, float) else str(value)


def _is_grid(value) -> bool:
    """Whether a parameter is a grid of the configuration, ``{start, stop, num[, spacing]}``."""
    return isinstance(value, dict) and {"start", "stop", "num"} <= set(value)


def parameter_text(value) -> str:
    """A parameter value as short text: a grid (:func:`_is_grid`) and a list longer than :data:`_LONG_LIST`
    as ``n values from x to y``, a shorter list in full."""
    if _is_grid(value):
        spacing = f" ({value['spacing']})" if "spacing" in value else ""
        return f"{value['num']} values from {_number(value['start'])} to {_number(value['stop'])}{spacing}"
    if isinstance(value, list | tuple):
        if len(value) > _LONG_LIST:
            return f"{len(value)} values from {_number(value[0])} to {_number(value[-1])}"
        return ", ".join(_number(v) for v in value)
    return _number(value)


def flatten(parameters: dict, prefix: str = "") -> list[tuple[str, str]]:
    """Nested parameters as ``(dotted key, short text)`` rows (:func:`parameter_text`), grids kept whole."""
    rows = []
    for key, value in parameters.items():
        name = f"{prefix}{key}"
        if isinstance(value, dict) and not _is_grid(value):
            rows += flatten(value, f"{name}.")
        else:
            rows.append((name, parameter_text(value)))
    return rows


def changed_parameters(context: dict, default: dict | None) -> list[tuple[str, str]] | None:
    """The study parameters of a figure that differ from the default configuration's, as ``(dotted key,
    "value (default: value)")`` rows (:func:`flatten`); None when no default is known, an empty list when
    the figure was made with the defaults."""
    if default is None:
        return None
    defaults = dict(flatten(default))
    return [(key, f"{value} (default: {defaults.get(key, 'not set')})") for key, value in flatten(context)
            if defaults.get(key) != value]


# ---------------------------------------------------------------- figures, tables and the claims they support
_DRAWING_KEYS = ("kind", "title", "ylabel", "quantity", "marks", "variable", "fmax")
"""Keys of a ``FIGURES`` spec that say how to draw (panel kind, axis text, curve, markers, axis range), not
which case the figure shows; the figure's parameter table leaves them out."""
_REFERENCE = re.compile(r"\b(?:(Fig)s?\.?|Tables?)\s*([0-9A-Z]+-\d+)[a-z]?")
"""A figure or table named in a claim's ``where`` (``Fig 4-17b``, ``Table 5-3``; a panel letter belongs to it)."""
_THESIS_NUMBER = re.compile(r"^[0-9A-Z]+-\d+$")


def _cell(value) -> str:
    """A scorecard value as text (empty for a missing value, floats to 6 significant digits)."""
    if value is None or (isinstance(value, float) and pd.isna(value)):
        return ""
    return f"{value:.6g}" if isinstance(value, float) else str(value)


def _is_number(text: str) -> bool:
    """Whether a table cell's text is a number (the page aligns numbers right)."""
    try:
        float(text)
    except ValueError:
        return False
    return True


def _png_size(path) -> tuple[int, int]:
    """Width and height of a PNG file from its header (the page reserves the space of lazy images)."""
    with open(path, "rb") as f:
        head = f.read(24)
    if head[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(f"{path}: not a PNG file")
    return struct.unpack(">II", head[16:24])


def _claim_rows(card: pd.DataFrame, anchors: dict, pages: set) -> list[dict]:
    """The scorecard as dicts of text (the templates' claim rows), each with its chapter, its chapter's page
    (``None`` when the chapter has none) and its ``where`` as parts linked to the report's figures and tables
    (:func:`_where`)."""
    rows = []
    for claim in card.to_dict("records"):
        row = {k: _cell(v) for k, v in claim.items()}
        row["page_chapter"] = report_pages.chapter_of_study(row["study"])
        page = report_pages.page_of(row["page_chapter"])
        rows.append({**row, "page": page if page in pages else None, "where": _where(row["chapter"], anchors)})
    return rows


def _references(where: str) -> list[tuple[re.Match, str]]:
    """The figures and tables a claim's ``where`` names: each match with its key (``fig_4-17``, ``table_5-3``)."""
    return [(m, f"{'fig' if m[1] else 'table'}_{m[2]}") for m in _REFERENCE.finditer(where)]


def _supported(rows: list[dict], key: str) -> dict:
    """The claim rows whose ``where`` (the scorecard's ``chapter`` column) names the figure or table ``key``
    (:func:`_references`), and their status bar: ``{claims, claim_bar}``."""
    named = [r for r in rows if key in {k for _, k in _references(r["chapter"])}]
    return {"claims": named, "claim_bar": claims_bar(named)}


def _where(where: str, anchors: dict) -> list[dict]:
    """A claim's ``where`` as parts ``{text, href}``: a figure or table the report shows links to it
    (``anchors``: key -> href), the rest has ``href`` ``None``."""
    parts, last = [], 0
    for match, key in _references(where):
        if key in anchors:
            parts += [{"text": where[last:match.start()], "href": None}, {"text": match[0], "href": anchors[key]}]
            last = match.end()
    return [p for p in [*parts, {"text": where[last:], "href": None}] if p["text"]]


def _relative(path, out_dir: Path) -> str:
    """``path`` relative to the pages' directory ``out_dir``, with forward slashes (an HTML link)."""
    return Path(os.path.relpath(Path(path).resolve(), out_dir.resolve())).as_posix()


def _figure_view(fig: dict, titles: dict, out_dir: Path, claims: list[dict]) -> dict:
    """What the chapter page shows of one figure: its image (relative path, size) and, for each input scenario
    that draws it too (``fig["scenarios"]``: name -> PNG), that scenario's image beside it; the thesis caption
    (or its spec's title, for a figure the thesis does not have), the case parameters of its family module's
    ``FIGURES`` spec, the claims naming it and its datasets."""
    spec = getattr(importlib.import_module(fig["module"]), "FIGURES", {}).get(fig["number"], {})
    width, height = _png_size(fig["png"])
    caption = titles.get(fig["number"]) or " ".join(str(spec.get("title", "")).split())
    scenario_views = [{"name": name, "src": _relative(png, out_dir), **dict(zip(("width", "height"), _png_size(png)))}
                      for name, png in sorted(fig.get("scenarios", {}).items())]
    return {"number": fig["number"], "anchor": f"fig_{fig['number']}", "family": fig.get("family", ""),
            "src": _relative(fig["png"], out_dir), "scenarios": scenario_views,
            "width": width, "height": height, "caption": caption, "thesis": fig["number"] in titles,
            "case": [(k, parameter_text(v)) for k, v in spec.items() if k not in _DRAWING_KEYS],
            "changed": changed_parameters(fig.get("context", {}), fig.get("default_context")),
            **_supported(claims, f"fig_{fig['number']}"), "dataset": fig["dataset"]}


def _table_view(tab: dict, anchor: str, claims: list[dict]) -> dict:
    """What the chapter page shows of one table: its caption, human headers, the cells as written (each with
    whether it is a number), the claims naming it and its dataset."""
    frame = pd.read_csv(tab["csv"], dtype=str, keep_default_na=False)
    percent = "% critical" if re.search(r"% critical|damping", tab["caption"]) else "%"  # a lag-damping table
    return {"number": tab["number"], "anchor": anchor, "caption": tab["caption"],
            "headers": [header(c, percent) for c in frame.columns],
            "rows": [[(cell, _is_number(cell)) for cell in row] for row in frame.values.tolist()],
            **_supported(claims, f"table_{tab['number']}"), "dataset": tab["dataset"]}


def _table_key(tab: dict):
    """Thesis tables in thesis order, then the named report tables by name."""
    number = tab["number"]
    return (0, thesis_order(number), "") if _THESIS_NUMBER.match(number) else (1, (), number)


def _parameter_blocks(figures: list[dict]) -> tuple[list[dict], dict]:
    """The distinct study parameters (``context``, :func:`flatten`) of a chapter's figures, each once:
    blocks ``{id, families, rows}`` and figure number -> its block id (figures without parameters have none)."""
    blocks, of_figure = {}, {}
    for fig in figures:
        rows = tuple(flatten(fig.get("context", {})))
        if rows:
            block = blocks.setdefault(rows, {"id": f"parameters_{len(blocks) + 1}", "families": [], "rows": rows})
            if fig.get("family") and fig["family"] not in block["families"]:
                block["families"].append(fig["family"])
            of_figure[fig["number"]] = block["id"]
    return list(blocks.values()), of_figure


# ---------------------------------------------------------------- status at a glance
def _bar(counts: dict) -> dict:
    """Status counts with their total and each status' share of the bar (percent of the total)."""
    total = sum(counts.values())
    return {"counts": counts, "total": total,
            "shares": {s: f"{100 * n / total:.3f}" if total else "0" for s, n in counts.items()}}


def study_bars(card: pd.DataFrame, pages: set) -> list[dict]:
    """Per study (and ``all``): the status counts of :func:`summary` as a bar, with the study's chapter page
    (``None`` when its chapter has none)."""
    table = summary(card)
    bars = []
    for study, row in table.iterrows():
        page = None if study == "all" else report_pages.page_of(report_pages.chapter_of_study(study))
        bars.append({"study": study, "page": page if page in pages else None,
                     **_bar({s: int(row[s]) for s in STATUSES})})
    return bars


def claims_bar(rows: list[dict]) -> dict:
    """The status counts of some claim rows as a bar."""
    return _bar({s: sum(r["status"] == s for r in rows) for s in STATUSES})


# ---------------------------------------------------------------- pages
@functools.cache
def _environment() -> jinja2.Environment:
    """The Jinja2 environment of the report templates (package data ``rotorabs/templates``), autoescaped."""
    env = jinja2.Environment(loader=jinja2.PackageLoader("rotorabs", "templates"), autoescape=True,
                             undefined=jinja2.StrictUndefined, trim_blocks=True, lstrip_blocks=True)
    env.filters["status_class"] = lambda status: str(status).replace(" ", "-")
    return env


def _navigation(chapters: list[str]) -> list[dict]:
    """The navigation bar of every page: ``{label, title, href}``."""
    items = [{"label": "Overview", "title": "Scorecard at a glance and chapters", "href": report_pages.INDEX}]
    items += [{"label": report_pages.chapter_label(c, short=True), "href": report_pages.page_of(c),
               "title": f"{report_pages.chapter_label(c)}: {report_pages.CHAPTER_TITLES.get(c, '')}"}
              for c in chapters]
    items += [{"label": "Claims", "title": "Every thesis claim, filterable", "href": report_pages.CLAIMS},
              {"label": "Inconsistencies", "title": "Known inconsistencies of the thesis",
               "href": f"{report_pages.INDEX}#inconsistencies"}]
    return items


def _chapter(chapter: str, figures: list[dict], tables: list[dict], claims: list[dict], titles: dict,
             out_dir: Path) -> dict:
    """The template context of one chapter page (its figures, tables and claims)."""
    mine = sorted((f for f in figures if report_pages.chapter_of(f["number"]) == chapter),
                  key=lambda f: thesis_order(f["number"]))
    blocks, block_of = _parameter_blocks(mine)
    views = [{**_figure_view(f, titles, out_dir, claims), "parameters": block_of.get(f["number"])} for f in mine]
    ordered = sorted((t for t in tables if report_pages.chapter_of(t["number"]) == chapter), key=_table_key)
    table_views = [_table_view(t, a, claims) for t, a in zip(ordered, _table_anchors(ordered))]
    own = [r for r in claims if r["page_chapter"] == chapter]
    return {"chapter": chapter, "label": report_pages.chapter_label(chapter),
            "title": report_pages.CHAPTER_TITLES.get(chapter, ""), "page": report_pages.page_of(chapter),
            "studies": sorted({r["study"] for r in own}), "figures": views, "tables": table_views,
            "parameter_blocks": blocks,
            "claims": own, "bar": claims_bar(own)}


def _table_anchors(tables: list[dict]) -> list[str]:
    """Anchors of a page's tables: ``table_<number>``, ``table_<number>_<k>`` for the k-th table of a number
    shown again (Table 5-3 has a rigid and an elastic part)."""
    seen, anchors = {}, []
    for tab in tables:
        seen[tab["number"]] = seen.get(tab["number"], 0) + 1
        k = seen[tab["number"]]
        anchors.append(f"table_{tab['number']}" if k == 1 else f"table_{tab['number']}_{k}")
    return anchors


def _anchors(figures: list[dict], tables: list[dict]) -> dict:
    """Where the chapter pages show each figure and (the first table of) each table number:
    ``fig_<n>`` / ``table_<n>`` -> ``<page>#<anchor>``."""
    return {f"{kind}_{item['number']}": f"{report_pages.page_of(report_pages.chapter_of(item['number']))}"
                                        f"#{kind}_{item['number']}"
            for kind, items in (("fig", figures), ("table", tables)) for item in items}


def _scenario_counts_view(counts: pd.DataFrame) -> dict:
    """The index's table of :func:`scenario_counts_frame`: column groups (``As stated``, each scenario, the
    totals) with the statuses under them, and the rows."""
    groups, columns = [], []
    for name in counts.columns[1:]:
        if name.startswith("stated_"):
            label, status = "As stated", name.removeprefix("stated_")
        elif name.startswith("reproduced_") or name == "total":  # both scenarios together
            label, status = "Claims", name
        else:
            scenario, _, status = name.partition("_")
            label = f"{scenario.capitalize()} scenario"
        if not groups or groups[-1][0] != label:
            groups.append([label, 0])
        groups[-1][1] += 1
        columns.append(status.replace("_", " "))
    return {"groups": groups, "columns": [header(counts.columns[0]), *columns],
            "rows": [[_cell(v) for v in row] for row in counts.itertuples(index=False)]}


def render(figures: list[dict], tables: list[dict], card: pd.DataFrame, captions: pd.DataFrame,
           problems: list[dict], version: str, out_dir, scenario_counts: pd.DataFrame | None = None) -> dict[str, str]:
    """The report pages, file name (:func:`rotorabs.report_pages.pages`) -> HTML.

    ``figures``: dicts ``{number, module, png, dataset, context}`` (``family`` and ``scenarios``, input
    scenario name -> its PNG of the figure, optional; ``context``: the study parameters behind the figure;
    ``png`` referenced relative to ``out_dir``, the pages' directory);
    ``tables``: dicts ``{number, caption, csv, dataset}`` (``number`` a thesis table number or a name
    starting with its study, ``s3_...``).
    """
    out_dir = Path(out_dir)
    figure_captions = captions[captions["kind"] == "figure"]
    titles = dict(zip(figure_captions["number"], figure_captions["caption"]))
    chapter_list = report_pages.chapters(figures, tables)
    pages = {report_pages.page_of(c) for c in chapter_list}
    claims = _claim_rows(card, _anchors(figures, tables), pages)
    chapters = [_chapter(c, figures, tables, claims, titles, out_dir) for c in chapter_list]
    env = _environment()
    common = {"navigation": _navigation(chapter_list), "version": version}
    html = {report_pages.INDEX: env.get_template("index.html").render(
        **common, current=report_pages.INDEX, bars=study_bars(card, pages),
        chapters=chapters, problems=problems, statuses=STATUSES,
        scenario_counts=None if scenario_counts is None else _scenario_counts_view(scenario_counts))}
    for ch in chapters:
        html[ch["page"]] = env.get_template("chapter.html").render(**common, current=ch["page"], ch=ch,
                                                                    statuses=STATUSES)
    html[report_pages.CLAIMS] = env.get_template("claims.html").render(
        **common, current=report_pages.CLAIMS, claims=claims, statuses=STATUSES,
        studies=sorted({r["study"] for r in claims}))
    return html


def scorecard_frame(thesis_claims, **claims) -> pd.DataFrame:
    """:func:`scorecard` of the thesis claims (CSV path or DataFrame) and one claims table per study,
    passed by study name (``S2=...``; CSV path or DataFrame)."""
    return scorecard({s: c if isinstance(c, pd.DataFrame) else pd.read_csv(c) for s, c in claims.items()},
                     load_thesis_claims(thesis_claims))


EVIDENCE_PREFIX = "evidence_"
"""Prefix of the scenario scorecard's inputs that are explained entries' datasets (variable ``status`` over
``claim``), e.g. ``evidence_0``."""


def _evidence(explained, inputs: dict) -> dict:
    """Claim id -> the status the explained entries' datasets (``inputs`` named :data:`EVIDENCE_PREFIX` ...,
    Datasets or netCDF paths) computed for each claim an entry names; a named claim no dataset has raises."""
    shown = {}
    for ds in inputs.values():
        ds = ds if isinstance(ds, xr.Dataset) else xr.open_dataset(ds)
        shown.update(zip(ds["claim"].values.astype(str), ds["status"].values.astype(str)))
    named = {cid for entry in explained for cid in entry["claims"]}
    missing = sorted(named - shown.keys())
    if missing:
        raise KeyError(f"explained claims {missing} are in none of the evidence datasets")
    return {cid: shown[cid] for cid in named}


CROSS_VALIDATION_PREFIX = "cross_validation_"
"""Prefix of the scenario scorecard's inputs that are identified inputs' cross-validation datasets, by the
input's index in the scenario file (``cross_validation_3``)."""


def _cross_validation(spec, inputs: dict) -> dict:
    """Claim id -> its cross-validation status (:data:`rotorabs.scenarios.REPRODUCED_ON_CROSS_VALIDATION` or
    :data:`rotorabs.scenarios.DIFFERS_ON_CROSS_VALIDATION`) for every claim an identified input with a
    ``cross_validation`` dataset (``inputs`` named :data:`CROSS_VALIDATION_PREFIX` ``<index>``, Datasets or
    netCDF paths) was fitted to. That dataset must hold each of them as a validation claim (its fit has not
    seen them), else ``ValueError``."""
    out = {}
    for i, entry in enumerate(spec):
        if "cross_validation" not in entry:
            continue
        ds = inputs[f"{CROSS_VALIDATION_PREFIX}{i}"]
        ds = ds if isinstance(ds, xr.Dataset) else xr.open_dataset(ds)
        role = dict(zip(ds["claim"].values.astype(str), ds["role"].values.astype(str)))
        status = dict(zip(ds["claim"].values.astype(str), ds["status"].values.astype(str)))
        unseen = [cid for cid in entry["fitted"] if role.get(cid) != "validation"]
        if unseen:
            raise ValueError(f"{entry['cross_validation']['dataset']} does not test {unseen}, which {entry['key']} "
                             "was fitted to: it is not the complementary split")
        out.update({cid: scenarios.REPRODUCED_ON_CROSS_VALIDATION
                    if status[cid] == scenarios.REPRODUCED_ON_VALIDATION else scenarios.DIFFERS_ON_CROSS_VALIDATION
                    for cid in entry["fitted"]})
    return out


def scenario_scorecard_frame(thesis_claims, scenario_file, scenario: str = "reconciled", **inputs) -> pd.DataFrame:
    """Every thesis claim as stated and in the input scenario ``scenario`` (:mod:`rotorabs.scenarios`).

    ``inputs``: the stated run's claims tables by study (``S2=...``), the scenario's as ``<scenario>_<study>``
    (CSV paths or DataFrames), the datasets of the scenario file's explained entries as ``evidence_<i>``
    (:data:`EVIDENCE_PREFIX`) and its identified inputs' cross-validation datasets as
    ``cross_validation_<i>`` (:data:`CROSS_VALIDATION_PREFIX`); ``scenario_file``: the scenario file, whose
    identified inputs name the claims they were fitted to and validated on. Per claim: the stated value and
    status (reproduced, differs, not covered), the scenario's value and status
    (:func:`rotorabs.scenarios.status_in`: fitted, reproduced on validation, reproduced, the status an evidence
    dataset computed, differs, not covered), for a fitted claim its ``cross_validation_status`` (reproduced or
    differs on cross-validation, empty otherwise), the identified input or evidence behind it and the
    scenario's note (the reason).
    """
    thesis = load_thesis_claims(thesis_claims)
    prefix = f"{scenario}_"
    evidence = {k: v for k, v in inputs.items() if k.startswith(EVIDENCE_PREFIX)}
    crossed = {k: v for k, v in inputs.items() if k.startswith(CROSS_VALIDATION_PREFIX)}
    claims = {k: v for k, v in inputs.items() if k not in evidence and k not in crossed}
    stated = scorecard_frame(thesis, **{k: v for k, v in claims.items() if not k.startswith(prefix)})
    theirs = scorecard_frame(thesis, **{k.removeprefix(prefix): v for k, v in claims.items() if k.startswith(prefix)})
    spec = scenarios.identified(scenario_file)
    explained = scenarios.explained(scenario_file)
    shown = _evidence(explained, evidence)
    role = {cid: f"{entry['key']} ({kind})" for entry in spec for kind in ("fitted", "validation")
            for cid in entry[kind]}
    role.update({cid: f"{entry['shown_by']} ({entry['dataset']})" for entry in explained for cid in entry["claims"]})
    out = stated[["id", "study", "quantity", "thesis_value", "unit"]].copy()
    out["stated_value"] = stated["computed_value"]
    out["stated_status"] = stated["status"]
    out[f"{scenario}_value"] = theirs["computed_value"]
    out[f"{scenario}_status"] = [scenarios.status_in(cid, status, spec, shown)
                                 for cid, status in zip(theirs["id"], theirs["status"])]
    cross = _cross_validation(spec, crossed)
    out["cross_validation_status"] = [cross.get(c, "") for c in out["id"]]
    out["identified_input"] = [role.get(c, "") for c in out["id"]]
    out["note"] = theirs["note"]
    return out


def scenario_counts_frame(thesis_claims, scenario_file, scenario: str = "reconciled", **inputs) -> pd.DataFrame:
    """Per study (and ``all``), the claims of :func:`scenario_scorecard_frame` by status as stated and in
    ``scenario`` (the statuses evidence datasets computed after the others), those reproduced as stated or
    on validation, those reproduced or explained by a computed counter-example, the fitted claims only the
    cross-validation fit reproduces, and those reproduced as stated, on validation or on cross-validation."""
    card = scenario_scorecard_frame(thesis_claims, scenario_file, scenario, **inputs)
    stated = pd.crosstab(card["study"], card["stated_status"]).reindex(columns=list(STATUSES), fill_value=0)
    known = [REPRODUCED, scenarios.REPRODUCED_ON_VALIDATION, scenarios.FITTED, DIFFERS, NOT_COVERED]
    shown = sorted(set(card[f"{scenario}_status"]) - set(known))
    theirs = pd.crosstab(card["study"], card[f"{scenario}_status"]).reindex(columns=known[:3] + shown + known[3:],
                                                                            fill_value=0)
    table = pd.concat([stated.add_prefix("stated_"), theirs.add_prefix(f"{scenario}_")], axis=1)
    table.columns = [c.replace(": ", "_").replace(" ", "_") for c in table.columns]
    status = card[f"{scenario}_status"]
    reproduced = (card["stated_status"] == REPRODUCED) | (status == scenarios.REPRODUCED_ON_VALIDATION)
    explained = status.str.startswith(scenarios.EXPLAINED)
    crossed = ~reproduced & (card["cross_validation_status"] == scenarios.REPRODUCED_ON_CROSS_VALIDATION)
    by_study = card.assign(reproduced=reproduced, accounted=reproduced | explained, crossed=crossed,
                           either=reproduced | crossed).groupby("study")
    table["reproduced_as_stated_or_on_validation"] = by_study["reproduced"].sum().astype(int)
    table["reproduced_or_explained"] = by_study["accounted"].sum().astype(int)
    # fitted claims that only the cross-validation fit reproduces: counted apart, not as validation
    table["reproduced_on_cross_validation_only"] = by_study["crossed"].sum().astype(int)
    table["reproduced_as_stated_on_validation_or_cross_validation"] = by_study["either"].sum().astype(int)
    table["total"] = card.groupby("study").size()
    table.loc["all"] = table.sum()
    return table.reset_index()


def build(figures: list[dict], tables: list[dict], claims: dict, thesis_claims, captions, rotors: dict,
          datasets: dict, html_path, csv_path=None, scenario_counts=None) -> pd.DataFrame:
    """Write the report's index page to ``html_path`` and its other pages beside it (the files of
    :func:`rotorabs.report_pages.pages`), and the claims scorecard to ``csv_path`` unless it is ``None``
    (the workflow writes it in its own job); return the scorecard.

    figures : dicts ``{number, module, png, dataset, context}`` (``family`` optional) as :func:`render`
        takes them; ``png`` a file the pages reference by its path relative to ``html_path``'s directory.
    tables : dicts ``{number, caption, csv, dataset}``, among them every number of :data:`TABLES`.
    claims : study name -> its claims table (CSV path or DataFrame, columns of
        :data:`rotorabs.claims.COLUMNS`).
    thesis_claims : the thesis claims (CSV path or DataFrame, :func:`rotorabs.claims.load_thesis_claims`).
    captions : the thesis captions (CSV path or DataFrame with ``kind, number, caption``).
    rotors : rotor name -> rotor file path, its mapping or a :class:`rotorabs.rotors.Rotor`, for every
        name of :data:`ROTORS`.
    datasets : dataset name -> netCDF path or :class:`xarray.Dataset`, for every name of :data:`DATASETS`
        (other names are not opened).
    scenario_counts : the claims by status as stated and in the reconciled scenario
        (:func:`scenario_counts_frame`; CSV path or DataFrame), shown on the index; ``None``: none.

    Reads nothing it is not given; a missing rotor, dataset or table raises ``KeyError`` naming it.
    """
    from rotorabs import __version__

    given_tables = {t["number"] for t in tables}
    missing = ([n for n in ROTORS if n not in rotors] + [n for n in DATASETS if n not in datasets]
               + [f"table {n}" for n in TABLES if n not in given_tables])
    if missing:
        raise KeyError(f"report inputs missing: {', '.join(missing)}")
    if Path(html_path).name != report_pages.INDEX:
        raise ValueError(f"the report's index is {report_pages.INDEX} (its pages link to it), not {html_path}")
    thesis = load_thesis_claims(thesis_claims)
    card = scorecard_frame(thesis, **claims)
    loaded = {n: d if isinstance(d, xr.Dataset) else open_dataset(d) for n, d in datasets.items() if n in DATASETS}
    problems = inconsistencies({n: rotor_files.load(rotors[n]) for n in ROTORS}, loaded, tables, thesis)
    frame = captions if isinstance(captions, pd.DataFrame) else pd.read_csv(captions)
    if csv_path is not None:
        write_text(card.to_csv(index=False), csv_path)
    out_dir = Path(html_path).parent
    counts = scenario_counts if scenario_counts is None or isinstance(scenario_counts, pd.DataFrame) \
        else pd.read_csv(scenario_counts)
    for name, text in render(figures, tables, card, frame, problems, __version__, out_dir, counts).items():
        write_text(text, html_path if name == report_pages.INDEX else out_dir / name)
    return card
