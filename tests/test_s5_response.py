"""S5 part 2 study layer: trim datasets, absorber sweeps, waterbed FRF, tables, claims."""

from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import xarray as xr

from rotorabs import rotors
from rotorabs.claims import COLUMNS, load_thesis_claims
from rotorabs.datasets import combine_complex
from rotorabs.models.blade import loads, trim
from rotorabs.studies import s5_modes
from rotorabs.studies import s5_response as s5
from rotorabs.studies.s5 import claims as s5_claims

CLAIMS_CSV = Path(__file__).resolve().parents[1] / "data" / "thesis_claims.csv"
CLAIMS = load_thesis_claims(CLAIMS_CSV)
SWEEP_KW = dict(zeta_a=0.3, alpha_m=(1e-6, 0.05), n_psi=36, n_r=11)


def _check_units(ds):
    for name, v in {**ds.coords, **ds.data_vars}.items():
        assert v.attrs.get("units") is not None and v.attrs.get("long_name"), name


@pytest.fixture(scope="module")
def bo_trim():
    return s5.bo105_baseline_trim()


@pytest.fixture(scope="module")
def bo_sweep(bo_trim):
    return s5.bo105_absorber_sweep(a=(0.5, 0.7), trim=bo_trim, **SWEEP_KW)


@pytest.fixture(scope="module")
def hart_trim():
    return s5.hart1_baseline_trim(n_elements=10)


@pytest.fixture(scope="module")
def hart_sweep(hart_trim):
    return s5.hart1_absorber_sweep(alpha_m=0.05, trim=hart_trim, n_elements=10, n_psi=36, n_r=11)


def test_rotor_by_path_or_object(bo_trim, bo_sweep):
    """The package rotor given by file path (as a workflow job does) or as a loaded Rotor: same datasets."""
    xr.testing.assert_identical(s5.bo105_baseline_trim(rotor=rotors.path("bo105")), bo_trim)
    sweep = s5.bo105_absorber_sweep(a=(0.5, 0.7), trim=bo_trim, rotor=rotors.load("bo105"), **SWEEP_KW)
    xr.testing.assert_identical(sweep, bo_sweep)


def test_trim_datasets(bo_trim, hart_trim):
    for ds in (bo_trim, hart_trim):
        _check_units(ds)
        assert float(ds.max_residual) < 1e-9 and np.abs(ds.residual).max() < 1e-9
        assert 1 <= int(ds.iterations) <= 10
    assert list(bo_trim.quantity.values) == list(trim.UNKNOWNS)
    assert list(hart_trim.quantity.values) == list(trim.UNKNOWNS[:5])  # the angles (degree); the thrust apart
    assert hart_trim.tail_rotor_thrust.attrs["units"] == "lbf" and bo_trim.quantity.attrs["units"] == "1"
    # HART I notional weight: C_W of 3300 N; the thrust carries it
    # (the untrimmed horizontal tail, alpha_ht = -alpha_s, adds a download of about 15 % of C_W)
    assert float(hart_trim.thrust_coefficient) == pytest.approx(float(hart_trim.vehicle_weight_coefficient), rel=0.25)
    assert float(hart_trim.tail_rotor_thrust) > 0
    t52 = s5.table_5_2_frame(bo_trim, CLAIMS)
    assert list(t52.thesis) == [9.7, 2.0, -7.9, 4.7, -2.7, 3.4]
    assert np.allclose(t52.difference, t52.computed - t52.thesis, atol=0.011)
    assert list(s5.table_5_4_frame(hart_trim, CLAIMS).thesis) == [6.0, 2.3, -6.45, 5.0, -5.0, 220.0]


def test_sweep_layout_and_units(bo_sweep):
    _check_units(bo_sweep)
    assert bo_sweep["root_drag_shear"].dims == ("a", "zeta_a", "alpha_m", "psi")
    assert bo_sweep["drag_shear"].dims == ("a", "zeta_a", "alpha_m", "psi", "r")
    assert bo_sweep["hub_forces"].dims == ("a", "zeta_a", "alpha_m", "harmonic", "force")
    assert bo_sweep["hub_moments"].dims == ("a", "zeta_a", "alpha_m", "harmonic", "moment")
    assert list(bo_sweep.alpha_m.values) == [0.0, 1e-6, 0.05]
    assert bo_sweep.psi.attrs["units"] == "degree" and bo_sweep.root_lag_moment.attrs["units"] == "ft lbf"
    assert float(bo_sweep.harmonic_balance_residual.max()) < 1e-9
    # the baseline is the same for every (a, zeta_a) and has no absorber motion
    base = bo_sweep.sel(alpha_m=0.0)
    assert np.allclose(base.tip_lag.isel(a=0), base.tip_lag.isel(a=1))
    assert np.all(base.absorber_displacement == 0)
    # shears vanish at the tip; root values are the r = 0 column
    assert np.abs(bo_sweep.drag_shear.isel(r=-1)).max() < 1e-9
    assert np.allclose(bo_sweep.root_radial_shear, bo_sweep.radial_shear.isel(r=0))


def test_baseline_is_the_small_absorber_limit(bo_sweep):
    base, tiny = bo_sweep.sel(alpha_m=0.0), bo_sweep.sel(alpha_m=1e-6)
    for name in ("tip_flap", "tip_lag", "root_drag_shear", "root_flap_moment", "root_radial_shear"):
        scale = float(np.abs(base[name]).max())
        assert float(np.abs(tiny[name] - base[name]).max()) < 1e-4 * scale, name
    big = bo_sweep.sel(alpha_m=0.05, a=0.7)
    assert float(np.ptp(big.absorber_displacement.values)) > 0.01  # a tuned absorber at 0.7 R moves


def test_baseline_hub_loads_are_the_trim(bo_trim, bo_sweep):
    """The sweep's steady hub loads at the held controls are those of the trim (independent
    re-solution), so the trim residuals vanish with them."""
    setup = s5.RotorSetup("bo105", 6, 8)
    steady = {k: bo_sweep[f"hub_{k}"].sel(alpha_m=0.0, harmonic=0).isel(a=0, zeta_a=0).values
              for k in ("forces", "moments")}
    assert bo_sweep.hub_forces.attrs["units"] == "lbf" and bo_sweep.hub_moments.attrs["units"] == "ft lbf"
    F = steady["forces"] / setup.disk
    M = steady["moments"] * setup.force / setup.moment / setup.disk
    assert np.allclose(F, bo_trim.hub_force_coefficient.values, rtol=1e-6, atol=1e-10)
    assert np.allclose(M, bo_trim.hub_moment_coefficient.values, rtol=1e-6, atol=1e-10)


def test_hub_loads_only_steady_and_nb_per_rev(bo_sweep):
    """Identical blades: the summed hub loads carry only 0 and 4k/rev (Eq. 5.44)."""
    c = np.concatenate([bo_sweep.hub_forces_fourier.values, bo_sweep.hub_moments_fourier.values],
                       axis=-1)  # (..., 2 nb + 1, 6) up to nb/rev
    scale = np.abs(c).max()
    assert np.abs(c[..., 1:7, :]).max() < 1e-9 * scale  # 1/rev ... 3/rev vanish
    assert np.abs(c[..., 7:9, :]).max() > 1e-4 * scale
    # directly from one blade's root loads
    psi = np.linspace(0, 2 * np.pi, 48, endpoint=False)
    root = {k: np.cos(3 * psi) + 0.3 * np.sin(psi + k2) for k2, k in enumerate(("u", "v", "w", "flap", "lag",
                                                                                   "torsion"))}
    F, M = loads.hub_loads(root, psi, 4)
    cf = loads.fourier(np.hstack([F, M]), psi, 6)
    assert np.abs(cf[1:7]).max() < 1e-12 and np.abs(cf[9:]).max() < 1e-12


def test_hart_sweep(hart_sweep):
    _check_units(hart_sweep)
    assert list(hart_sweep.alpha_m.values) == [0.0, 0.05]
    amp = 50 * float(np.ptp(hart_sweep.absorber_displacement.sel(alpha_m=0.05).values))
    assert 0.1 < amp < 5.0


def test_waterbed_frf():
    ds = s5.waterbed_frf(n_frequency=501, n_fine=201, aerodynamics=False)
    _check_units(ds)
    H = combine_complex(ds, "frf")
    # static limit: the flexibility of the blade (same for both systems within the mass change)
    assert np.allclose(H.isel(frequency=0).imag, 0.0, atol=1e-14)
    # passivity without aerodynamics: the drive-point FRF absorbs power, Im H <= 0
    with_abs = H.sel(alpha_m=0.05)
    for d in ("lag", "flap"):
        assert float(with_abs.sel(output=d, input=d).imag.max()) < 1e-12
    # energy per cycle: input power of the tip lag force = power dissipated in the absorber damper
    setup = s5.RotorSetup("bo105", 6, 8)
    system = setup.system(0.05, 0.7, 0.3)
    b = system.beam
    tip = int(np.flatnonzero(b.free == b.dof("lag", 0, -1))[0])
    w = 0.6
    Z = system.K - w**2 * system.M + 1j * w * system.C
    f = np.zeros(system.M.shape[-1])
    f[tip] = 1.0
    X = np.linalg.solve(Z, f)
    p_in = -0.5 * w * np.imag(np.conj(f) @ X)
    c_abs = float(system.absorber.damping)
    assert p_in == pytest.approx(0.5 * w**2 * c_abs * abs(X[-1]) ** 2, rel=1e-8)
    # the absorber pushes the first lag peak down, as designed
    lag = ds.frf_magnitude.sel(output="lag", input="lag")
    band = (ds.frequency > 0.3) & (ds.frequency < 1.2)
    assert float(lag.sel(alpha_m=0.05).where(band).max()) < 0.3 * float(lag.sel(alpha_m=0.0).where(band).max())


def test_percentages_and_claims(bo_trim, bo_sweep, hart_trim, hart_sweep):
    frame = s5.percentages_frame(bo_sweep, hart1_sweep=hart_sweep)
    assert {"key", "thesis", "computed", "difference", "claim"} <= set(frame.columns)
    row = frame.set_index("key").loc["root_drag_shear_case"]
    p = np.ptp(bo_sweep.root_drag_shear.sel(a=0.7, zeta_a=0.3).values, axis=-1)
    assert row.computed == pytest.approx(100 * (p[-1] / p[0] - 1), abs=0.01)
    # "for most cases ... less than 10 %": the median of the |changes| (numpy on the raw sweep), with the
    # largest change kept as a row of its own
    radial = np.ptp(bo_sweep.root_radial_shear.values, axis=-1)
    change = np.abs(100 * (radial[..., 1:] / radial[..., :1] - 1))
    by_key = frame.set_index("key")
    assert by_key.loc["root_radial_shear_median", "computed"] == pytest.approx(np.median(change), abs=0.01)
    assert by_key.loc["root_radial_shear_median", "claim"] == "S5.root_radial_shear.max_change"
    assert by_key.loc["root_radial_shear_max", "computed"] == pytest.approx(change.max(), abs=0.01)
    assert by_key.loc["root_radial_shear_max", "claim"] == ""
    claims = pd.DataFrame(s5.claim_rows(bo_trim, bo_sweep, hart_trim, hart_sweep, CLAIMS_CSV), columns=COLUMNS)
    assert set(claims.status) <= {"reproduced", "differs"}
    radial_note = claims.set_index("id").loc["S5.root_radial_shear.max_change", "note"]
    assert f"{int((change < 10).sum())} of {change.size} cases within 10 %" in radial_note
    s5_ids = set(CLAIMS.loc[CLAIMS.study == "S5", "id"])
    structure = {i for i in s5_ids if i.startswith(("S5.table5-3.", "S5.table5-5.", "S5.table5-6.",
                                                    "S5.stiffness_ratio.", "S5.constant_spring_static."))}
    assert set(claims.id) == s5_ids - structure
    assert (claims.loc[claims.status == "differs", "note"].str.len() > 40).all()
    # the one S5 claims table: both parts, every claim computed
    tables = s5_modes.table_5_5(n_elements=6), s5_modes.table_5_3_elastic(), s5_modes.table_5_6(n_elements=6)
    table = s5_claims(*tables, bo_trim, bo_sweep, hart_trim, hart_sweep, CLAIMS_CSV)
    assert list(table.columns) == COLUMNS
    assert list(table.id) == list(CLAIMS.loc[CLAIMS.study == "S5", "id"])
    assert "not covered" not in set(table.status)
    by = table.set_index("id")
    assert by.loc["S5.table5-2.theta_75", "computed_value"] == pytest.approx(
        float(bo_trim.computed.sel(quantity="theta_75")), rel=1e-3)
