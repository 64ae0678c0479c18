"""Snakemake job: a study's tables (DataFrames from its datasets) as CSV and Markdown."""

from rotorabs.jobs import start_log, write_tables

sm = snakemake  # noqa: F821  (injected by Snakemake)
start_log(sm.log[0])
write_tables(sm.params.tables, dict(sm.input.items()), list(sm.output))
