"""Rotor data files (sources on every value): the package rotors and user rotor files.

The package rotors ``afdd``, ``bo105`` and ``hart1`` are YAML files shipped in this package
(``rotorabs/rotors/<name>.yaml``, read through :mod:`importlib.resources`, so they are found
after any install); :func:`path` gives a package rotor's file, :data:`NAMES` lists them. A user
rotor file is any YAML file of the same layout (schema ``rotorabs/rotors/rotor.schema.yaml``: the
units the models read and the physical range of every parameter, with its source).

A rotor file holds ``name``, ``description``, ``parameters`` (each
``{value, units, source}``), ``tables`` (each ``{source, columns, units, rows}``,
distributed properties along the span) and ``notes``. :func:`load` returns a
:class:`Rotor` of plain data; :meth:`Table.interp` interpolates a column along
the span; :func:`blade_section` turns a rotor into the nondimensional
:class:`rotorabs.models.blade.beam.Section` of the elastic blade (UMARC
nondimensionalisation: lengths by R, mass per length by m0, stiffness by
``m0 Omega^2 R^4``).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache
from importlib import resources
from pathlib import Path
from types import MappingProxyType

import numpy as np

from rotorabs.models.blade.beam import Section

__all__ = ["NAMES", "Parameter", "Table", "Rotor", "path", "load", "BladeData", "blade_section"]

NAMES = ("afdd", "bo105", "hart1")
"""The package rotors (thesis Tables C-1, C-2/C-3, C-4...C-7)."""


@dataclass(frozen=True)
class Parameter:
    """A scalar with its units and source."""

    value: float
    units: str
    source: str


@dataclass(frozen=True)
class Table:
    """A distributed-property table: ``columns`` names, ``data[name]`` arrays, units, source."""

    source: str
    columns: tuple
    units: dict
    data: dict

    def interp(self, column, x, along="r_over_R"):
        """Column ``column`` linearly interpolated at ``x`` of column ``along``."""
        return np.interp(x, self.data[along], self.data[column])


@dataclass(frozen=True)
class Rotor:
    """Plain rotor data loaded from a YAML file."""

    name: str
    description: str
    parameters: dict
    tables: dict = field(default_factory=dict)
    notes: tuple = ()

    def value(self, name, units=None):
        """The value of parameter ``name``; with ``units``, the units the caller reads it in, which the
        file must use (there is no conversion: :class:`rotorabs.config.ConfigError` otherwise)."""
        parameter = self.parameters[name]
        if units is not None and parameter.units != units:
            from rotorabs.config import ConfigError

            raise ConfigError(f"rotor {self.name}: parameter {name} is given in {parameter.units!r}; "
                              f"this model reads it in {units!r}")
        return parameter.value

    def values(self) -> dict:
        """``{name: value}`` of every parameter (the plain form the ground-resonance model reads)."""
        return {k: p.value for k, p in self.parameters.items()}


def path(name: str) -> Path:
    """File path of the package rotor ``name`` (one of :data:`NAMES`), e.g. for a workflow input."""
    if name not in NAMES:
        raise ValueError(f"no package rotor {name!r}; package rotors: {', '.join(NAMES)} (or give a file path)")
    with resources.as_file(resources.files(__package__) / f"{name}.yaml") as file:
        return Path(file)


def load(rotor) -> Rotor:
    """A :class:`Rotor` from a package rotor name (``"bo105"``), a rotor YAML file (``str`` or
    :class:`~pathlib.Path`, e.g. a user rotor file), the mapping of a rotor file, or a
    :class:`Rotor` (returned unchanged).

    A string naming no file is a package rotor name (:data:`NAMES`); anything else must be an
    existing file. Files and mappings are validated first (a file read once, duplicate keys refused;
    then :func:`rotorabs.config.rotor_data_problems`: schema with the physical range of every
    parameter, finite numbers, table stations in order);
    :class:`rotorabs.config.ConfigError` lists the problems.
    """
    if isinstance(rotor, Rotor):
        return rotor
    if isinstance(rotor, dict):
        return _validated(rotor, "rotor data")
    if isinstance(rotor, str) and rotor in NAMES:
        rotor = path(rotor)
    file = Path(rotor)
    if not file.is_file():
        raise FileNotFoundError(f"rotor {rotor!r} is neither a package rotor ({', '.join(NAMES)}) nor a file")
    stat = file.stat()
    return _load_file(file, file.resolve(), stat.st_mtime_ns, stat.st_size)


@lru_cache(maxsize=32)
def _load_file(file: Path, resolved: Path, mtime_ns: int, size: int) -> Rotor:
    """The validated :class:`Rotor` of a rotor file, read and checked once per file version (``resolved``,
    ``mtime_ns`` and ``size`` key the cache; an edited file is read again). Its tables are read-only."""
    from rotorabs.config import read_yaml

    return _validated(read_yaml(file, "rotor file"), f"rotor file {file}")


def _validated(raw: dict, what: str) -> Rotor:
    """The :class:`Rotor` of the mapping ``raw`` once :func:`rotorabs.config.rotor_data_problems` finds nothing
    (``what`` names it in the :class:`rotorabs.config.ConfigError` that lists the problems otherwise)."""
    from rotorabs.config import ConfigError, rotor_data_problems  # (jsonschema: imported when used)

    problems = rotor_data_problems(raw, what)
    if problems:
        raise ConfigError(f"invalid {what}:\n" + "\n".join(problems))
    return _from_mapping(raw)


def _from_mapping(raw: dict) -> Rotor:
    """The :class:`Rotor` of a rotor file's mapping, read-only throughout (mappings are proxies, table
    columns read-only arrays), so that one loaded file can be shared."""
    params = {k: Parameter(v["value"], v["units"], v["source"]) for k, v in raw["parameters"].items()}
    tables = {}
    for k, t in (raw.get("tables") or {}).items():
        rows = np.array(t["rows"], dtype=float)
        rows.flags.writeable = False
        cols = tuple(t["columns"])
        tables[k] = Table(t["source"], cols, MappingProxyType(dict(t["units"])),
                          MappingProxyType({c: rows[:, i] for i, c in enumerate(cols)}))
    return Rotor(raw["name"], raw["description"], MappingProxyType(params), MappingProxyType(tables),
                 tuple(raw.get("notes", ())))


@dataclass(frozen=True)
class BladeData:
    """Nondimensional blade of a rotor and the scales that restore dimensions.

    section : beam Section (x = r/R, mass by m0, EI by m0 Omega^2 R^4, twist in rad).
    m0 : reference mass per length (rotor units, e.g. kg/m or slug/ft).
    omega : rotor speed, rad/s (frequency in Hz = /rev * omega / (2 pi)).
    radius : R in the rotor's length unit.
    collective : rad, the pitch at which the modes are computed (``collective_eigen``).
    precone : rad.
    """

    section: Section
    m0: float
    omega: float
    radius: float
    collective: float
    precone: float

    @property
    def hz_per_rev(self):
        """Hz per /rev."""
        return self.omega / (2.0 * np.pi)


def blade_section(rotor, root=None):
    """The nondimensional elastic blade of ``rotor``.

    A rotor with a ``structural_1`` table (mass, twist) and a ``structural_2`` table (flap and
    lag EI, SI units) is non-uniform, with ``m0 = 3 I_b / R^3`` (thesis Eq. E.1); otherwise
    the blade is uniform with ``mass_per_length``, ``EI_flap_nondim``, ``EI_lag_nondim`` and
    ``linear_twist``. The beam starts at ``structural_root`` (r/R), or for a uniform blade at
    ``root`` (r/R) if given: the same blade extended or cut at its root (a root-station sweep).
    """
    p = rotor.value
    R, omega = float(p("radius")), float(p("rotor_speed"))
    root = float(p("structural_root")) if root is None or "structural_1" in rotor.tables else float(root)
    collective = np.radians(p("collective_eigen"))
    precone = np.radians(p("precone", "deg"))
    if "structural_1" in rotor.tables:
        t1, t2 = rotor.tables["structural_1"], rotor.tables["structural_2"]
        x = t1.data["r_over_R"]
        if not np.array_equal(x, t2.data["r_over_R"]):
            raise ValueError("structural tables must share their stations")
        if not np.isclose(root, x[0]):
            raise ValueError("a tabulated blade starts at its first station")
        mass = t1.data["mass_kg_per_m"]
        probe = Section(x, mass, mass, mass, mass)
        m0 = 3.0 * probe.mass_moment(2)  # 3 I_b / R^3, kg/m
        scale = m0 * omega**2 * R**4
        section = Section(x, mass / m0, t2.data["EI_flap_N_m2"] / scale,
                          t2.data["EI_lag_N_m2"] / scale, np.radians(t1.data["twist_deg"]))
    else:
        m0 = float(p("mass_per_length"))
        section = Section.uniform(p("EI_flap_nondim"), p("EI_lag_nondim"),
                                  twist_rate=np.radians(p("linear_twist")), root=root)
    return BladeData(section, m0, omega, R, float(collective), float(precone))
