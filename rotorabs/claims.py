"""Thesis claims: compare computed numbers with the thesis, one row per claim id.

The thesis' numbers are listed with stable ids in ``data/thesis_claims.csv``
(columns ``id, study, quantity, thesis_value, unit, where``). A study's claims
table has the columns of :data:`COLUMNS`; ``status`` is ``reproduced``,
``differs`` (the note says why) or ``not covered`` (the note says what is
missing).

Default tolerance: 5 % of the thesis value or half a unit of its last printed
digit, whichever is larger.
"""

from __future__ import annotations

from decimal import Decimal, InvalidOperation
from pathlib import Path

import numpy as np
import pandas as pd

COLUMNS = ["id", "thesis_value", "computed_value", "unit", "difference", "tolerance", "status", "note"]
REPRODUCED, DIFFERS, NOT_COVERED = "reproduced", "differs", "not covered"


def load_thesis_claims(claims) -> pd.DataFrame:
    """The thesis claims table, ``thesis_value`` kept as printed (string).

    ``claims``: the CSV path (``str`` or :class:`~pathlib.Path`), or an already loaded table
    (a DataFrame, returned as is). Every function taking ``thesis_claims`` goes through this, so
    a workflow job can pass the CSV path.
    """
    if isinstance(claims, pd.DataFrame):
        return claims
    return pd.read_csv(Path(claims), dtype={"thesis_value": str})


def default_tolerance(thesis_value: str) -> float:
    """5 % of the value or half a unit of its last printed digit, whichever is larger."""
    try:
        d = Decimal(str(thesis_value).strip())
    except InvalidOperation as err:
        raise ValueError(f"thesis value {thesis_value!r} is not a number") from err
    half_digit = 0.5 * 10.0 ** d.as_tuple().exponent
    return max(0.05 * abs(float(d)), half_digit)


def claim_row(claim_id: str, thesis_value, computed_value, unit: str, *, tolerance=None,
              note: str = "") -> dict:
    """One claims row; numeric claims get a difference and a status from the tolerance.

    A non-numeric thesis value (e.g. a case ``"0.3 0.5 0.01"``) is reproduced
    when the computed value prints the same.
    """
    thesis_text = str(thesis_value)
    try:
        thesis = float(thesis_text)
    except ValueError:
        status = REPRODUCED if str(computed_value) == thesis_text else DIFFERS
        return dict(id=claim_id, thesis_value=thesis_text, computed_value=str(computed_value), unit=unit,
                    difference="", tolerance="", status=status, note=note)
    tol = default_tolerance(thesis_text) if tolerance is None else float(tolerance)
    computed = float(computed_value)
    diff = computed - thesis
    status = REPRODUCED if abs(diff) <= tol + 1e-12 else DIFFERS
    return dict(id=claim_id, thesis_value=thesis_text, computed_value=significant(computed), unit=unit,
                difference=significant(diff), tolerance=significant(tol), status=status, note=note)


def significant(x: float) -> float:
    """Round to 4 significant digits for a table (claims, findings; the datasets keep full precision)."""
    return float(np.format_float_positional(x, precision=4, unique=False, fractional=False, trim="-"))


FINDINGS_COLUMNS = ["id", "statement", "value", "unit", "note"]
"""The columns of a findings table of the studies beyond the thesis."""


def findings_frame(rows, columns=FINDINGS_COLUMNS) -> pd.DataFrame:
    """A findings table from rows of ``columns`` (default ``id, statement, value, unit, note``; one of them
    ``value``), float values rounded by :func:`significant` (4 digits, as printed; the datasets keep full precision)."""
    frame = pd.DataFrame(rows, columns=list(columns))
    frame["value"] = [significant(v) if isinstance(v, float) else v for v in frame["value"]]
    return frame


def study_table(rows: list[dict], thesis_claims: pd.DataFrame, study: str) -> pd.DataFrame:
    """Every claim of ``study``: the computed rows, and ``not covered`` rows for the rest.

    Raises ``KeyError`` for a row whose id is not a claim of the study.
    """
    expected = thesis_claims[thesis_claims["study"] == study]
    known = set(expected["id"])
    unknown = [r["id"] for r in rows if r["id"] not in known]
    if unknown:
        raise KeyError(f"not claims of study {study}: {unknown}")
    by_id = {r["id"]: r for r in rows}
    out = [by_id.get(cid, not_covered_row(thesis_claims, cid, "not computed yet")) for cid in expected["id"]]
    return pd.DataFrame(out, columns=COLUMNS)


def not_covered_row(thesis_claims: pd.DataFrame, claim_id: str, note: str) -> dict:
    """A ``not covered`` row for a claim, the note saying what is missing."""
    claim = thesis_claims.set_index("id").loc[claim_id]
    return dict(id=claim_id, thesis_value=claim["thesis_value"], computed_value="", unit=claim["unit"],
                difference="", tolerance="", status=NOT_COVERED, note=note)


def thesis_value(thesis_claims: pd.DataFrame, claim_id: str) -> str:
    """The printed thesis value of one claim."""
    match = thesis_claims.loc[thesis_claims["id"] == claim_id, "thesis_value"]
    if match.empty:
        raise KeyError(claim_id)
    return match.iloc[0]
