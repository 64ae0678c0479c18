"""Configuration and rotor files: read strictly, merge overlays, refuse bad input before any job.

Used by the workflow while it plans (``workflow/rules/common.smk``) and from Python; only the
standard library, PyYAML and jsonschema are imported, so planning stays fast.

What is refused, with the file, the key path, the value and what is allowed:

- files that are not UTF-8 text, YAML syntax errors, duplicate keys (YAML keeps the last one
  silently), YTE templates (``__use_yte__``: Python evaluated at load);
- schema violations (``config/schema/config.schema.yaml``, ``rotorabs/rotors/rotor.schema.yaml``):
  unknown keys, wrong types, counts that are not integers (``2.0`` is not a count), values
  outside their physical range;
- numbers that are not finite (JSON Schema lets NaN and infinity through);
- cross-field problems: grids with ``start >= stop``, intervals out of order, times outside
  the simulated span, stations outside the blade, files that do not exist;
- grids whose estimated memory exceeds a share of the machine (:func:`check_grid_size`).
"""

from __future__ import annotations

import math
import os
from functools import cache
from pathlib import Path

import jsonschema
import yaml

CONFIG_SCHEMA = Path("config") / "schema" / "config.schema.yaml"
"""The schema of the study matrix, relative to the repository (the workflow's configuration lives there)."""

ROTOR_SCHEMA = Path(__file__).resolve().parent / "rotors" / "rotor.schema.yaml"
"""The schema of rotor files, with the physical range and its source for every parameter (package data)."""


class ConfigError(ValueError):
    """Bad input: the message lists every problem, one per line, each naming file, key and value."""


# ---------------------------------------------------------------- reading
_BASE_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


class _StrictLoader(_BASE_LOADER):
    """YAML safe loader (no Python tags) that refuses duplicate mapping keys."""


def _mapping(loader, node):
    loader.flatten_mapping(node)
    seen = {}
    for key_node, _ in node.value:
        key = loader.construct_object(key_node, deep=True)
        if key in seen:
            raise yaml.constructor.ConstructorError(
                "while reading a mapping", node.start_mark,
                f"duplicate key {key!r} (first on line {seen[key] + 1}; YAML would keep the last one)",
                key_node.start_mark)
        seen[key] = key_node.start_mark.line
    return loader.construct_mapping(node, deep=True)


_StrictLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _mapping)


def read_yaml(path, what="configuration file"):
    """The data of the YAML file ``path``; :class:`ConfigError` naming the file (and line) otherwise."""
    path = Path(path)
    try:
        raw = path.read_bytes()
    except OSError as error:
        raise ConfigError(f"{what} {path}: cannot be read ({error.strerror})") from None
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as error:
        raise ConfigError(f"{what} {path}: not a UTF-8 text file (byte {error.start}: {error.reason})") from None
    try:
        data = yaml.load(text, Loader=_StrictLoader)
    except yaml.MarkedYAMLError as error:
        mark = error.problem_mark or error.context_mark
        where = f" line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        raise ConfigError(f"{what} {path}:{where}: {error.problem or error.context}") from None
    except yaml.YAMLError as error:
        raise ConfigError(f"{what} {path}: {error}") from None
    if isinstance(data, dict) and "__use_yte__" in data:
        raise ConfigError(f"{what} {path}: key '__use_yte__': YTE templates (Python expressions evaluated when "
                          "the file is read) are refused; write plain values")
    return data


def merge(base: dict, overlay: dict) -> dict:
    """``overlay`` merged onto ``base`` key by key (mappings recursively, anything else replaced), as
    Snakemake merges ``--configfile`` overlays; neither argument is changed."""
    out = dict(base)
    for key, value in overlay.items():
        out[key] = merge(out[key], value) if isinstance(value, dict) and isinstance(out.get(key), dict) else value
    return out


def typed(value):
    """A ``--config`` value with its scalars typed: Snakemake reads ``--config k={x: 0.8}`` with YAML's
    base loader, which leaves every scalar a string ('0.8'); numbers and booleans become numbers and
    booleans again, other strings stay strings."""
    if isinstance(value, dict):
        return {k: typed(v) for k, v in value.items()}
    if isinstance(value, list):
        return [typed(v) for v in value]
    if isinstance(value, str):
        parsed = yaml.load(value, Loader=yaml.SafeLoader) if value.strip() else value
        if isinstance(parsed, bool | int | float):
            return parsed
        try:
            return float(value)  # YAML 1.1 reads 1e-3 as a string
        except ValueError:
            return value
    return value


def load(default, overlays=(), overrides=None) -> dict:
    """The configuration: ``default`` (a file) with each of ``overlays`` (files) merged onto it, then
    ``overrides`` (a mapping, e.g. Snakemake's ``--config``; see :func:`typed`). Every file is read by
    :func:`read_yaml`; nothing is validated here (:func:`validate`)."""
    config = read_yaml(default)
    for overlay in overlays:
        data = read_yaml(overlay)
        if data is None:
            continue
        if not isinstance(data, dict):
            raise ConfigError(f"configuration file {overlay}: must be a mapping of keys, not {type(data).__name__}")
        config = merge(config, data)
    return merge(config, typed(dict(overrides or {})))


# ---------------------------------------------------------------- schema checks
def _is_count(_checker, instance):
    """JSON Schema's ``integer`` accepts 2.0; a count here must be written as an integer."""
    return isinstance(instance, int) and not isinstance(instance, bool)


_VALIDATOR = jsonschema.validators.extend(
    jsonschema.Draft202012Validator,
    type_checker=jsonschema.Draft202012Validator.TYPE_CHECKER.redefine("integer", _is_count))


def key_text(path):
    """A key path as written in messages: ``s2.grid.alpha_m[1]``."""
    text = ""
    for part in path:
        text += f"[{part}]" if isinstance(part, int) else (f".{part}" if text else str(part))
    return text or "(top level)"


_ALLOWED = {
    "minimum": "a number >= {}",
    "exclusiveMinimum": "a number > {}",
    "maximum": "a number <= {}",
    "exclusiveMaximum": "a number < {}",
    "type": "of type {}",
    "minItems": "at least {} item(s)",
    "maxItems": "at most {} item(s)",
    "required": "the keys {}",
    "pattern": "matching {}",
    "enum": "one of {}",
    "const": "{}",
}


def _problem(error, what):
    """One line for a schema violation: the key, the value and what is allowed."""
    where = key_text(error.absolute_path)
    if error.validator == "required":
        missing = error.message.split("'")[1]
        return f"  {what}: key '{where}.{missing}' is missing"
    if error.validator == "additionalProperties":
        allowed = sorted(error.schema.get("properties", {}))
        return f"  {what}: under key '{where}': {error.message}; allowed keys: {allowed}"
    if error.validator in ("oneOf", "anyOf", "allOf") and error.context:
        # of the alternatives, the one that got furthest into the value (a list where a list is allowed)
        return _problem(max(error.context, key=lambda e: len(e.absolute_path)), what)
    allowed = _ALLOWED.get(error.validator, f"{error.validator}: {{}}").format(error.validator_value)
    if error.validator == "type" and error.validator_value == "integer":
        allowed += " (a count: written without a decimal point)"
    return f"  {what}: key '{where}' = {error.instance!r}: allowed: {allowed} ({error.message})"


def _non_finite(data, path=()):
    """``(key path, value)`` of every NaN or infinite number in ``data``."""
    if isinstance(data, dict):
        return [p for k, v in data.items() for p in _non_finite(v, (*path, k))]
    if isinstance(data, list):
        return [p for i, v in enumerate(data) for p in _non_finite(v, (*path, i))]
    return [(path, data)] if isinstance(data, float) and not math.isfinite(data) else []


@cache
def _validator(schema_file: Path):
    return _VALIDATOR(read_yaml(schema_file, "schema file"))


def schema_problems(data, schema_file, what) -> list[str]:
    """One line per schema violation or non-finite number of ``data`` (see :func:`_problem`)."""
    errors = sorted(_validator(Path(schema_file)).iter_errors(data), key=lambda e: [str(p) for p in e.absolute_path])
    lines = [_problem(e, what) for e in errors]
    return lines + [f"  {what}: key '{key_text(p)}' = {value!r}: not a finite number" for p, value in _non_finite(data)]


# ---------------------------------------------------------------- cross-field checks
def _ranges(data, path=()):
    """Every ``{start, stop, num}`` grid in ``data`` with its key path."""
    if isinstance(data, dict):
        if {"start", "stop", "num"} <= set(data):
            yield path, data
        for k, v in data.items():
            yield from _ranges(v, (*path, k))


def cross_field_problems(config) -> list[str]:
    """Problems no single value shows: grid and interval order, times inside the simulation, absorber
    stations outside the blade's structural root. ``config`` has passed the schema (every key used
    here is present, with its type)."""
    lines = [f"  configuration: key '{key_text(path)}' = {{start: {grid['start']}, stop: {grid['stop']}}}: "
             "allowed: start < stop (grids run upwards)" for path, grid in _ranges(config)
             if not grid["start"] < grid["stop"]]
    for path in (("s2", "table_5_3", "identify_bounds"), ("s2", "nu_zeta_identification", "bounds")):
        low, high = bounds = config[path[0]][path[1]][path[2]]
        if not low < high:
            lines.append(f"  configuration: key '{'.'.join(path)}' = {bounds}: allowed: [low, high] with low < high")
    for path, main, other in ((("s2", "nu_zeta_identification"), "fold", "cross_validation_fold"),
                              (("s5", "root_identification"), "split_name", "cross_validation_split")):
        section = config[path[0]][path[1]]
        if section[main] == section[other]:
            lines.append(f"  configuration: key '{'.'.join(path)}.{other}' = {section[other]}: allowed: another split "
                         f"than {main} (the cross-validation tests the fitted claims on a fit that has not seen them)")
    spring = config["s6"]["nonlinear_spring"]
    if not 0 < spring["t_impulse"] < spring["t_end"]:
        lines.append(f"  configuration: key 's6.nonlinear_spring.t_impulse' = {spring['t_impulse']}: allowed: "
                     f"0 < t_impulse < t_end = {spring['t_end']} s (the impulse must fall inside the simulation)")
    waterbed = config["s5"]["response"]["waterbed"]
    if not waterbed["fine_max"] <= waterbed["frequency_max"]:
        lines.append(f"  configuration: key 's5.response.waterbed.fine_max' = {waterbed['fine_max']}: allowed: "
                     f"<= frequency_max = {waterbed['frequency_max']} (/rev)")
    roots = config["s5"]["root_offset_sensitivity"]["root_offsets"]
    stations = config["s5"]["table_5_3_elastic"]["a"]
    inner = min(stations if isinstance(stations, list) else [stations])
    if not max(roots) < inner:
        lines.append(f"  configuration: key 's5.root_offset_sensitivity.root_offsets' = {roots}: allowed: "
                     f"structural roots inboard of every absorber station (s5.table_5_3_elastic.a, "
                     f"innermost {inner})")
    return lines


def path_problems(config, base: Path) -> list[str]:
    """Files named in the configuration (relative to ``base``, the repository) that do not exist."""
    named = [(("thesis_claims",), config.get("thesis_claims")), (("thesis_captions",), config.get("thesis_captions"))]
    named += [(("rotors", name), file) for name, file in (config.get("rotors") or {}).items()]
    named += [(("scenarios", name, "file"), spec.get("file")) for name, spec in (config.get("scenarios") or {}).items()]
    lines = []
    for path, file in named:
        if isinstance(file, str) and not (base / file).is_file():
            lines.append(f"  configuration: key '{key_text(path)}' = {file!r}: no such file (relative paths are "
                         f"relative to {base})")
    return lines


def rotor_data_problems(data, what) -> list[str]:
    """Problems of a rotor file's data: schema (the units the models read, physical ranges), finite
    numbers, span stations increasing down each table."""
    problems = schema_problems(data, ROTOR_SCHEMA, what)
    for table, spec in ((data if isinstance(data, dict) else {}).get("tables") or {}).items():
        rows = spec.get("rows") if isinstance(spec, dict) else None
        if isinstance(rows, list) and all(isinstance(r, list) and r for r in rows):
            stations = [r[0] for r in rows]
            if any(not a < b for a, b in zip(stations, stations[1:], strict=False)):
                problems.append(f"  {what}: key 'tables.{table}.rows': the first column (span station) must "
                                "increase from row to row")
    return problems


def rotor_problems(file, name=None) -> list[str]:
    """Problems of the rotor file ``file``: syntax, duplicate keys, then :func:`rotor_data_problems`."""
    try:
        data = read_yaml(file, "rotor file")
    except ConfigError as error:
        return [f"  {error}"]
    return rotor_data_problems(data, f"rotor file {file}" + (f" (rotors.{name})" if name else ""))


def validate(config, base, what="configuration") -> dict:
    """Refuse ``config`` (merged) unless every check passes: schema and finite numbers, cross-field
    checks, files that exist, every rotor file it names. Returns ``config``; raises :class:`ConfigError`
    listing every problem otherwise. ``base`` is the directory relative paths are relative to."""
    base = Path(base)
    problems = schema_problems(config, base / CONFIG_SCHEMA, what)
    if not problems:
        problems = cross_field_problems(config) + path_problems(config, base)
    if not problems:
        for name, file in config["rotors"].items():
            problems += rotor_problems(base / file, name)
    if problems:
        raise ConfigError(f"invalid {what}; nothing was run:\n" + "\n".join(problems))
    return config


# ---------------------------------------------------------------- size of a job
BYTES_PER_CASE = {
    "rotorabs.studies.s2.modal_sweep": 700,
    "rotorabs.studies.s2.absorber_amplitude_1rev": 300,
    "rotorabs.studies.s2.frequency_response": 150,
    "rotorabs.studies.s4.comparison": 1700,
    "rotorabs.studies.s4.sensitivity": 700,
    "rotorabs.studies.s7.power_map": 300,
    "rotorabs.studies.s6.fluid_elastic": 1700,
}
"""Peak memory per grid case of the batched sweeps, bytes: the peak traced by :mod:`tracemalloc` over a
grid of 10^4 to 10^5 cases divided by the cases, rounded up (docs/input_validation.md; 8 x 10^6 S2 modal
cases took 5.6 GB, 700 bytes each). Any other function is estimated at :data:`DEFAULT_BYTES_PER_CASE`."""

DEFAULT_BYTES_PER_CASE = 2000


def grid_cases(kwargs: dict) -> tuple[int, dict]:
    """Number of cases of a call's grid (the product of the lengths of its list and ``{num}`` arguments)
    and those lengths by argument."""
    sizes = {}
    for key, value in kwargs.items():
        if isinstance(value, list) and len(value) > 1 and all(isinstance(v, int | float) for v in value):
            sizes[key] = len(value)
        elif isinstance(value, dict) and "num" in value and isinstance(value["num"], int):
            sizes[key] = value["num"]
    return math.prod(sizes.values()), sizes


def machine_memory() -> int:
    """Physical memory of this machine, bytes."""
    return os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")


def check_grid_size(rule, function, kwargs, share, memory=None) -> str | None:
    """A problem line if the call's estimated memory (cases x bytes per case) exceeds ``share`` of the
    machine's memory (``memory`` bytes, default :func:`machine_memory`), else None."""
    cases, sizes = grid_cases(kwargs)
    estimate = cases * BYTES_PER_CASE.get(function, DEFAULT_BYTES_PER_CASE)
    memory = memory or machine_memory()
    if estimate <= share * memory:
        return None
    axes = " x ".join(f"{k} {n}" for k, n in sizes.items())
    return (f"  in rule {rule}: the grid ({axes} = {cases:,} cases) needs about {estimate / 2**30:.1f} GiB, "
            f"more than limits.memory_share = {share:g} of this machine's {memory / 2**30:.1f} GiB; make the "
            "grid smaller or raise limits.memory_share")
