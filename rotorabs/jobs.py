"""What a workflow job does, as plain functions: call a study, write its dataset or tables; the log every job
writes. (The figure job is :mod:`rotorabs.figures.jobs`, the publish job :func:`rotorabs.publish.publish_job`:
kept out of here, so that a compute job's code hash does not cover the figure or publishing code.)

The Snakemake scripts in ``workflow/scripts`` are thin: they pass ``snakemake.input``,
``snakemake.params`` and ``snakemake.output`` to these functions. Nothing here knows about
Snakemake, so the same calls work from Python. Inputs are loaded explicitly: a ``.nc`` input is
opened as an :class:`xarray.Dataset`; every other input (rotor files, the thesis claims table) is
passed to the called function as its path.
"""

from __future__ import annotations

import hashlib
import importlib
import logging
import signal
import sys
from pathlib import Path

import numpy as np
import xarray as xr

from rotorabs.datasets import finalize, open_dataset, write_netcdf, write_text
from rotorabs.failures import SolverFailure, describe

RANGE_KEYS = {"start", "stop", "num"}


def resolve(dotted: str):
    """The object named by ``package.module.name``."""
    module, _, name = dotted.rpartition(".")
    return getattr(importlib.import_module(module), name)


def expand_ranges(value):
    """Replace every ``{start, stop, num}`` mapping (optionally ``spacing: log``) by its array."""
    if isinstance(value, dict):
        if RANGE_KEYS <= set(value) <= RANGE_KEYS | {"spacing"}:
            space = np.geomspace if value.get("spacing") == "log" else np.linspace
            return space(value["start"], value["stop"], int(value["num"]))
        return {k: expand_ranges(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [expand_ranges(v) for v in value]
    return value


def load_inputs(inputs: dict) -> dict:
    """Workflow inputs as call arguments: ``.nc`` files opened as Datasets, other files as paths."""
    return {k: open_dataset(p) if Path(p).suffix == ".nc" else str(p) for k, p in inputs.items()}


def input_fingerprints(loaded: dict) -> dict:
    """What identifies each input (as :func:`load_inputs` returns them) in a dataset's provenance: an
    input dataset's own ``config_hash``, the SHA-256 of any other file (a rotor file, the claims table)."""
    return {key: value.attrs.get("config_hash", "") if isinstance(value, xr.Dataset)
            else hashlib.sha256(Path(value).read_bytes()).hexdigest() for key, value in sorted(loaded.items())}


def start_log(log_path) -> logging.Logger:
    """Log to the job's log file with timestamps, including the traceback of an uncaught exception;
    progress lines (:mod:`rotorabs.progress`) go to the console as well. Third-party libraries log
    warnings only (matplotlib's font subsetting wrote thousands of debug lines)."""
    Path(log_path).parent.mkdir(parents=True, exist_ok=True)
    logging.basicConfig(filename=log_path, filemode="w", level=logging.INFO, force=True,
                        format="%(asctime)s %(levelname)s %(name)s: %(message)s", datefmt="%Y-%m-%dT%H:%M:%S")
    for name in ("fontTools", "matplotlib", "PIL", "h5py", "netCDF4"):
        logging.getLogger(name).setLevel(logging.WARNING)
    console = logging.StreamHandler(sys.stderr)
    console.setFormatter(logging.Formatter(f"[{Path(log_path).stem}] %(message)s"))
    progress = logging.getLogger("rotorabs.progress")
    progress.handlers = [console]
    log = logging.getLogger("rotorabs.job")

    def log_uncaught(kind, value, tb):
        log.critical("job failed", exc_info=(kind, value, tb))
        sys.__excepthook__(kind, value, tb)

    sys.excepthook = log_uncaught
    # Snakemake stops running jobs with SIGTERM (Ctrl-C, a failed sibling job, --keep-going off): exit
    # through Python so that every temporary file is removed (rotorabs.datasets.atomic_path)
    signal.signal(signal.SIGTERM, lambda signum, _frame: sys.exit(128 + signum))
    return log


def study_dataset(function: str, kwargs: dict, inputs: dict, *, title: str, study: str, solver: str) -> xr.Dataset:
    """Call study ``function`` (dotted name) with ``kwargs`` (``{start, stop, num}`` ranges expanded) and the
    loaded ``inputs`` (:func:`load_inputs`), and return its dataset with the CF and provenance attributes
    (:func:`rotorabs.datasets.finalize`). Its ``config_hash`` covers the function, the parameters, the solver
    source hash and every input. The pipeline's jobs and the command line both make datasets this way."""
    log = logging.getLogger("rotorabs.job")
    provenance = {"function": function, "kwargs": kwargs, "solver": solver, "inputs": input_fingerprints(inputs)}
    log.info("calling %s", function)
    try:
        ds = resolve(function)(**expand_ranges(kwargs), **inputs)
    except Exception as error:
        raise SolverFailure(f"{function} failed with {describe(kwargs)}: {type(error).__name__}: {error}") from error
    return finalize(ds, title=title, study=study, config=provenance)


def compute_dataset(function: str, kwargs: dict, inputs: dict, output, *, title: str, solver: str):
    """A compute job: :func:`study_dataset` with the job's parameters and input files, written to ``output``
    (``results/<study>/<name>.nc``; the study is the parent folder's name)."""
    try:
        ds = study_dataset(function, kwargs, load_inputs(inputs), title=title, study=Path(output).parent.name,
                           solver=solver)
    except SolverFailure as failure:
        raise SolverFailure(f"{output} was not written: {failure}") from failure.__cause__
    write_netcdf(ds, output)
    logging.getLogger("rotorabs.job").info("wrote %s (%s)", output, dict(ds.sizes))


def write_frame(frame, csv, md=None, caption: str = ""):
    """Write a DataFrame as CSV and, if ``md`` is given, as Markdown under its caption."""
    write_text(frame.to_csv(index=False), csv)
    if md is not None:
        header = f"**{caption}**\n\n" if caption else ""
        write_text(header + frame.to_markdown(index=False) + "\n", md)
    logging.getLogger("rotorabs.job").info("wrote %s rows to %s", len(frame), csv)


def write_tables(tables: list, inputs: dict, outputs: list | None = None):
    """The tables of one job: each entry ``{function, args, kwargs, csv, md, caption}`` calls
    ``function`` with ``args`` (parameter -> the name of one of ``inputs``) and ``kwargs``; every input
    is loaded once. ``outputs``: the files written, in the order of the tables' ``csv`` and ``md`` (the
    job's declared outputs, which a scenario module puts under results/<scenario>/); by default the
    tables' own paths."""
    loaded = load_inputs(inputs)
    files = iter(outputs if outputs is not None else [f for t in tables for f in (t["csv"], t.get("md")) if f])
    for t in tables:
        frame = resolve(t["function"])(**{p: loaded[name] for p, name in t["args"].items()}, **t["kwargs"])
        write_frame(frame, next(files), next(files) if t.get("md") else None, t.get("caption", ""))
