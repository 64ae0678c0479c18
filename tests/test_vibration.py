"""Beyond the thesis: absorber tuning between the lag frequency and 1/rev, 4/rev hub loads vs lag damping."""

import numpy as np
import pytest

from rotorabs.studies import beyond_vibration as bv
from rotorabs.studies import s5_modes
from rotorabs.studies import s5_response as s5

A = (0.5, 0.7)
ALPHA_F = (1.0, 1.3)


@pytest.fixture(scope="module")
def bo_trim():
    return s5.bo105_baseline_trim()


@pytest.fixture(scope="module")
def small(bo_trim):
    return bv.vibration_sweep(alpha_f=ALPHA_F, a=A, zeta_a=0.3, alpha_m=0.05, trim=bo_trim)


@pytest.fixture(scope="module")
def default(bo_trim):
    return bv.vibration_sweep(trim=bo_trim)


def test_conventions_and_grid(default):
    ds = default
    for name, v in {**ds.coords, **ds.data_vars}.items():
        assert v.attrs.get("units") is not None and v.attrs.get("long_name"), name
    assert ds["hub_forces"].dims == ("alpha_f", "a", "harmonic", "force")
    assert ds["hub_moments"].dims == ("alpha_f", "a", "harmonic", "moment")
    assert ds["hub_forces"].attrs["units"] == "lbf" and ds["hub_moments"].attrs["units"] == "ft lbf"
    af = ds["alpha_f"].values
    assert af[0] == 1.0 and np.isclose(af[-1] * float(ds["nu_lag"]), 1.0)  # lag frequency ... 1/rev
    assert list(ds["harmonic"].values) == [0, 4]
    assert float(ds["harmonic_balance_residual"].max()) < 1e-6


def test_tuned_equals_s5_sweep(bo_trim, small):
    """alpha_f = 1: the S5 sweep (its own absorber set-up, spanwise force summation) gives the same hub loads."""
    ref = s5.bo105_absorber_sweep(a=A, zeta_a=0.3, alpha_m=0.05, trim=bo_trim)
    for name in ("hub_forces", "hub_moments"):
        np.testing.assert_allclose(small[name].sel(alpha_f=1.0).values,
                                   ref[name].sel(zeta_a=0.3, alpha_m=0.05).values, rtol=1e-8)
        np.testing.assert_allclose(small[f"baseline_{name}"].values,
                                   ref[name].sel(a=0.5, zeta_a=0.3, alpha_m=0.0).values, rtol=1e-10)
    stroke = np.abs(ref["absorber_displacement"].sel(zeta_a=0.3, alpha_m=0.05)).max("psi")
    np.testing.assert_allclose(small["absorber_stroke"].sel(alpha_f=1.0).values, stroke.values, rtol=1e-8)


def test_vanishing_absorber_gives_baseline(bo_trim):
    ds = bv.vibration_sweep(alpha_f=(1.0, 1.5), a=(0.5,), alpha_m=1e-7, trim=bo_trim)
    for name in ("hub_forces", "hub_moments"):
        base = ds[f"baseline_{name}"].broadcast_like(ds[name])
        np.testing.assert_allclose(ds[name].values, base.values, rtol=1e-4)
    np.testing.assert_allclose(ds["hub_load_index"].values, float(ds["baseline_hub_load_index"]), rtol=1e-4)


def test_lag_damping_matches_s5_modes(small):
    for af in ALPHA_F:
        ref, _ = s5_modes.lag_damping("bo105", A, 0.3, 0.05, af)
        np.testing.assert_allclose(small["lag_damping_ratio"].sel(alpha_f=af).values,
                                   ref["lag_damping_ratio"].values[:, 0, 0], rtol=1e-12)
    assert abs(float(small["baseline_lag_damping_ratio"])) < 1e-9  # no structural damping in the bare blade


def test_hub_load_index_by_hand():
    assert np.isclose(bv.hub_load_index([3.0, 4.0, 0.0], [0.0, 0.0, 24.0], 2.0), 13.0)


def test_pareto_front_by_hand():
    damping = np.array([0.10, 0.20, 0.15, 0.05, 0.20])
    load = np.array([10.0, 12.0, 11.0, 13.0, 12.5])
    assert bv.pareto_front(damping, load).tolist() == [True, True, True, False, False]


def test_front_is_non_dominated(default):
    ds = default
    z, J = ds["lag_damping_ratio"].values.ravel(), ds["hub_load_index"].values.ravel()
    front = ds["on_front"].values.ravel().astype(bool)
    assert front.any()
    for k in range(len(z)):
        dominated = np.any((z >= z[k]) & (J <= J[k]) & ((z > z[k]) | (J < J[k])))
        assert dominated != front[k]
    # the most damped and the least loaded cases are always on the front
    assert front[np.argmax(z)] and front[np.argmin(J)]


def test_findings(default):
    ds = default
    f = bv.findings(ds)
    assert list(f.columns) == ["id", "quantity", "value", "unit", "note"]
    rows = f.set_index("id")
    ok = ds["lag_damping_ratio"] >= bv.REQUIRED_DAMPING
    best = float(ds["hub_load_index"].where(ok).min())
    j0 = float(ds["baseline_hub_load_index"])
    assert np.isclose(rows.loc["vibration.best.load_index", "value"], best, rtol=1e-3)
    assert np.isclose(rows.loc["vibration.best.vs_baseline", "value"], 100 * (best / j0 - 1), rtol=1e-3, atol=1e-3)
    assert rows.loc["vibration.best.damping", "value"] >= bv.REQUIRED_DAMPING
    assert rows.loc["vibration.answer", "value"] == float(best < j0)
    # an impossible damping requirement: no case qualifies, the answer is no
    assert bv.findings(ds, required_damping=2.0).set_index("id").loc["vibration.answer", "value"] == 0.0
