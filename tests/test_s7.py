"""S7: energy per cycle (Eq. 7.1), closed form vs time integration, power map."""

import numpy as np
import pytest

from rotorabs.claims import load_thesis_claims
from rotorabs.studies import s7


@pytest.fixture(scope="module")
def energy():
    return s7.energy(n_revolutions=25, n_per_rev=400)


def test_inputs_from_table_c2(energy):
    assert float(energy["blade_mass"]) == pytest.approx(0.135 * 16.2)
    assert float(energy["absorber_mass"]) == pytest.approx(0.05 * 0.135 * 16.2)
    # c_a = 2 zeta_a m_a alpha_f nu_zeta Omega
    assert float(energy["damper_constant"]) == pytest.approx(2 * 0.3 * 0.05 * 0.135 * 16.2 * 0.7 * 40.12)


def test_closed_form_equals_time_integration(energy):
    E = float(energy["energy_per_cycle"])
    assert float(energy["energy_per_cycle_simulated"]) == pytest.approx(E, rel=1e-4)
    # energy balance: the lag moment's work is what the damper dissipates (zeta_L = 0)
    assert float(energy["energy_input_simulated"]) == pytest.approx(E, rel=1e-4)
    assert float(energy["simulated_absorber_amplitude"]) == pytest.approx(float(energy["absorber_amplitude"]),
                                                                           rel=1e-4)
    lag = energy["lag"].values
    assert 0.5 * (lag.max() - lag.min()) == pytest.approx(1.0, rel=1e-4)


def test_power_and_alternative_damper(energy):
    E = float(energy["energy_per_cycle"])
    assert float(energy["power_thesis_frequency"]) == pytest.approx(E * 6.6 * s7.FT_LBF_TO_J)
    # the 1/rev-referenced damper constant scales the energy by 1 / (alpha_f nu_zeta)
    assert float(energy["energy_per_cycle_c_at_1rev"]) == pytest.approx(E / 0.7)


def test_power_map_matches_single_case(energy):
    m = s7.power_map([0.3, 0.7], [0.3, 0.5], [0.03, 0.05], np.linspace(0.5, 1.5, 11))
    assert float(m["energy_per_cycle"].sel(a=0.7, zeta_a=0.3, alpha_m=0.05, alpha_f=1.0)) == pytest.approx(
        float(energy["energy_per_cycle"]))
    # stroke per degree does not depend on alpha_m, so the energy is proportional to it
    ratio = m["energy_per_cycle"].sel(alpha_m=0.05) / m["energy_per_cycle"].sel(alpha_m=0.03)
    np.testing.assert_allclose(ratio, 0.05 / 0.03, rtol=1e-10)
    for name in m.variables:
        assert {"units", "long_name"} <= set(m[name].attrs)


def test_claim_rows_from_eq_7_1(energy):
    """Eq. 7.1 by hand: E = pi c_a Omega X^2 with c_a from Table C-2 and X from the time integration."""
    table = s7.claims(energy, load_thesis_claims("data/thesis_claims.csv")).set_index("id")
    assert list(table.index) == ["S7.energy_per_cycle", "S7.power"]
    m_a, Om = 0.05 * 0.135 * 16.2, 40.12
    c_a = 2 * 0.3 * m_a * 0.7 * Om  # zeta_a = 0.3, omega_a = alpha_f nu_zeta Omega
    X = float(energy["simulated_absorber_amplitude"])
    E = np.pi * c_a * Om * X**2
    row = table.loc["S7.energy_per_cycle"]
    assert float(row["computed_value"]) == pytest.approx(E, rel=1e-3)
    # the status follows the claims tolerance (5 % of the thesis' 120 ft-lb), not a pinned outcome
    assert row["status"] == ("reproduced" if abs(E - 120) <= 0.05 * 120 else "differs")
    ft_lbf_in_J = 0.3048 * 0.45359237 * 9.80665
    power = table.loc["S7.power"]
    assert float(power["computed_value"]) == pytest.approx(E * 6.6 * ft_lbf_in_J, rel=1e-3)
    assert power["status"] == ("reproduced" if abs(E * 6.6 * ft_lbf_in_J - 1000) <= 50 else "differs")
