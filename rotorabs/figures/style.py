"""Shared figure styling, lookup and saving, used by every figure family module.

Importing this module selects the Agg backend and sets the rcParams all figures share. Lengths
and sizes here are matplotlib's (inches, points); figure data keep the units of their datasets.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib
import numpy as np

from rotorabs.datasets import atomic_path

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

plt.rcParams.update(
    {
        "figure.dpi": 150,  # = the PNG dpi: the layout's text metrics are reused by the PNG render (14 % faster)
        "savefig.dpi": 150,
        "font.size": 9,
        "axes.grid": True,
        "grid.alpha": 0.3,
        "legend.fontsize": 8,
        # Type-3 fonts: the same DejaVu glyph outlines as TrueType embedding, written in half the
        # time (no TrueType subsetting); see docs/figures.md for the measurements
        "pdf.fonttype": 3,
        "svg.hashsalt": "rotorabs",
    }
)

A_ZETA_CASES = [(a, z) for z in (0.3, 0.5, 0.7) for a in (0.3, 0.5, 0.7)]
"""``(a, zeta_a)`` of the thesis' nine-case figure series (Chapters 2, 4, 5): ``zeta_a`` outer, ``a`` inner."""

PNG_COLOURS = 256
"""Palette size of the PNGs. The figures are line and bar plots in a few dozen colours plus their
antialiasing shades: a 256-colour palette keeps them (largest channel error measured in
docs/figures.md) and writes one byte per pixel instead of four, so the PNG is about 4 x smaller
and faster to compress than the RGBA image."""


def _write_png(fig, path, dpi):
    """The Agg rendering of ``fig`` at ``dpi`` as a palette PNG (no metadata: byte-deterministic)."""
    from PIL import Image

    original = fig.get_dpi()
    fig.set_dpi(dpi)
    try:
        fig.canvas.draw()
        rgba = np.asarray(fig.canvas.buffer_rgba())
    finally:
        fig.set_dpi(original)
    image = Image.fromarray(rgba).convert("RGB").quantize(PNG_COLOURS, method=Image.Quantize.FASTOCTREE)
    image.save(path, format="PNG")


def _write_pdf(fig, path, dpi):
    """Vector PDF (Type-3 fonts, rcParams above) without the dates and producer that change every run."""
    fig.savefig(path, format="pdf", dpi=dpi,
                metadata={"CreationDate": None, "ModDate": None, "Producer": None, "Creator": None})


_SAVE = {"png": _write_png, "pdf": _write_pdf}


def save_figure(fig, stem, formats=("png", "pdf"), dpi=150) -> list[Path]:
    """Write ``fig`` as ``<stem>.<ext>`` for each of ``formats`` (``"png"``, ``"pdf"``), then close it.

    Each file is written atomically (:func:`rotorabs.datasets.atomic_path`) and byte-deterministic:
    the same figure saved twice gives identical bytes. ``dpi`` (dots per inch) applies to the PNG.
    A suffix of ``stem`` naming one of ``formats`` is dropped (``fig_2-4.png`` and ``fig_2-4`` are the
    same stem). Returns the paths written, in the order of ``formats``.
    """
    unknown = set(formats) - set(_SAVE)
    if unknown:
        raise ValueError(f"unsupported figure formats {sorted(unknown)}; supported: {sorted(_SAVE)}")
    stem = Path(stem)
    if stem.suffix.lstrip(".") in formats:
        stem = stem.with_suffix("")
    paths = []
    try:
        for fmt in formats:
            path = stem.parent / f"{stem.name}.{fmt}"
            with atomic_path(path) as tmp:
                _SAVE[fmt](fig, tmp, dpi)
            paths.append(path)
    finally:
        plt.close(fig)
    return paths


def finish(fig, ax, title, title_size=9, legend=True):
    """The closing steps of a single-axis figure: legend (rcParams size), title line, tight layout; returns ``fig``."""
    if legend:
        ax.legend()
    ax.set_title(title, fontsize=title_size)
    fig.tight_layout()
    return fig


def figure_spec(figures: dict, number: str, module: str) -> dict:
    """The spec of figure ``number`` in ``figures`` (a family's ``FIGURES``); a KeyError names it otherwise."""
    try:
        return dict(figures[number])
    except KeyError:
        raise KeyError(f"figure {number!r} is not drawn by {module} (its figures: {', '.join(figures)})") from None


def panel_label(ax, text: str) -> None:
    """Thesis-style panel caption ``(a)``/``(b)`` over an axis."""
    ax.set_title(text, fontsize=9, loc="left")


def case_title(**values):
    """Parameter values as a LaTeX caption line, e.g. ``a = 0.7, zeta_a = 0.3``."""
    names = {"a": "a", "zeta_a": r"\zeta_a", "alpha_m": r"\alpha_m", "alpha_f": r"\alpha_f"}
    return ", ".join(f"${names[k]}$ = {v:g}" for k, v in values.items())


def series_colours(n):
    """``n`` viridis colours for a series of curves (e.g. one per ``alpha_m``): dark first, light last."""
    return plt.cm.viridis(np.linspace(0.0, 0.85, n))


def label_swaps(frequency, threshold=0.02):
    """Indices ``i`` where the labelled curve jumps between branches from point ``i-1`` to ``i``.

    ``threshold`` is in the unit of ``frequency`` (per rev for the nondimensional models).
    """
    return np.flatnonzero(np.abs(np.diff(frequency)) > threshold) + 1


def broken_at(values, swaps):
    """``values`` with NaN inserted before each swap index (so a line is not drawn across it)."""
    return np.insert(np.asarray(values, dtype=float), swaps, np.nan)
