"""Snakemake job: build a table (a DataFrame) from datasets and write CSV (and Markdown)."""

from rotorabs.jobs import start_log, write_table

sm = snakemake  # noqa: F821  (injected by Snakemake)
start_log(sm.log[0])
write_table(sm.params.function, dict(sm.input.items()), sm.output.csv, sm.output.get("md"),
            caption=sm.params.get("caption", ""), kwargs=sm.params.kwargs)
