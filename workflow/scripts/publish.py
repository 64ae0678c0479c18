"""Snakemake job: assemble results/publish/ (datasets, data dictionary, manifest, citation, archive)."""

from pathlib import Path

from rotorabs.jobs import start_log
from rotorabs.publish import publish_job

sm = snakemake  # noqa: F821  (injected by Snakemake)
start_log(sm.log[0])
publish_job(list(sm.input.datasets), list(sm.input.extras), Path(sm.output[-1]).parent,  # the archive's folder
            sm.params.metadata)
