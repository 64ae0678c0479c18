"""Bad input is refused before any job, with the file, the key, the value and what is allowed.

The configuration checks (rotorabs.config) run on the default configuration with one mutation each;
rotor files are mutated copies of the package rotors. What the workflow does with the same checks
(``snakemake -n`` refusing, nothing written) is in tests/test_workflow.py.
"""

import copy
import math
import signal
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from rotorabs import config as C
from rotorabs import rotors
from rotorabs.failures import SolverFailure
from rotorabs.jobs import compute_dataset

REPO = Path(__file__).resolve().parents[1]
DEFAULT = C.load(REPO / "config" / "config.yaml")


def refused(config) -> str:
    with pytest.raises(C.ConfigError) as error:
        C.validate(config, REPO)
    return str(error.value)


def test_the_default_and_the_test_configuration_are_valid():
    C.validate(copy.deepcopy(DEFAULT), REPO)
    C.validate(C.load(REPO / "config/config.yaml", [REPO / "config/test.yaml", REPO / "config/pdf.yaml"]), REPO)


MUTATIONS = [
    # 1. numbers that are not finite
    ({"s2": {"frf": {"zeta_a": math.nan}}}, ["s2.frf.zeta_a", "nan", "not a finite number"]),
    ({"s3": {"tuning_rpm": math.inf}}, ["s3.tuning_rpm", "inf", "not a finite number"]),
    ({"s2": {"grid": {"alpha_m": [0.01, -math.inf]}}}, ["s2.grid.alpha_m[1]", "-inf"]),
    # 3. a misspelt path
    ({"rotors": {"afdd": "config/rotors/afd.yaml"}}, ["rotors.afdd", "afd.yaml", "no such file"]),
    ({"thesis_claims": "data/thesis_claim.csv"}, ["thesis_claims", "no such file"]),
    # 4. counts that are not integers, unknown keys
    ({"s5": {"response": {"bo105_trim": {"n_harmonics": 0.5}}}}, ["bo105_trim.n_harmonics", "0.5", "integer"]),
    ({"s5": {"response": {"bo105_trim": {"n_elements": 6.0}}}}, ["bo105_trim.n_elements", "6.0", "integer"]),
    ({"s5": {"response": {"bo105_trim": {"n_elemnts": 6}}}}, ["s5.response.bo105_trim", "'n_elemnts'"]),
    ({"s2": {"grid": {"alpha_f": {"start": 0.5, "stop": 1.5, "num": 41, "spacng": "log"}}}}, ["'spacng'"]),
    ({"limts": {"memory_share": 0.5}}, ["'limts' was unexpected"]),
    ({"beyond": {"design": {"named": {"problems": {"p": {"objective": {"name": "stroke", "sense": "minimise"},
                                                          "constraints": {}}}}}}}, ["objective.name", "'stroke'"]),
    ({"beyond": {"design": {"elastic": {"constraints": {"lag_damping": {"lower": 0.1}}}}}},
     ["beyond.design.elastic.constraints", "'lag_damping'"]),
    # 5. cross-field checks and upper bounds
    ({"s6": {"fluid_elastic": {"G": {"start": 1.0, "stop": -5.0}}}}, ["s6.fluid_elastic.G", "start < stop"]),
    ({"s3": {"rpm": {"start": 1000.0, "stop": 200.0}}}, ["s3.rpm", "start < stop"]),
    ({"s2": {"table_5_3": {"identify_bounds": [0.85, 0.6]}}}, ["s2.table_5_3.identify_bounds", "low < high"]),
    ({"s6": {"nonlinear_spring": {"t_impulse": 20.0}}}, ["s6.nonlinear_spring.t_impulse", "20.0", "t_end = 10.0"]),
    ({"s5": {"response": {"waterbed": {"fine_max": 30.0}}}}, ["waterbed.fine_max", "frequency_max = 25.0"]),
    ({"s5": {"root_offset_sensitivity": {"root_offsets": [0.0, 0.3]}}}, ["root_offsets", "innermost 0.3"]),
    ({"s2": {"nu_zeta_identification": {"cross_validation_fold": "odd"}}},
     ["s2.nu_zeta_identification.cross_validation_fold", "another split than fold"]),
    ({"s5": {"root_identification": {"cross_validation_split": "elastic_odd"}}},
     ["s5.root_identification.cross_validation_split", "another split than split_name"]),
    ({"s5": {"root_identification": {"cross_validation_split": "elastic_all"}}},
     ["s5.root_identification.cross_validation_split", "'elastic_all'"]),
    ({"s5": {"response": {"bo105_trim": {"mu": 5}}}}, ["bo105_trim.mu", "<= 1"]),
    ({"limits": {"memory_share": 0.0}}, ["limits.memory_share", "> 0"]),
]


@pytest.mark.parametrize(("change", "expected"), MUTATIONS, ids=[str(m[1][0]) for m in MUTATIONS])
def test_each_bad_value_is_refused_naming_key_value_and_what_is_allowed(change, expected):
    text = refused(C.merge(DEFAULT, change))
    assert "nothing was run" in text
    for piece in expected:
        assert piece in text, (piece, text)


def test_every_problem_is_listed_at_once():
    text = refused(C.merge(DEFAULT, {"s2": {"nu_zeta": -1.0, "zeta_L": math.nan, "zeta_l": 0.0}}))
    assert "s2.nu_zeta" in text and "'zeta_l'" in text and text.count("\n  configuration") >= 2


# ---------------------------------------------------------------- reading files
def test_duplicate_keys_yte_syntax_and_binary_files_are_refused_naming_the_file(tmp_path):
    cases = {
        "dup.yaml": ("s2:\n  nu_zeta: 0.7\n  zeta_L: 0.0\n  nu_zeta: 0.8\n", ["dup.yaml", "line 4", "'nu_zeta'",
                                                                           "first on line 2"]),
        "yte.yaml": ("__use_yte__: true\ns2:\n  nu_zeta: ?0.5 + 0.2\n", ["yte.yaml", "__use_yte__", "refused"]),
        "syntax.yaml": ("s2:\n  grid: [1, 2\n", ["syntax.yaml", "line 3"]),
        "tags.yaml": ("s2: !!python/object/apply:os.system ['true']\n", ["tags.yaml", "python/object"]),
    }
    for name, (text, expected) in cases.items():
        (tmp_path / name).write_text(text)
        with pytest.raises(C.ConfigError) as error:
            C.load(REPO / "config/config.yaml", [tmp_path / name])
        for piece in expected:
            assert piece in str(error.value), (name, piece, str(error.value))
    (tmp_path / "binary.yaml").write_bytes(b"\x89PNG\r\n\x1a\n\x00\x00")
    with pytest.raises(C.ConfigError, match=r"binary.yaml: not a UTF-8 text file \(byte 0"):
        C.load(REPO / "config/config.yaml", [tmp_path / "binary.yaml"])


def test_overlays_and_command_line_values_merge_key_by_key(tmp_path):
    (tmp_path / "o.yaml").write_text("s2:\n  nu_zeta: 0.75\n")
    merged = C.load(REPO / "config/config.yaml", [tmp_path / "o.yaml"], {"s3": {"tuning_rpm": "700"}})
    assert merged["s2"]["nu_zeta"] == 0.75 and merged["s2"]["zeta_L"] == DEFAULT["s2"]["zeta_L"]
    assert merged["s3"]["tuning_rpm"] == 700 and merged["s3"]["label_rpm"] == DEFAULT["s3"]["label_rpm"]
    # Snakemake's --config leaves every scalar a string; typed() restores numbers, keeps strings
    assert C.typed({"a": "0.8", "b": ["1e-3", "2"], "c": "rotorabs/rotors/afdd.yaml", "d": "true"}) == {
        "a": 0.8, "b": [0.001, 2], "c": "rotorabs/rotors/afdd.yaml", "d": True}


# ---------------------------------------------------------------- rotor files
def _rotor_copy(tmp_path, name, edit):
    raw = yaml.safe_load(rotors.path(name).read_text())
    edit(raw)
    path = tmp_path / f"my_{name}.yaml"
    path.write_text(yaml.safe_dump(raw, sort_keys=False))
    return path


ROTOR_MUTATIONS = [
    ("bo105", lambda r: r["parameters"]["EI_lag_nondim"].update(value=-0.02), ["EI_lag_nondim.value", "-0.02"]),
    ("bo105", lambda r: r["parameters"]["n_blades"].update(value=4.5), ["n_blades.value", "4.5", "integer"]),
    ("bo105", lambda r: r["parameters"]["radius"].update(units="in"), ["radius.units", "'in'"]),
    ("bo105", lambda r: r["parameters"]["rotor_speed"].update(units="rpm"), ["rotor_speed.units", "'rpm'"]),
    ("bo105", lambda r: r["parameters"]["lock_number"].update(value=150.0), ["lock_number.value", "150"]),
    ("bo105", lambda r: r["parameters"].update(lag_stifness={"value": 1.0, "units": "1", "source": "x"}),
     ["'lag_stifness'"]),
    ("bo105", lambda r: r["parameters"]["weight"].update(value=math.nan), ["weight.value", "not a finite number"]),
    ("afdd", lambda r: r["parameters"]["lag_damping"].update(value=1.5), ["lag_damping.value", "1.5"]),
    ("afdd", lambda r: r["parameters"]["precone"].update(value=2.0), ["precone.value", "2.0"]),
    ("hart1", lambda r: r["tables"]["structural_1"]["rows"][3].__setitem__(2, -1.0), ["structural_1.rows[3][2]"]),
    ("hart1", lambda r: r["tables"]["structural_1"]["rows"][3].pop(), ["structural_1.rows[3]"]),
    ("hart1", lambda r: r["tables"]["structural_1"]["rows"].reverse(), ["structural_1.rows", "increase"]),
]


@pytest.mark.parametrize(("name", "edit", "expected"), ROTOR_MUTATIONS,
                         ids=[f"{m[0]}-{m[2][0]}" for m in ROTOR_MUTATIONS])
def test_a_rotor_file_anywhere_is_refused_with_its_key(tmp_path, name, edit, expected):
    path = _rotor_copy(tmp_path, name, edit)  # outside the repository: validated all the same
    with pytest.raises(C.ConfigError) as error:
        rotors.load(path)
    text = str(error.value)
    assert str(path) in text
    for piece in expected:
        assert piece in text, (piece, text)
    # and the workflow's configuration check refuses a configuration naming it
    config_text = refused(C.merge(DEFAULT, {"rotors": {name: str(path)}}))
    assert str(path) in config_text and f"rotors.{name}" in config_text and expected[0] in config_text


def test_rotor_yaml_errors_name_the_file_and_line(tmp_path):
    text = rotors.path("bo105").read_text()
    bad = tmp_path / "bad.yaml"
    bad.write_text(text.replace("  n_blades:\n", "  n_blades:\n  n_blades:\n", 1))
    with pytest.raises(C.ConfigError, match=r"bad.yaml: line \d+, column 3: duplicate key 'n_blades'"):
        rotors.load(bad)


def test_a_model_refuses_a_parameter_in_units_it_does_not_read(tmp_path):
    from rotorabs.studies import s3

    path = _rotor_copy(tmp_path, "afdd", lambda r: r["parameters"]["precone"].update(units="deg"))
    rotors.load(path)  # a valid file: precone in deg is what the elastic-blade rotors use
    with pytest.raises(C.ConfigError, match="precone is given in 'deg'; this model reads it in 'rad'"):
        s3.rpm_sweep(np.array([500.0]), rotor=str(path))


# ---------------------------------------------------------------- size of a job
def test_a_grid_too_large_for_the_machine_is_refused_with_its_estimate():
    kwargs = {"a": [0.3, 0.5, 0.7], "zeta_a": [0.3, 0.5], "alpha_m": [0.01, 0.05],
              "alpha_f": {"start": 0.5, "stop": 1.5, "num": 100001}, "nu_zeta": 0.7}
    assert C.grid_cases(kwargs) == (1_200_012, {"a": 3, "zeta_a": 2, "alpha_m": 2, "alpha_f": 100001})
    problem = C.check_grid_size("s2_modal", "rotorabs.studies.s2.modal_sweep", kwargs, 0.5, memory=2**30)
    assert "in rule s2_modal" in problem and "alpha_f 100001" in problem and "1,200,012 cases" in problem
    assert "0.8 GiB" in problem  # 1 200 012 x 700 bytes
    assert C.check_grid_size("s2_modal", "rotorabs.studies.s2.modal_sweep", kwargs, 0.9, memory=2**30) is None


# ---------------------------------------------------------------- solver failures
def test_a_solver_failure_names_study_case_and_parameters_and_writes_nothing(tmp_path):
    from rotorabs.studies import s5_response

    trim = tmp_path / "trim.nc"
    s5_response.bo105_baseline_trim().to_netcdf(trim)
    out = tmp_path / "s5" / "s5_bo105_sweep.nc"
    with pytest.raises(SolverFailure) as error:
        compute_dataset("rotorabs.studies.s5_response.bo105_absorber_sweep",
                        {"a": 0.5, "zeta_a": 5.0, "alpha_m": [1.0], "n_psi": 12, "n_r": 5}, {"trim": str(trim)}, out,
                        title="test", solver="test")
    text = str(error.value)
    for piece in (str(out), "bo105_absorber_sweep", "zeta_a=5", "alpha_m=[1.0]", "case a=0.5, zeta_a=5, alpha_m=1",
                  "LinAlgError"):
        assert piece in text, (piece, text)
    assert not out.exists() and not list(tmp_path.rglob("*.part*"))


def test_a_terminated_job_removes_its_temporary_file(tmp_path):
    """Snakemake stops jobs with SIGTERM: the job exits through Python and its temporary file goes."""
    script = (
        "import sys, time\n"
        "from rotorabs.jobs import start_log\n"
        "from rotorabs.datasets import atomic_path\n"
        f"start_log({str(tmp_path / 'job.log')!r})\n"
        f"with atomic_path({str(tmp_path / 'out.nc')!r}) as tmp:\n"
        "    tmp.write_text('partial')\n"
        "    print(tmp, flush=True)\n"
        "    time.sleep(60)\n"
    )
    job = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True)
    partial = Path(job.stdout.readline().strip())
    assert partial.exists() and partial.name.startswith(".out.") and ".part" in partial.name
    job.send_signal(signal.SIGTERM)
    assert job.wait(timeout=30) == 128 + signal.SIGTERM
    assert not partial.exists() and not (tmp_path / "out.nc").exists()


# ---------------------------------------------------------------- property-based
VALID_CHANGES = st.fixed_dictionaries({}, optional={
    "s2": st.fixed_dictionaries({}, optional={
        "nu_zeta": st.floats(0.3, 1.5), "zeta_L": st.floats(0.0, 0.5),
        "grid": st.fixed_dictionaries({}, optional={
            "alpha_f": st.tuples(st.floats(0.1, 1.0), st.floats(0.05, 2.0), st.integers(2, 500)).map(
                lambda t: {"start": t[0], "stop": t[0] + t[1], "num": t[2]}),
            "alpha_m": st.lists(st.floats(0.0, 0.2), min_size=1, max_size=6)})}),
    "s5": st.fixed_dictionaries({"response": st.fixed_dictionaries({}, optional={
        "bo105_trim": st.fixed_dictionaries({}, optional={"mu": st.floats(0.0, 0.5), "n_harmonics": st.integers(1, 8),
                                                          "n_elements": st.integers(2, 30)})})}),
    "s6": st.fixed_dictionaries({"nonlinear_spring": st.tuples(st.floats(0.5, 20.0), st.floats(0.05, 0.95)).map(
        lambda t: {"t_end": t[0], "t_impulse": t[0] * t[1]})}),
    "figure_files": st.fixed_dictionaries({}, optional={
        "dpi": st.integers(30, 600), "formats": st.sampled_from([["png"], ["pdf"], ["png", "pdf"]])}),
    "limits": st.fixed_dictionaries({"memory_share": st.floats(0.01, 1.0)}),
})


@settings(max_examples=60, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow])
@given(VALID_CHANGES)
def test_random_valid_configurations_validate(change):
    C.validate(C.merge(DEFAULT, change), REPO)


def _leaves(data, path=()):
    if isinstance(data, dict):
        for k, v in data.items():
            yield from _leaves(v, (*path, k))
    elif isinstance(data, list):
        for i, v in enumerate(data):
            yield from _leaves(v, (*path, i))
    else:
        yield path, data


def _mappings(data, path=()):
    if isinstance(data, dict):
        yield path
        for k, v in data.items():
            yield from _mappings(v, (*path, k))


NUMERIC_LEAVES = [p for p, v in _leaves(DEFAULT) if isinstance(v, int | float) and not isinstance(v, bool)]
INTEGER_LEAVES = [p for p, v in _leaves(DEFAULT) if isinstance(v, int) and not isinstance(v, bool)]
MAPPINGS = list(_mappings(DEFAULT))


def _set(config, path, value):
    out = copy.deepcopy(config)
    target = out
    for part in path[:-1]:
        target = target[part]
    target[path[-1]] = value
    return out


INVALID = st.one_of(
    st.tuples(st.sampled_from(NUMERIC_LEAVES), st.sampled_from([math.nan, math.inf, -math.inf, "x", None, [], {}])),
    st.tuples(st.sampled_from(INTEGER_LEAVES), st.floats(0.01, 1e4).filter(lambda v: v != int(v))),
    st.tuples(st.sampled_from(MAPPINGS), st.just("unknown key")),
)


@settings(max_examples=150, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow])
@given(INVALID)
def test_random_invalid_mutations_are_refused_naming_the_key(mutation):
    path, value = mutation
    if value == "unknown key":
        config = copy.deepcopy(DEFAULT)
        target = config
        for part in path:
            target = target[part]
        target["unknown_key_x"] = 1
        expected = "'unknown_key_x'"
    else:
        config = _set(DEFAULT, path, value)
        expected = C.key_text(path)
    assert expected in refused(config)

