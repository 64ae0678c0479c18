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
        # titles at a fixed height (titlepad above the frame): no figure has tick labels on top, and the
        # automatic placement measures every x tick label again (a quarter of a four-panel figure's draw)
        "axes.titley": 1.0,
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


_POOL = {}
"""Figures of :func:`subplots` by their layout arguments: one per layout in a process, handed out again."""


def subplots(nrows=1, ncols=1, **kwargs):
    """``plt.subplots(nrows, ncols, **kwargs)`` for a family's figures, drawn one after another: the figure of
    these arguments is built once per process and, once :func:`save_figure` has written it, handed out again
    emptied (:func:`_emptied`) instead of being closed; a new one is built while it is in use or after it was
    closed. The axes and their pools of tick artists are then not built again for every figure, about a third
    of drawing one. What a figure draws must not depend on the ones before it: ``tests/test_figures.py``
    checks that a figure drawn after others is byte for byte the one drawn on a fresh figure."""
    key = (nrows, ncols, repr(sorted(kwargs.items())))
    if key in _POOL and _POOL[key][0].get_label() != "in use" and plt.fignum_exists(_POOL[key][0].number):
        fig, axes = _POOL[key]
        _emptied(fig, axes)
    else:
        fig, axes = plt.subplots(nrows, ncols, **kwargs)
        _POOL[key] = fig, axes
    fig.set_label("in use")
    return fig, axes


def release_figures():
    """Close the figures :func:`subplots` keeps for reuse (e.g. at the end of a long interactive session)."""
    for fig, _ in _POOL.values():
        plt.close(fig)
    _POOL.clear()


def _emptied(fig, axes):
    """``fig`` as :func:`subplots` first made it with ``axes``: axes added since (twins) removed, every artist
    a figure added removed, titles, axis labels and the suptitle cleared, autoscaling on, data limits reset."""
    own = set(np.atleast_1d(axes).ravel())
    for ax in [ax for ax in fig.axes if ax not in own]:
        ax.remove()
    for ax in fig.axes:
        for artist in [*ax.lines, *ax.collections, *ax.patches, *ax.texts, *ax.images, *ax.tables, *ax.artists]:
            artist.remove()
        if ax.legend_ is not None:
            ax.legend_.remove()
        ax.containers.clear()  # bar containers: the legend would find their labels
        ax.set_prop_cycle(None)  # the colour cycle starts again
        rc = matplotlib.rcParams
        for loc in ("left", "center", "right"):
            ax.set_title("", loc=loc, fontsize=rc["axes.titlesize"], fontweight=rc["axes.titleweight"],
                         color=rc["axes.titlecolor"] if rc["axes.titlecolor"] != "auto" else rc["text.color"])
        for axis in (ax.xaxis, ax.yaxis):
            axis.set_label_text("", fontsize=rc["axes.labelsize"], fontweight=rc["axes.labelweight"],
                                color=rc["axes.labelcolor"])
        ax.set_xscale("linear")  # and with it the default tick locators and formatters (set_xticks replaces them)
        ax.set_yscale("linear")
        ax.relim()
        ax.set_autoscale_on(True)
    if fig._suptitle is not None:  # the Text artist (matplotlib exposes only its string)
        fig._suptitle.remove()
        fig._suptitle = None
    for artist in [*fig.texts, *fig.legends]:
        artist.remove()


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
        if any(fig is pooled for pooled, _ in _POOL.values()):
            fig.set_label("")  # free for the next figure of its layout
        else:
            plt.close(fig)
    return paths


def finish(fig, ax, title, title_size=9, legend=True):
    """The closing steps of a single-axis figure: legend (rcParams size), title line, :func:`layout`;
    returns ``fig``."""
    if legend:
        ax.legend()
    ax.set_title(title, fontsize=title_size)
    return layout(fig)


# ---------------------------------------------------------------- layout
EM_ADVANCE = 0.64
"""Advance of a digit, sign or point of DejaVu Sans (matplotlib's default font), in em: tick labels
are estimated as that many em per character (digits are 0.636 em, the minus sign 0.838 em)."""

LINE_HEIGHT = 1.3
"""Height of one text line, in em (glyph height plus leading)."""

POINT = 1.0 / 72.0
"""One typographic point, in inches."""


def _em(size):
    """One em of a font of ``size`` (points, or a name such as ``"medium"``), in inches."""
    from matplotlib.font_manager import FontProperties

    return FontProperties(size=size).get_size_in_points() * POINT


def _lines(text):
    return text.count("\n") + 1 if text else 0


def _tick_labels(axis):
    """The major tick labels ``axis`` would draw (formatted from its locator; nothing is rendered)."""
    lo, hi = sorted(axis.get_view_interval())
    locs = [v for v in axis.get_majorticklocs() if lo - 1e-9 * (hi - lo) <= v <= hi + 1e-9 * (hi - lo)]
    formatter = axis.get_major_formatter()
    labels = formatter.format_ticks(locs)
    offset = formatter.get_offset() if hasattr(formatter, "get_offset") else ""
    strip = str.maketrans("", "", "${}^\\")
    return [label.replace("mathdefault", "").translate(strip) for label in labels], offset


def _side_needs(ax):
    """Inches that the tick labels, axis labels and title of ``ax`` need outside its frame, per side."""
    rc = matplotlib.rcParams
    need = {"left": 0.0, "right": 0.0, "bottom": 0.0, "top": 0.0}
    for axis, name, sides in ((ax.yaxis, "ytick", ("left", "right")), (ax.xaxis, "xtick", ("bottom", "top"))):
        params = axis.get_tick_params()
        em = _em(params.get("labelsize", rc[f"{name}.labelsize"]))
        tick = (rc[f"{name}.major.size"] + rc[f"{name}.major.pad"]) * POINT
        labels, offset = _tick_labels(axis)
        widest = max((len(t) for t in labels), default=0) * EM_ADVANCE * em
        across = widest if axis is ax.yaxis else LINE_HEIGHT * em
        label_lines = _lines(axis.get_label_text())
        label = label_lines * LINE_HEIGHT * _em(axis.label.get_fontsize()) + axis.labelpad * POINT
        for side in sides:
            if params.get(f"label{side}", False):
                need[side] = tick + across + (label if axis.get_label_position() == side and label_lines else 0.0)
        if axis is ax.xaxis and (params.get("labelbottom") or params.get("labeltop")):  # end labels overhang
            need["left"], need["right"] = max(need["left"], widest / 2.0), max(need["right"], widest / 2.0)
        if offset:  # the scientific-notation offset drawn beyond the axis' end
            need["top" if axis is ax.yaxis else "right"] += LINE_HEIGHT * em
    # the centre title's own size; the left and right titles (no public artist) at the rcParams size
    sizes = {"left": rc["axes.titlesize"], "center": ax.title.get_fontsize(), "right": rc["axes.titlesize"]}
    title = max((_lines(ax.get_title(loc)) * LINE_HEIGHT * _em(size) for loc, size in sizes.items()), default=0.0)
    if title:
        need["top"] += title + rc["axes.titlepad"] * POINT
    return need


def layout(fig, pad=0.08):
    """Place the grid of axes of ``fig`` with margins just wide enough for their text, like
    ``fig.tight_layout()`` but from estimated text sizes instead of measured ones (a third of the time
    of drawing a figure: tight layout renders every tick label once more).

    The grid is the gridspec of ``fig``'s first axes; twin axes (``ax.twinx()``) add their labels on
    their side. Sizes: tick labels as :data:`EM_ADVANCE` em per character of their formatted text,
    text lines :data:`LINE_HEIGHT` em, ``pad`` inches around everything. Returns ``fig``.
    """
    grid = fig.axes[0].get_subplotspec().get_gridspec()
    nrows, ncols = grid.get_geometry()
    width, height = fig.get_size_inches()
    cells = {}
    for ax in fig.axes:
        spec = ax.get_subplotspec()
        if spec is None or spec.get_gridspec() is not grid:
            continue
        need = _side_needs(ax)
        key = (spec.rowspan.start, spec.colspan.start)
        cells[key] = {side: max(cells.get(key, {}).get(side, 0.0), value) for side, value in need.items()}
    rows = {side: [max((c[side] for (r, _), c in cells.items() if r == i), default=0.0) for i in range(nrows)]
            for side in ("top", "bottom")}
    cols = {side: [max((c[side] for (_, j), c in cells.items() if j == i), default=0.0) for i in range(ncols)]
            for side in ("left", "right")}
    top = rows["top"][0] + pad
    suptitle = fig.get_suptitle()
    if suptitle:
        sup = fig._suptitle  # the Text artist (matplotlib exposes only its string)
        top += (1.0 - sup.get_position()[1]) * height + _lines(suptitle) * LINE_HEIGHT * _em(sup.get_fontsize())
    left, right = cols["left"][0] + pad, cols["right"][-1] + pad
    bottom = rows["bottom"][-1] + pad
    wgap = max((cols["right"][i] + cols["left"][i + 1] for i in range(ncols - 1)), default=0.0) + 2 * pad
    hgap = max((rows["bottom"][i] + rows["top"][i + 1] for i in range(nrows - 1)), default=0.0) + 2 * pad
    axes_width = (width - left - right - (ncols - 1) * wgap) / ncols
    axes_height = (height - top - bottom - (nrows - 1) * hgap) / nrows
    fig.subplots_adjust(left=left / width, right=1.0 - right / width, bottom=bottom / height,
                        top=1.0 - top / height, wspace=wgap / axes_width, hspace=hgap / axes_height)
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
