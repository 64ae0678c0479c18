"""Study functions: plain parameters in, xarray Dataset out, one module per thesis study.

``s2``, ``s3``, ``s4``, ``s5``, ``sd``, ``se``, ``s6``, ``s7``, and the studies beyond the thesis (:data:`BEYOND`);
:func:`run` calls any of their functions the way
the pipeline's jobs do and returns the dataset with the same CF and provenance attributes.
"""

from __future__ import annotations

STUDIES = ("s2", "s3", "s4", "s5", "sd", "se", "s6", "s7")
"""The study modules, one per thesis study (S5 gathers s5_modes and s5_response; SD is Appendix D)."""
BEYOND = ("beyond_hammond", "beyond_failures", "beyond_articulated", "beyond_spinup", "beyond_design",
          "beyond_ground_resonance_design", "beyond_elastic_design", "beyond_response_design", "beyond_vibration",
          "beyond_harvesting")
"""The studies beyond the thesis (its Section 7.2 questions; results/beyond/)."""


def study_function(name: str):
    """``(dotted name of its definition, function)`` for ``<study>.<function>`` or a full dotted path.
    Raises ``LookupError`` if there is no such function."""
    import importlib

    dotted = name if name.startswith("rotorabs.") else f"rotorabs.studies.{name}"
    module_name, _, function = dotted.rpartition(".")
    try:
        found = getattr(importlib.import_module(module_name), function)
    except (ImportError, AttributeError, ValueError):
        raise LookupError(f"no study function {name!r}") from None
    return f"{found.__module__}.{found.__name__}", found


def run(name: str, *, title: str | None = None, inputs: dict | None = None, **arguments):
    """Call study function ``name`` (``"s2.modal_sweep"``) with ``arguments`` (``{start, stop, num}`` ranges
    allowed) and ``inputs`` (``{argument: file}``; ``.nc`` files are opened as datasets) and return its dataset
    with the attributes of the pipeline's datasets (CF-1.10, title, study, version, commit, config hash, the
    environment lock): :func:`rotorabs.jobs.study_dataset`. ``title`` defaults to the function's first
    docstring line."""
    import inspect

    from rotorabs import provenance
    from rotorabs.jobs import load_inputs, study_dataset

    dotted, function = study_function(name)
    loaded = load_inputs(inputs or {})
    inspect.signature(function).bind(**arguments, **loaded)  # a wrong argument: TypeError before any work
    module = dotted.rpartition(".")[0]
    study = name.split(".")[0] if not name.startswith("rotorabs.") else module.split(".")[-1]
    return study_dataset(dotted, arguments, loaded, title=title or (inspect.getdoc(function) or dotted).splitlines()[0],
                         study=study, solver=provenance.solver_hash(module, "rotorabs.jobs"))
