"""Input scenarios: another set of inputs for the thesis studies, run beside the stated inputs.

The stated scenario is the run's configuration: the thesis' inputs, and where the thesis states
none, the documented assumptions (docs/assumptions.md). A named scenario (configuration
``scenarios: {<name>: {file: ...}}``) is a YAML file (schema ``config/schema/scenario.schema.yaml``):

* ``description``: what the scenario changes and why;
* ``identified``: each input the thesis leaves unstated and an identification job found, with its
  configuration key (dotted path; ``rotors.<rotor>.<parameter>`` names a parameter of the rotor file the
  overlay points that rotor to, :func:`value_at`), value, standard uncertainty, unit, the rule and dataset that
  identified it, the claim ids it was ``fitted`` to and the disjoint claim ids that then test it
  (``validation``); only the second kind can count as reproduced;
* ``explained`` (optional): thesis claims no input reconciles, each entry with the identification dataset
  (under :data:`IDENTIFICATION_DIR`) whose computed ``status`` over ``claim`` says why (``explained: ...``,
  a thesis inconsistency shown by a computed counter-example; or ``dependent: ...``, a claim computed
  from another one); the scorecard takes the status from the dataset, never from the file;
* ``overlay``: a configuration overlay merged onto the run's configuration.

:func:`load` reads and checks a scenario: schema, every identified key present in the merged
configuration with exactly the identified value, no claim both fitted (by any input) and validation, no
explained claim fitted or validation, the merged
configuration valid (:func:`rotorabs.config.validate`). The workflow runs the thesis studies of a
scenario under ``results/<name>/`` (``workflow/scenario.smk``); :func:`status_in` gives each
claim's status in it for the scorecard (:func:`rotorabs.report.scenario_scorecard_frame`).
Only the standard library, PyYAML and jsonschema are imported (the workflow plans with it).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from rotorabs import config as config_files

SCENARIO_SCHEMA = Path("config") / "schema" / "scenario.schema.yaml"
"""The schema of scenario files, relative to the repository."""

IDENTIFICATION_DIR = "results/identification"
"""Where the identification jobs write, relative to the working directory: the datasets a scenario's inputs
and explanations come from, computed once for every scenario (the workflow does not rerun them in one)."""

FITTED, REPRODUCED_ON_VALIDATION, EXPLAINED = "fitted", "reproduced on validation", "explained"
REPRODUCED_ON_CROSS_VALIDATION = "reproduced on cross-validation"
DIFFERS_ON_CROSS_VALIDATION = "differs on cross-validation"
"""A fitted claim's status under the identification on the complementary split (``cross_validation`` of an
identified input): the fit that has not seen it reproduces it, or not."""
THESIS_INCONSISTENCY = f"{EXPLAINED}: thesis inconsistency"
"""The statuses of a claim under identified inputs, the start of an evidence dataset's status for a
claim a computed counter-example explains, and that status for a thesis inconsistency. Here, not in
:mod:`rotorabs.identify`: planning imports this module and must not import numpy; :mod:`rotorabs.identify`
uses these."""


def claim_ids(identified_inputs, kind: str) -> set[str]:
    """The claim ids every one of ``identified_inputs`` lists as ``kind`` (``fitted`` or ``validation``)."""
    return {cid for entry in identified_inputs for cid in entry[kind]}


@dataclass(frozen=True)
class Scenario:
    """A checked scenario: its name, file, description, identified inputs and merged configuration."""

    name: str
    file: str
    description: str
    identified: tuple[dict, ...]
    config: dict
    explained: tuple[dict, ...] = ()

    @property
    def fitted_ids(self) -> set[str]:
        return claim_ids(self.identified, "fitted")

    @property
    def validation_ids(self) -> set[str]:
        return claim_ids(self.identified, "validation")


def value_at(config: dict, key: str, base):
    """The value at the dotted ``key`` of ``config``. A key through a rotor entry, ``rotors.<rotor>.<parameter>``,
    names that parameter's ``value`` in the rotor file the entry points to (relative to ``base``, the
    repository). Raises :class:`KeyError` with the first missing part."""
    parts = key.split(".")
    if parts[0] == "rotors" and len(parts) == 3:
        rotor, parameter = _at(config, "rotors." + parts[1]), parts[2]
        data = config_files.read_yaml(Path(base) / rotor, "rotor file")
        return _at(data, f"parameters.{parameter}.value")
    return _at(config, key)


def _at(config: dict, key: str):
    node = config
    for part in key.split("."):
        if not isinstance(node, dict) or part not in node:
            raise KeyError(part)
        node = node[part]
    return node


def load(name: str, file, run_config: dict, base) -> Scenario:
    """The scenario ``name`` from ``file`` (relative to ``base``, the repository) with its overlay merged
    onto ``run_config`` (already validated; its own ``scenarios`` are dropped: a scenario has none).
    Raises :class:`rotorabs.config.ConfigError` listing every problem."""
    base = Path(base)
    path = base / file
    what = f"scenario {name} ({file})"
    data = config_files.read_yaml(path, "scenario file")
    problems = config_files.schema_problems(data, base / SCENARIO_SCHEMA, what)
    if problems:
        raise config_files.ConfigError(f"invalid {what}; nothing was run:\n" + "\n".join(problems))
    merged = config_files.merge({**run_config, "scenarios": {}}, data["overlay"])
    merged = config_files.validate(merged, base, what=f"configuration of {what}")
    for i, entry in enumerate(data["identified"]):
        where = f"  {what}: identified[{i}] ({entry['key']})"
        try:
            value = value_at(merged, entry["key"], base)
        except KeyError as missing:
            problems.append(f"{where}: the configuration has no key {missing}")
            continue
        if value != entry["value"]:
            problems.append(f"{where}: the overlay sets {value!r}, the identified value is {entry['value']!r}")
    fitted = claim_ids(data["identified"], "fitted")
    for i, entry in enumerate(data["identified"]):
        both = sorted(fitted & set(entry["validation"]))
        if both:
            problems.append(f"  {what}: identified[{i}] ({entry['key']}): claims both fitted (by this or another "
                            f"identified input) and validation: {both}")
    tested = fitted | claim_ids(data["identified"], "validation")
    for i, entry in enumerate(data.get("explained", [])):
        both = sorted(tested & set(entry["claims"]))
        if both:
            problems.append(f"  {what}: explained[{i}] ({entry['dataset']}): claims also fitted or validation of an "
                            f"identified input: {both}")
    if problems:
        raise config_files.ConfigError(f"invalid {what}; nothing was run:\n" + "\n".join(problems))
    return Scenario(name, str(file), data["description"], tuple(data["identified"]), merged,
                    tuple(data.get("explained", [])))


def identified(file) -> tuple[dict, ...]:
    """The identified inputs of the scenario file ``file`` as written (:func:`load` checks them)."""
    return tuple(config_files.read_yaml(file, "scenario file")["identified"])


def explained(file) -> tuple[dict, ...]:
    """The explained entries of the scenario file ``file`` as written (none if it has no ``explained``)."""
    return tuple(config_files.read_yaml(file, "scenario file").get("explained", []))


def status_in(claim_id: str, status: str, identified_inputs, evidence=None) -> str:
    """A claim's status in a scenario with ``identified_inputs`` (:attr:`Scenario.identified`):
    ``fitted`` if an identified input was fitted to it, else its computed ``status`` (``reproduced``,
    ``differs``, ``not covered``), with ``reproduced`` named ``reproduced on validation`` for a claim
    an identified input is validated on. ``evidence``: claim id -> the status an explained entry's dataset
    computed for it; a claim the scenario does not reproduce takes that status unless it is ``differs``
    (the dataset's computation did not explain it)."""
    if claim_id in claim_ids(identified_inputs, "fitted"):
        return FITTED
    if status == "reproduced" and claim_id in claim_ids(identified_inputs, "validation"):
        return REPRODUCED_ON_VALIDATION
    shown = (evidence or {}).get(claim_id)
    if status != "reproduced" and shown not in (None, "differs"):
        return shown
    return status
