"""Snakemake job: draw one figure family from its datasets into the family's folder."""

from rotorabs.figures.jobs import make_figures
from rotorabs.jobs import start_log

sm = snakemake  # noqa: F821  (injected by Snakemake)
start_log(sm.log[0])
make_figures(sm.params.module, sm.params.numbers, dict(sm.input.items()), sm.output[0], formats=sm.params.formats,
             dpi=sm.params.dpi)
