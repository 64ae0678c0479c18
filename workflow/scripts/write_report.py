"""Snakemake job: the reproduction report (HTML pages beside the index, rotorabs.report_pages.pages)."""

from rotorabs.jobs import start_log
from rotorabs.report import build

sm = snakemake  # noqa: F821  (injected by Snakemake)
start_log(sm.log[0])
build(sm.params.figures, sm.params.report_tables, sm.params.claims, sm.input.thesis_claims, sm.input.captions,
      sm.params.rotors, sm.params.datasets, sm.output.html,
      scenario_counts=sm.input.scenario_counts[0] if sm.input.scenario_counts else None)
