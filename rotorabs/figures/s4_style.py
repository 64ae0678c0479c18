"""What the two Chapter 4 figure families share: their case order and the absorber colours."""

from __future__ import annotations

import matplotlib.pyplot as plt

from rotorabs.figures.style import A_ZETA_CASES

CASES = A_ZETA_CASES + [(1.0, z) for z in (0.3, 0.5, 0.7)]
"""``(a, zeta_a)`` of the twelve figures of each Chapter 4 series in thesis order: the nine
``a`` in {0.3, 0.5, 0.7} cases (``zeta_a`` outer), then the absorber at the tip (``a = 1``) per ``zeta_a``."""

COLOURS = {"radial": plt.cm.Blues, "chordwise": plt.cm.Reds}
"""Colour map of each absorber (radial blue, chordwise red)."""


def series(first: int) -> dict:
    """Thesis figure numbers ``4-<first>`` ... of one series -> ``{"a", "zeta_a"}``, in :data:`CASES` order."""
    return {f"4-{first + k}": {"a": a, "zeta_a": z} for k, (a, z) in enumerate(CASES)}
