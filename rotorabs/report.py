"""The reproduction report: one self-contained HTML page (figures embedded, opens offline).

It shows every reproduced thesis figure and table in thesis order with its caption,
the parameters behind it and the dataset it came from; the claims scorecard (every
row of the thesis claims, ``not covered`` where no study computes it yet) with a
summary per study and status; and the known inconsistencies of the thesis with the
evidence the studies computed.

:func:`build` is the entry point: it is given every input (figure and table lists, claims
tables, captions, rotor files, datasets) and writes the page and the scorecard CSV. The report
computes no physics: every number on the page comes from a dataset, a table, a rotor file or
the thesis claims.
"""

from __future__ import annotations

import base64
import html
import importlib
import re
from pathlib import Path

import pandas as pd
import xarray as xr

from rotorabs import rotors as rotor_files
from rotorabs.claims import COLUMNS, NOT_COVERED, load_thesis_claims
from rotorabs.datasets import open_dataset, write_text

STATUSES = ("reproduced", "differs", NOT_COVERED)
ROTORS = ("bo105", "afdd", "hart1")
"""Rotor names :func:`build` needs in ``rotors`` (the inconsistency statements and evidence)."""
DATASETS = ("s6_nonlinear_spring", "s3_baseline", "s5_table_5-5")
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
        {"where": "Tables 5-5, E-1",
         "statement": "RCAS first lag frequency",
         "evidence": f"{_rcas_lag1(tables, '5-5')} in Table 5-5, {_rcas_lag1(tables, 'E-1')} in Table E-1"},
    ]


def _context(values: dict) -> str:
    """Study parameters behind a figure, ``key = value`` pairs."""
    return "; ".join(f"{k} = {v}" for k, v in values.items())


_DRAWING_KEYS = ("kind", "dataset", "title", "ylabel", "quantity", "marks")
"""Keys of a ``FIGURES`` spec that say how to draw (panel kind, dataset key, axis text, curve index,
markers), not which case the figure shows; the caption leaves them out."""


def _figure_caption(module, number: str, titles: dict) -> tuple[str, str]:
    """Thesis caption of figure ``number`` (``titles``: number -> caption) and the case parameters of
    its spec in the family module's ``FIGURES`` (without :data:`_DRAWING_KEYS`).

    ``module`` is the imported figure family (``rotorabs.figures.<family>``); Python caches the import,
    so the page pays the family modules' matplotlib import once (about 0.5 s), not per figure.
    """
    spec = {k: v for k, v in getattr(module, "FIGURES", {}).get(number, {}).items() if k not in _DRAWING_KEYS}
    params = ", ".join(f"{k} = {v:g}" if isinstance(v, int | float) else f"{k} = {v}" for k, v in spec.items())
    return titles.get(number, ""), params


def _image(path) -> str:
    """The figure's PNG file embedded as it is (a data URI: the page needs no other file).

    The page's size is the sum of the PNGs (base64 adds a third): the figure stage writes them
    at report size.
    """
    data = base64.b64encode(Path(path).read_bytes()).decode()
    return f'<img alt="{html.escape(Path(path).name)}" src="data:image/png;base64,{data}">'


_CSS = """
body { font-family: sans-serif; max-width: 1100px; margin: 2em auto; color: #222; }
h1 { font-size: 1.6em; } h2 { border-bottom: 1px solid #ccc; margin-top: 2em; }
figure { margin: 1.5em 0; } img { max-width: 100%; }
figcaption { font-size: 0.9em; color: #333; } .src { color: #666; font-family: monospace; font-size: 0.85em; }
table { border-collapse: collapse; font-size: 0.8em; margin: 0.8em 0; display: block; overflow-x: auto; }
nav a { margin-right: 1em; }
td, th { border: 1px solid #ccc; padding: 2px 6px; text-align: left; vertical-align: top; }
tr.reproduced td.status { background: #d9f2d9; } tr.differs td.status { background: #fde2c8; }
tr.not-covered td.status { background: #eee; }
"""


def _scorecard_html(card: pd.DataFrame) -> str:
    head = "".join(f"<th>{html.escape(c)}</th>" for c in card.columns)
    body = []
    for row in card.itertuples(index=False):
        cells = "".join(
            f'<td class="{c}">{html.escape("" if pd.isna(v) else str(v))}</td>' for c, v in zip(card.columns, row))
        body.append(f'<tr class="{str(row.status).replace(" ", "-")}">{cells}</tr>')
    return f"<table><tr>{head}</tr>{''.join(body)}</table>"


def render(figures: list[dict], tables: list[dict], card: pd.DataFrame, captions: pd.DataFrame,
           problems: list[dict], version: str) -> str:
    """The report page.

    ``figures``: dicts ``{number, module, png, dataset, context}`` (``context``: the study
    parameters behind the figure); ``tables``: dicts
    ``{number, caption, csv, dataset}`` (``number`` a thesis table number or a name).
    """
    parts = [f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>rotorabs reproduction report</title>"
             f"<style>{_CSS}</style></head><body>",
             "<h1>Reproduction of Byers (2006), <i>Helicopter Rotor Lag Damping Augmentation Based on a Radial "
             "Absorber and Coriolis Coupling</i></h1>",
             f"<p>Generated by rotorabs {html.escape(version)} from the datasets under <code>results/</code>. "
             "Every figure and table below is drawn from the dataset named under it.</p>",
             "<nav><a href='#summary'>Summary</a><a href='#figures'>Figures</a><a href='#tables'>Tables</a>"
             "<a href='#scorecard'>Claims scorecard</a><a href='#inconsistencies'>Known inconsistencies</a></nav>",
             "<h2 id='summary'>Claims scorecard: summary</h2>", summary(card).to_html(),
             "<h2 id='figures'>Figures</h2>"]
    figure_captions = captions[captions["kind"] == "figure"]
    titles = dict(zip(figure_captions["number"], figure_captions["caption"]))
    for fig in sorted(figures, key=lambda f: thesis_order(f["number"])):
        title, params = _figure_caption(importlib.import_module(fig["module"]), fig["number"], titles)
        parts.append(f"<figure id='fig_{fig['number']}'>{_image(fig['png'])}<figcaption><b>Figure "
                     f"{fig['number']}</b>: {html.escape(title)}" + (f" ({html.escape(params)})" if params else "")
                     + f"<br><span class='src'>study parameters: {html.escape(_context(fig.get('context', {})))}"
                     + f"<br>dataset: {html.escape(fig['dataset'])}</span></figcaption></figure>")
    parts.append("<h2 id='tables'>Tables</h2>")
    ordered = sorted(tables, key=lambda t: thesis_order(t["number"]) if re.match(r"^[0-9A-E]+-\d+$", t["number"])
                     else (98, 0, t["number"]))
    for i, tab in enumerate(ordered):
        frame = pd.read_csv(tab["csv"])
        parts.append(f"<h3 id='table_{tab['number']}_{i}'>{html.escape(tab['caption'])}</h3>"
                     + frame.to_html(index=False, na_rep="")
                     + f"<p class='src'>dataset: {html.escape(tab['dataset'])}</p>")
    parts.append("<h2 id='scorecard'>Claims scorecard</h2>" + _scorecard_html(card))
    parts.append("<h2 id='inconsistencies'>Known inconsistencies of the thesis</h2><table><tr><th>where</th>"
                 "<th>thesis</th>"
                 "<th>evidence</th></tr>" + "".join(
                     f"<tr><td>{html.escape(p['where'])}</td><td>{html.escape(p['statement'])}</td>"
                     f"<td>{html.escape(p['evidence'])}</td></tr>" for p in problems) + "</table>")
    parts.append("</body></html>")
    return "\n".join(parts)


def scorecard_frame(thesis_claims, **claims) -> pd.DataFrame:
    """:func:`scorecard` of the thesis claims (CSV path or DataFrame) and one claims table per study,
    passed by study name (``S2=...``; CSV path or DataFrame)."""
    return scorecard({s: c if isinstance(c, pd.DataFrame) else pd.read_csv(c) for s, c in claims.items()},
                     load_thesis_claims(thesis_claims))


def build(figures: list[dict], tables: list[dict], claims: dict, thesis_claims, captions, rotors: dict,
          datasets: dict, html_path, csv_path=None) -> pd.DataFrame:
    """Write the report page to ``html_path`` (and the claims scorecard to ``csv_path`` unless it is
    ``None``: the workflow writes it in its own job); return the scorecard.

    figures : dicts ``{number, module, png, dataset, context}`` as :func:`render` takes them; ``png`` a
        file the page embeds as it is.
    tables : dicts ``{number, caption, csv, dataset}``, among them every number of :data:`TABLES`.
    claims : study name -> its claims table (CSV path or DataFrame, columns of
        :data:`rotorabs.claims.COLUMNS`).
    thesis_claims : the thesis claims (CSV path or DataFrame, :func:`rotorabs.claims.load_thesis_claims`).
    captions : the thesis captions (CSV path or DataFrame with ``kind, number, caption``).
    rotors : rotor name -> rotor file path, its mapping or a :class:`rotorabs.rotors.Rotor`, for every
        name of :data:`ROTORS`.
    datasets : dataset name -> netCDF path or :class:`xarray.Dataset`, for every name of :data:`DATASETS`
        (other names are not opened).

    Reads nothing it is not given; a missing rotor, dataset or table raises ``KeyError`` naming it.
    """
    from rotorabs import __version__

    given_tables = {t["number"] for t in tables}
    missing = ([n for n in ROTORS if n not in rotors] + [n for n in DATASETS if n not in datasets]
               + [f"table {n}" for n in TABLES if n not in given_tables])
    if missing:
        raise KeyError(f"report inputs missing: {', '.join(missing)}")
    thesis = load_thesis_claims(thesis_claims)
    card = scorecard_frame(thesis, **claims)
    loaded = {n: d if isinstance(d, xr.Dataset) else open_dataset(d) for n, d in datasets.items() if n in DATASETS}
    problems = inconsistencies({n: rotor_files.load(rotors[n]) for n in ROTORS}, loaded, tables, thesis)
    frame = captions if isinstance(captions, pd.DataFrame) else pd.read_csv(captions)
    if csv_path is not None:
        write_text(card.to_csv(index=False), csv_path)
    write_text(render(figures, tables, card, frame, problems, __version__), html_path)
    return card
