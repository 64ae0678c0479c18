"""Study S2: the thesis' statements of Chapter 2 and the rigid column of Table 5-3."""

from pathlib import Path

import numpy as np
import pytest

from rotorabs.claims import default_tolerance, load_thesis_claims
from rotorabs.studies import s2

CLAIMS = load_thesis_claims(Path(__file__).parents[1] / "data" / "thesis_claims.csv")
GRID = dict(a=[0.3, 0.5, 0.7], zeta_a=[0.3, 0.5, 0.7], alpha_m=[0.01, 0.02, 0.03, 0.04, 0.05],
            alpha_f=np.linspace(0.5, 1.5, 201))


@pytest.fixture(scope="module")
def modal():
    return s2.modal_sweep(**GRID)


@pytest.fixture(scope="module")
def table():
    return s2.table_5_3_study(CLAIMS)


def test_modal_dataset_layout(modal):
    assert dict(modal.sizes) == {"a": 3, "zeta_a": 3, "alpha_m": 5, "alpha_f": 201, "mode": 2, "coordinate": 2}
    assert list(modal["mode"].values) == ["lag", "absorber"]
    for name, var in {**modal.data_vars, **modal.coords}.items():
        assert "units" in var.attrs and "long_name" in var.attrs, name
    s = modal["eigenvalue_real"] + 1j * modal["eigenvalue_imag"]
    np.testing.assert_allclose(np.abs(s), modal["frequency"])


def test_lag_damping_never_exceeds_half_the_absorber_damping(modal):
    lag = modal["damping_ratio"].sel(mode="lag")
    ceiling = modal["zeta_a"] / 2
    assert bool((lag <= ceiling * 1.001).all())
    # and the ceiling is (nearly) reached for each zeta_a on the grid (thesis 15, 25, 35 %)
    reached = lag.max(("a", "alpha_m", "alpha_f")) / ceiling
    assert bool((reached > 0.97).all())


def test_damping_is_conserved_between_the_two_modes(modal):
    """Trace of M^-1 C: the sum of decay rates does not depend on the coupling."""
    decay = -modal["eigenvalue_real"].sum("mode")
    M11 = 1 + 3 * modal["alpha_m"] * modal["a"] ** 2
    nu = modal["nu_zeta"]
    expected = (2 * modal["zeta_a"] * modal["alpha_f"] * nu + 2 * modal["zeta_L"] * nu / M11) / 2
    np.testing.assert_allclose(decay.transpose(*expected.dims), expected, rtol=1e-9)


def test_peak_at_tuning_for_the_lightly_damped_absorber(modal):
    lag = modal["damping_ratio"].sel(mode="lag", zeta_a=0.3)
    peak = lag.idxmax("alpha_f")
    assert float(np.abs(peak - 1.0).max()) <= 0.04


def test_1rev_amplitude_range_matches_thesis():
    amp = s2.absorber_amplitude_1rev(**GRID)["absorber_per_lag"]
    # thesis Section 2.5.2: about 0.7 % to 4.3 % R per degree of lag
    assert float(amp.min()) == pytest.approx(0.7, abs=0.05)
    assert float(amp.max()) == pytest.approx(4.3, abs=0.1)


def test_frf_without_absorber_is_the_bare_lag_mode():
    f = np.array([0.2, 0.5, 1.0])
    frf = s2.frequency_response(0.7, 0.3, [0.0, 0.03], 1.0, f)
    bare = frf["lag_amplitude"].sel(alpha_m=0.0)
    np.testing.assert_allclose(bare, 1 / np.abs(0.49 - f**2))
    with_absorber = frf["lag_amplitude"].sel(alpha_m=0.03)
    assert float(with_absorber.sel(frequency=0.5)) < float(bare.sel(frequency=0.5)) * 2


def test_identified_nu_zeta_minimises_the_misfit_and_reproduces_the_rigid_column(table):
    """The identified nu_zeta is the least-squares fit to the thesis rigid column (Table 5-3): moving it
    either way by 1e-3 (1000 times the optimiser's xatol) raises the sum of squared differences, and
    at it every one of the 27 cases is within the claims table's default tolerance (5 % or half a
    unit of the last printed digit) of the thesis."""
    nu = dict(zip(table["nu_zeta_role"].values, table["nu_zeta"].values))
    assert nu["scored"] == 0.7  # scored at the default: thesis Chapter 2, nu_zeta = 0.7 /rev
    nu_j = float(nu["justified"])
    cases = s2.table_5_3_cases(CLAIMS)
    probe = s2.table_5_3(cases, {"below": nu_j - 1e-3, "justified": nu_j, "above": nu_j + 1e-3})
    misfit = (probe["difference"] ** 2).sum("case").values
    assert misfit[1] < misfit[0] and misfit[1] < misfit[2]
    thesis = CLAIMS.set_index("id").loc[table["case"].values, "thesis_value"]
    tol = np.array([default_tolerance(v) for v in thesis])
    np.testing.assert_allclose(100 * table["thesis"].values, thesis.astype(float).values)
    diff = 100 * table["difference"].sel(nu_zeta=nu_j).values  # points of % critical, as the claims
    assert np.all(np.abs(diff) <= tol), diff / tol


def test_table_5_3_rigid_column(table):
    diff = table["difference"]
    at_justified = np.abs(diff.isel(nu_zeta=list(table["nu_zeta_role"].values).index("justified")))
    at_07 = np.abs(diff.sel(nu_zeta=0.7))
    # equations.md: at nu_zeta = 0.7 the whole column is within about 1 point (0.01 in the ratio)
    assert float(at_07.max()) < 0.015
    assert float(at_justified.mean()) < float(at_07.mean())


def test_s2_claims_cover_every_s2_claim(modal, table):
    amp = s2.absorber_amplitude_1rev(**GRID)
    out = s2.claims(modal, amp, table, CLAIMS)
    expected = set(CLAIMS.loc[CLAIMS["study"] == "S2", "id"])
    assert set(out["id"]) == expected
    assert (out["status"] != "not covered").all()
    # every status follows from its own numbers and the claims tolerance; a differing row says why
    numeric = out[out["difference"] != ""]
    ok = np.abs(numeric["difference"].astype(float)) <= numeric["tolerance"].astype(float) + 1e-9
    assert ((numeric["status"] == "reproduced") == ok).all()
    assert (out.loc[out["status"] == "differs", "note"].str.len() > 0).all()


def test_1rev_amplitude_ratio_does_not_depend_on_the_mass_ratio():
    """The absorber row of Eq. 2.16 alone fixes x/zeta.

    ``|x/zeta| = 2 a w / |(alpha_f nu)^2 - w^2 + 2i zeta_a alpha_f nu w|``.
    """
    amp = s2.absorber_amplitude_1rev(0.5, 0.3, [0.01, 0.05], [0.8, 1.2])["absorber_per_lag"]
    np.testing.assert_allclose(amp.sel(alpha_m=0.01), amp.sel(alpha_m=0.05), rtol=1e-12)
    w, wa = 1.0, np.array([0.8, 1.2]) * 0.7
    closed = 2 * 0.5 * w / np.abs(wa**2 - w**2 + 2j * 0.3 * wa * w) * 100 * np.pi / 180
    np.testing.assert_allclose(amp.sel(alpha_m=0.01), closed, rtol=1e-12)
