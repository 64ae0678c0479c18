"""The figure job: draw a figure family's figures from its datasets into its folder.

Apart from :mod:`rotorabs.jobs` (which every job runs, compute jobs included), so that the code hash of a
compute job does not cover the figure code: editing the shared figure style reruns the figure jobs only.
"""

from __future__ import annotations

from pathlib import Path

from rotorabs.figures.style import save_figure
from rotorabs.jobs import load_inputs, resolve
from rotorabs.progress import Progress


def make_figures(module: str, numbers: list, inputs: dict, out_dir, formats=("png", "pdf"), dpi=150):
    """Draw figures ``numbers`` with ``<module>.draw(datasets, number)`` into ``out_dir`` as
    ``fig_<number>.<format>`` for each of ``formats``."""
    draw = resolve(f"{module}.draw")
    datasets = load_inputs(inputs)
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    progress = Progress(len(numbers), "figure")
    for number in numbers:
        save_figure(draw(datasets, number), out_dir / f"fig_{number}", formats=formats, dpi=dpi)
        progress.step(number)
