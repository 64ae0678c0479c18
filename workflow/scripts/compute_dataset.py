"""Snakemake job: call a rotorabs study function and write its dataset (netCDF4)."""

from rotorabs.jobs import compute_dataset, start_log

sm = snakemake  # noqa: F821  (injected by Snakemake)
start_log(sm.log[0])
compute_dataset(sm.params.function, sm.params.kwargs, dict(sm.input.items()), sm.output[0], title=sm.params.title,
                solver=sm.params.solver)
