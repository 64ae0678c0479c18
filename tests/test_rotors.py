"""Rotor data: package rotors found through importlib.resources, user rotor files, the schema."""

from pathlib import Path

import jsonschema
import numpy as np
import pytest
import yaml

from rotorabs import rotors
from rotorabs.config import ConfigError

REPO = Path(__file__).resolve().parents[1]
SCHEMA = yaml.safe_load((REPO / "rotorabs" / "rotors" / "rotor.schema.yaml").read_text())


@pytest.mark.parametrize("name", rotors.NAMES)
def test_package_rotor_files_are_in_the_package_and_valid(name):
    path = rotors.path(name)
    assert path.parent == Path(rotors.__file__).parent and path.name == f"{name}.yaml"
    raw = yaml.safe_load(path.read_text())
    jsonschema.validate(raw, SCHEMA)
    rotor = rotors.load(name)
    assert rotor.name == raw["name"] == name
    # every parameter kept with its value, units and source
    assert rotor.values() == {k: v["value"] for k, v in raw["parameters"].items()}
    assert all(p.source and p.units for p in rotor.parameters.values())


def test_load_by_path_mapping_or_rotor():
    rotor = rotors.load("hart1")
    path = rotors.path("hart1")
    assert rotors.load(rotor) is rotor
    for other in (rotors.load(path), rotors.load(str(path)), rotors.load(yaml.safe_load(path.read_text()))):
        assert other.name == rotor.name and other.values() == rotor.values()
        for key, table in rotor.tables.items():
            assert all(np.array_equal(table.data[c], other.tables[key].data[c]) for c in table.columns)


def test_user_rotor_file(tmp_path):
    raw = yaml.safe_load(rotors.path("bo105").read_text())
    raw["name"] = "my_rotor"
    raw["parameters"]["radius"]["value"] = 20.0
    user = tmp_path / "my_rotor.yaml"
    user.write_text(yaml.safe_dump(raw))
    rotor = rotors.load(user)
    assert rotor.name == "my_rotor" and rotor.value("radius") == 20.0
    assert rotors.blade_section(rotor).radius == 20.0


def test_a_rotor_file_is_read_once_per_version_and_shared_read_only(tmp_path):
    raw = yaml.safe_load(rotors.path("hart1").read_text())
    user = tmp_path / "shared.yaml"
    user.write_text(yaml.safe_dump(raw))
    first = rotors.load(user)
    assert rotors.load(str(user)) is first  # the same file version: the same object
    with pytest.raises(TypeError):
        first.parameters["radius"] = None
    table = next(iter(first.tables.values()))
    with pytest.raises(ValueError, match="read-only"):
        table.data[table.columns[0]][0] = 1.0
    raw["parameters"]["radius"]["value"] = 3.0  # an edited file (another size) is read again
    user.write_text(yaml.safe_dump(raw))
    assert rotors.load(user).value("radius") == 3.0 and first.value("radius") != 3.0
    raw["parameters"]["radius"]["value"] = -1.0  # and a broken one refused every time, not cached
    user.write_text(yaml.safe_dump(raw))
    for _ in range(2):
        with pytest.raises(ConfigError, match="radius"):
            rotors.load(user)


def test_unknown_rotor_is_an_error(tmp_path):
    with pytest.raises(FileNotFoundError, match="package rotor"):
        rotors.load("no_such_rotor")
    with pytest.raises(FileNotFoundError):
        rotors.load(tmp_path / "missing.yaml")
    with pytest.raises(ValueError, match="afdd"):
        rotors.path("no_such_rotor")


def test_table_interpolation_is_linear():
    table = rotors.load("hart1").tables["structural_1"]
    x = table.data["r_over_R"]
    mid = 0.5 * (x[3] + x[4])
    col = table.columns[1]
    assert table.interp(col, mid) == pytest.approx(0.5 * (table.data[col][3] + table.data[col][4]))
