"""All S5 claims in one table: structure and modes (part 1), trim, responses and loads (part 2)."""

from __future__ import annotations

import pandas as pd

from rotorabs.claims import load_thesis_claims, study_table
from rotorabs.studies import s5_modes, s5_response


def claims(table_5_5, table_5_3_elastic, table_5_6, bo105_trim, bo105_sweep, hart1_trim, hart1_sweep,
           thesis_claims) -> pd.DataFrame:
    """Every S5 claim, each row computed from the datasets: the rows of
    :func:`rotorabs.studies.s5_modes.claim_rows` (Tables 5-5, 5-3 elastic, 5-6, stiffness ratios,
    constant-spring deflection) and of :func:`rotorabs.studies.s5_response.claim_rows` (Tables 5-2,
    5-4, Section 5.8 percentages); ``not covered`` for a claim neither computes.
    ``thesis_claims``: the claims CSV path or frame."""
    thesis_claims = load_thesis_claims(thesis_claims)
    rows = (s5_modes.claim_rows(table_5_5, table_5_3_elastic, table_5_6, thesis_claims)
            + s5_response.claim_rows(bo105_trim, bo105_sweep, hart1_trim, hart1_sweep, thesis_claims))
    return study_table(rows, thesis_claims, "S5")
