"""Study S3 layer: datasets, stability table, sensitivity and claims of the ground-resonance sweeps."""

import re
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
import yaml

from rotorabs import rotors
from rotorabs.claims import load_thesis_claims
from rotorabs.datasets import check_conventions
from rotorabs.studies import s3

REPO = Path(__file__).resolve().parents[1]
CLAIMS_CSV = REPO / "data/thesis_claims.csv"
CLAIMS = load_thesis_claims(CLAIMS_CSV)
RPM = np.linspace(500, 1000, 201)


@pytest.fixture(scope="module")
def baseline():
    return s3.rpm_sweep(RPM)  # default rotor: the package AFDD rotor


@pytest.fixture(scope="module")
def sweep():
    return s3.rpm_sweep(RPM, [0.3, 0.5, 0.7], [0.3, 0.5], [0.01, 0.03, 0.05])


def test_rotor_by_name_path_object_or_mapping(baseline):
    path = rotors.path("afdd")
    for rotor in ("afdd", path, str(path), rotors.load("afdd"), yaml.safe_load(path.read_text())):
        xr.testing.assert_identical(s3.rpm_sweep(RPM, rotor=rotor), baseline)


def test_user_rotor_file_is_read(tmp_path):
    """A user rotor file with a stiffer lag flexure gives the sensitivity study's factor-1.1 row."""
    raw = yaml.safe_load(rotors.path("afdd").read_text())
    raw["parameters"]["lag_frequency_nonrotating"]["value"] *= 1.1
    user = tmp_path / "stiff_lag.yaml"
    user.write_text(yaml.safe_dump(raw))
    stiff = s3.rpm_sweep(RPM, rotor=user)
    sens = s3.baseline_sensitivity(RPM, [1.0], rotor=str(user))
    np.testing.assert_allclose(sens["min_decay_rate"].sel(factor=1.0), float(stiff["decay_rate"].min()), rtol=1e-12)
    nominal = s3.baseline_sensitivity(RPM, [1.1])
    np.testing.assert_allclose(float(stiff["decay_rate"].min()),
                               nominal["min_decay_rate"].sel(factor=1.1, parameter="lag_frequency_nonrotating"),
                               rtol=1e-12)


def test_uniform_blade_flap_inertia_is_the_rotor_notes_value(baseline, tmp_path):
    """Table C-1's blade mass as a uniform blade from e to R: the rotor file's notes quote 36.7 g m^2 (by hand)."""
    note = next(n for n in rotors.load("afdd").notes if "uniform 209 g blade" in n)
    quoted = float(re.search(r"= ([\d.]+) g m\^2", note.split("M_b (R - e)^2 / 3")[1]).group(1))
    assert baseline["uniform_blade_flap_inertia"].attrs["units"] == "kg m2"
    np.testing.assert_allclose(float(baseline["uniform_blade_flap_inertia"]), quoted / 1000, rtol=2e-3)
    raw = yaml.safe_load(rotors.path("afdd").read_text())
    raw["parameters"]["blade_mass"]["value"] = 0.3
    raw["parameters"]["hinge_offset"]["value"] = 0.011
    user = tmp_path / "heavy.yaml"
    user.write_text(yaml.safe_dump(raw))
    np.testing.assert_allclose(float(s3.rpm_sweep(RPM[:3], rotor=user)["uniform_blade_flap_inertia"]),
                               0.3 * 0.8**2 / 3, rtol=1e-12)


def test_dataset_layout_and_masking(sweep, baseline):
    check_conventions(sweep)
    assert dict(sweep.sizes) == {"a": 3, "zeta_a": 2, "alpha_m": 3, "rpm": 201, "mode": 8}
    # no absorber: its modes carry no values; past the static divergence nothing does
    assert bool(baseline["decay_rate"].sel(mode="regressing_absorber").isnull().all())
    past = sweep["rpm"] > float(sweep["divergence_rpm"])
    assert bool(sweep["decay_rate"].where(past).isnull().all())
    assert bool((sweep["diverged"].where(past, 1) == 1).all())
    assert 880 < float(sweep["divergence_rpm"]) < 950


def test_alpha_f_is_one_at_the_tuning_speed(sweep):
    np.testing.assert_allclose(sweep["alpha_f"].isel(a=0, zeta_a=0, alpha_m=0).interp(rpm=750.0), 1.0, rtol=1e-3)
    # alpha_f falls with rotor speed (Eq. 3.84): the spring is fixed, the lag frequency rises
    af = sweep["alpha_f"].isel(a=0, zeta_a=0, alpha_m=0).dropna("rpm")
    assert bool((af.diff("rpm") < 0).all())


def test_baseline_lag_roll_instability_near_750_rpm(baseline):
    table_rpm = float(baseline["decay_rate"].min("mode").idxmin("rpm"))
    assert 700 <= table_rpm <= 800
    assert float(baseline["decay_rate"].min()) < 0
    lag, roll = (baseline["frequency"].sel(mode=m).interp(rpm=table_rpm) for m in ("regressing_lag", "body_roll"))
    assert abs(float(lag) - float(roll)) < 0.5  # coalescence


def test_stability_table_and_claims(sweep, baseline):
    table = s3.stability_table(sweep, baseline)
    assert len(table) == 18
    assert (table["baseline_min_decay_rate_per_s"] < 0).all()
    window = [c for c in table.columns if c.endswith("_rpm_per_s") and c != "min_decay_rate_per_s"]
    assert window, "the coalescence-window margin is reported"
    # the thesis' exceptional case is the one with the least margin near the coalescence
    weakest = table.sort_values(window[0]).iloc[0]
    assert (weakest.a, weakest.zeta_a, weakest.alpha_m) == (0.3, 0.5, 0.01)
    out = s3.claims(sweep, baseline, CLAIMS).set_index("id")
    from_path = s3.claims(sweep, baseline, CLAIMS_CSV).set_index("id")  # the workflow passes the CSV path
    assert from_path.equals(out)
    assert out.loc["S3.baseline.instability_rpm", "status"] == "reproduced"
    assert float(out.loc["S3.cases_stabilized", "computed_value"]) == table["instability_removed"].sum()


def test_baseline_sensitivity_moves_the_instability(baseline):
    sens = s3.baseline_sensitivity(RPM, [0.9, 1.0, 1.1])
    nominal = float(baseline["decay_rate"].min("mode").min("rpm"))
    np.testing.assert_allclose(sens["min_decay_rate"].sel(factor=1.0), nominal)
    # a stiffer lag flexure moves the coalescence to a higher speed
    where = sens["rpm_at_min"].sel(parameter="lag_frequency_nonrotating")
    assert float(where.sel(factor=1.1)) > float(where.sel(factor=0.9))
    # more lag damping reduces the instability
    depth = sens["min_decay_rate"].sel(parameter="lag_damping")
    assert float(depth.sel(factor=1.1)) > float(depth.sel(factor=0.9))
