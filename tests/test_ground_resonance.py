"""S3 ground resonance: derivation vs Appendix A, classic limits, Floquet check, thesis numbers.

Appendix A entries checked symbolically (thesis notation; ``a`` here is the absorber
distance from the hinge / (R - e); in the absorber rows the thesis writes ``a - e``
and ``a`` with ``a`` measured from the hub centre, which is our ``a`` and ``a + e``):

* mass: M11 = M22 = M33 = M44 = 1 + 3 alpha_m a^2, M55 = M66 = 1,
  M18 = -M27 = -[(1 + 3 alpha_m a^2) + (S* + 3 alpha_m a)(e + h beta_0)], M72 = M27, M81 = M18,
  M37 = M48 = M73 = M84 = h (S* + 3 alpha_m a) + beta_0 (1 + 3 alpha_m a^2),
  M58 = -M67 = h - e beta_0;
* damping (inertial): C12 = -C21 = C34 = -C43 = 2 (1 + 3 alpha_m a^2),
  C13 = C24 = -C31 = -C42 = -2 beta_0 (1 + 3 alpha_m a^2), C17 = C28 = -C71 = -C82 =
  2 [1 + e S* + 3 alpha_m a (a + e)], C33 = C44 = C_zeta / (I_beta Omega), C35 = C46 =
  -6 alpha_m a, C53 = C64 = 2 a (thesis 2 (a - e)), C55 = C66 = 2 zeta_a alpha_f nu_zeta,
  C56 = -C65 = 2, C57 = C68 = 2 beta_0 (a + e) (thesis 2 a beta_0), C77 = 2 C_x / (N_b I_beta
  Omega), C88 likewise;
* stiffness: K11 = K22 = nu_beta^2 - 1 + 3 alpha_m e a, K14 = -K23 = -2 beta_0 (1 + 3 alpha_m a^2),
  K32 = -K41 = 2 beta_0 (1 + 3 alpha_m a^2), K33 = K44 = nu_zeta^2 - 1 - 3 alpha_m a^2 +
  3 alpha_m e a, K34 = -K43 = C_zeta / (I_beta Omega), K36 = -K45 = -6 alpha_m a,
  K54 = -K63 = 2 a, K55 = K66 = (alpha_f nu_zeta)^2 - 1, K56 = -K65 = 2 zeta_a alpha_f nu_zeta,
  K77 = 2 k_x / (N_b I_beta Omega^2), K88 likewise;
* aerodynamic: Ca11 = Ca22 = gamma / 8, Ca31 = Ca42 = gamma (lambda/3 - theta/8),
  Ca33 = Ca44 = gamma (C_d0/(4 a) + theta lambda / 6), Ca18 = -Ca27 = -gamma (1/8 +
  h beta_0 / 6) (h by R in the aerodynamic terms), Ka12 = -Ka21 = gamma / 8,
  Ka32 = -Ka41 = gamma (lambda/3 - theta/8), Ka34 = -Ka43 = Ca33.
"""

import itertools

import numpy as np
import pytest
import sympy as sp
import yaml

from rotorabs import floquet, rotors
from rotorabs.derivations import ground_resonance as der
from rotorabs.linear import modal_analysis, state_matrix
from rotorabs.models import ground_resonance as gr

ROTOR = yaml.safe_load(rotors.path("afdd").read_text())
P = {str(p): p for p in der.PARAMETERS}
a, zeta_a, alpha_m, alpha_f = P["a"], P["zeta_a"], P["alpha_m"], P["alpha_f"]
nu_b, nu_z, c_z, e, h = P["nu_beta"], P["nu_zeta"], P["c_zeta"], P["e"], P["h"]
S, b0, gam, th, lam, cda = P["s_beta"], P["beta_0"], P["gamma"], P["theta_0"], P["lambda_i"], \
    P["cd_a"]
RPM = np.linspace(200, 1000, 321)


@pytest.fixture(scope="module")
def d():
    return der.derive()


def _check(mat, entries):
    for (i, j), expected in entries.items():
        assert sp.simplify(mat[i - 1, j - 1] - expected) == 0, f"entry {i}{j}: {mat[i - 1, j - 1]}"


def test_appendix_a_mass(d):
    m1 = 1 + 3 * alpha_m * a**2
    m18 = -(m1 + (S + 3 * alpha_m * a) * (e + h * b0))
    m37 = h * (S + 3 * alpha_m * a) + b0 * m1
    _check(d["M"], {(1, 1): m1, (2, 2): m1, (3, 3): m1, (4, 4): m1, (5, 5): 1, (6, 6): 1,
                    (1, 8): m18, (2, 7): -m18, (7, 2): -m18, (8, 1): m18,
                    (3, 7): m37, (4, 8): m37, (7, 3): m37, (8, 4): m37,
                    (5, 8): h - e * b0, (6, 7): e * b0 - h})
    # rows 1-4 and 7-8 are symmetric (same scaling); absorber rows are divided by m_a
    W = sp.diag(1, 1, 1, 1, 3 * alpha_m, 3 * alpha_m, 1, 1)
    assert sp.simplify(W * d["M"] - (W * d["M"]).T) == sp.zeros(8, 8)


def test_appendix_a_damping_and_stiffness(d):
    m1 = 1 + 3 * alpha_m * a**2
    c17 = 2 * (1 + e * S + 3 * alpha_m * a * (a + e))
    ca = 2 * zeta_a * alpha_f * nu_z
    _check(d["C_inertial"], {
        (1, 2): 2 * m1, (2, 1): -2 * m1, (3, 4): 2 * m1, (4, 3): -2 * m1,
        (1, 3): -2 * b0 * m1, (2, 4): -2 * b0 * m1, (3, 1): 2 * b0 * m1, (4, 2): 2 * b0 * m1,
        (1, 7): c17, (2, 8): c17, (7, 1): -c17, (8, 2): -c17,
        (3, 3): c_z, (4, 4): c_z, (3, 5): -6 * alpha_m * a, (4, 6): -6 * alpha_m * a,
        (5, 3): 2 * a, (6, 4): 2 * a, (5, 5): ca, (6, 6): ca, (5, 6): 2, (6, 5): -2,
        (5, 7): 2 * b0 * (a + e), (6, 8): 2 * b0 * (a + e), (7, 7): P["c_x"], (8, 8): P["c_y"]})
    _check(d["K_inertial"], {
        (1, 1): nu_b**2 - 1 + 3 * alpha_m * e * a, (2, 2): nu_b**2 - 1 + 3 * alpha_m * e * a,
        (1, 4): -2 * b0 * m1, (2, 3): 2 * b0 * m1, (3, 2): 2 * b0 * m1, (4, 1): -2 * b0 * m1,
        (3, 3): nu_z**2 - m1 + 3 * alpha_m * e * a, (4, 4): nu_z**2 - m1 + 3 * alpha_m * e * a,
        (3, 4): c_z, (4, 3): -c_z, (3, 6): -6 * alpha_m * a, (4, 5): 6 * alpha_m * a,
        (5, 4): 2 * a, (6, 3): -2 * a, (5, 5): (alpha_f * nu_z) ** 2 - 1,
        (6, 6): (alpha_f * nu_z) ** 2 - 1, (5, 6): ca, (6, 5): -ca,
        (7, 7): P["k_x"], (8, 8): P["k_y"]})


def test_appendix_a_aerodynamics(d):
    ca33 = gam * (cda / 4 + th * lam / 6)
    ca31 = gam * (lam / 3 - th / 8)
    ca18 = -gam * (sp.Rational(1, 8) + h / (1 + e) * b0 / 6)
    _check(d["Ca"], {(1, 1): gam / 8, (2, 2): gam / 8, (3, 1): ca31, (4, 2): ca31,
                     (3, 3): ca33, (4, 4): ca33, (1, 8): ca18, (2, 7): -ca18})
    _check(d["Ka"], {(1, 2): gam / 8, (2, 1): -gam / 8, (3, 2): ca31, (4, 1): -ca31,
                     (3, 4): ca33, (4, 3): -ca33})
    # the absorber equation has no aerodynamic terms (thesis Section 3.3.6)
    assert all(d["Ca"][i, j] == 0 and d["Ka"][i, j] == 0 for i in (4, 5) for j in range(8))


def test_documented_differences_from_appendix_a(d):
    """Entries where the derivation differs from the legible thesis entries (reported)."""
    # gyroscopic body coupling keeps the blade mass inboard of the hinge: e^2 (M* + 3 alpha_m)
    assert sp.simplify(d["C_inertial"][6, 7] - 2 * (1 + 3 * alpha_m * a**2) - 4 * e * (
        S + 3 * alpha_m * a) - 2 * e**2 * (P["m_b"] + 3 * alpha_m)) == 0
    # no beta_0-free absorber/flap stiffness coupling of the body (thesis K72, K76 differ)
    assert d["K_inertial"][6, 1] == 0 and d["K_inertial"][6, 5] == 0
    # blade aerodynamics without hinge offset: no e/6 shear-transfer term in Ca72
    assert sp.simplify(d["Ca"][6, 1].subs(b0, 0) - gam / 8) == 0


def test_no_absorber_limit_is_the_classic_rotor_body_system(d):
    """alpha_m = 0: Coleman/Deutsch-type equations (Johnson, Helicopter Theory, Sec. 12.4).

    Cyclic lag: zeta_1c** + c zeta_1c* + 2 zeta_1s* + (nu^2 - 1) zeta_1c + c zeta_1s
    + (S* h) alpha_x** = 0 (hub in-plane acceleration h alpha**, with beta_0 = 0); the
    absorber does not act on the rotor or the body.
    """
    sub = {alpha_m: 0, b0: 0}
    M, C, K = (d[k].subs(sub) for k in ("M", "C_inertial", "K_inertial"))
    assert M[2, 2] == 1 and C[2, 3] == 2 and C[2, 2] == c_z and K[2, 3] == c_z
    assert sp.simplify(K[2, 2] - (nu_z**2 - 1)) == 0
    assert sp.simplify(M[2, 6] - S * h) == 0 and sp.simplify(M[3, 7] - S * h) == 0
    assert sp.simplify(M[6, 6] - (P["i_x"] + 1 + 2 * e * S + e**2 * P["m_b"] + 2 * h**2 * P["m_b"])) == 0
    for mat in (M, C, K):
        assert all(mat[i, j] == 0 for i in (0, 1, 2, 3, 6, 7) for j in (4, 5))


def _params(rpm, **over):
    p = gr.rotor_parameters(ROTOR, rpm)
    af, _ = gr.absorber_frequency_ratio(ROTOR, rpm)
    p.update(a=0.5, zeta_a=0.3, alpha_m=0.03, alpha_f=af)
    p.update(over)
    return p


@pytest.mark.parametrize("nb", [3, 4])
def test_floquet_of_rotating_system_contains_the_multiblade_eigenvalues(nb):
    """Independent check: all-blade periodic equations (no MBC) vs the 8 x 8 system."""
    p = _params(700.0, beta_0=0.04, theta_0=0.08, lambda_i=0.03, i_x=1.5 * 3 / nb,
                i_y=5.0 * 3 / nb)

    def A(psi):
        return state_matrix(*gr.rotating_matrices(p, psi, nb))

    mu, _ = floquet.floquet_exponents(A, 2 * np.pi, 256)
    s = modal_analysis(*gr.matrices(p)).eigenvalues
    target = np.exp(2 * np.pi * np.concatenate([s, s.conj()]))
    assert np.abs(target[:, None] - mu[None, :]).min(axis=1).max() < 1e-6
    assert mu.size == 2 * (3 * nb + 2)  # the remaining 6 (nb = 3) / 12: collective, differential


def test_body_mode_without_rotor_does_not_drift():
    rpm = np.array([300.0, 600.0, 900.0])
    p = _params(rpm)
    full = gr.matrices(p)
    rotor_only = gr.matrices({**p, **{k: 0.0 * p[k] for k in
                                      ("i_x", "i_y", "c_x", "c_y", "k_x", "k_y")}})
    body = [(f - r)[..., 6:, 6:] for f, r in zip(full, rotor_only, strict=True)]
    modes = modal_analysis(*body)
    omega = rpm * np.pi / 30
    f_hz = np.sort(modes.frequency * omega[:, None] / (2 * np.pi), axis=-1)
    np.testing.assert_allclose(f_hz, np.broadcast_to([2.0, 4.0], f_hz.shape), rtol=1e-12)
    zeta = np.sort(modes.damping_ratio, axis=-1)
    np.testing.assert_allclose(zeta, np.broadcast_to([0.00929, 0.032], zeta.shape), rtol=1e-12)


def test_uncoupled_regressing_lag_is_omega_minus_omega_zeta():
    rpm = np.array([600.0, 750.0, 850.0])
    p = _params(rpm, alpha_m=0.0, h=0.0, beta_0=0.0, gamma=0.0, c_zeta=0.0)
    s = modal_analysis(*gr.matrices(p)).eigenvalues
    omega_hz = rpm / 60
    expected = omega_hz - gr.lag_frequency(ROTOR, rpm) / (2 * np.pi)
    f_hz = s.imag * omega_hz[:, None]
    assert np.abs(f_hz - expected[:, None]).min(axis=1).max() < 1e-9


def test_alpha_f_tuning_and_static_divergence():
    af, div = gr.absorber_frequency_ratio(ROTOR, RPM)
    assert np.interp(750, RPM, af) == pytest.approx(1.0, abs=1e-12)
    ok = ~div
    assert np.all(np.diff(af[ok]) < 0)
    rpm_div = gr.divergence_rpm(ROTOR)
    assert 900 < rpm_div < 915  # "a little above 900 RPM"
    np.testing.assert_array_equal(div, RPM >= rpm_div)
    # Eq. 3.84: one spring k_a / m_a = (alpha_f omega_zeta)^2 + Omega^2 at every rotor speed, and
    # divergence exactly where Omega^2 reaches it
    omega = RPM * np.pi / 30
    ka_ma = (af[ok] * gr.lag_frequency(ROTOR, RPM[ok])) ** 2 + omega[ok] ** 2
    np.testing.assert_allclose(ka_ma, ka_ma[0], rtol=1e-12)
    assert (rpm_div * np.pi / 30) ** 2 == pytest.approx(ka_ma[0], rel=1e-12)
    # thesis: 540-830 RPM <-> alpha_f 1.5-0.5 (the values are compared in the S3 claims table)
    assert np.interp(540, RPM, af) > 1.0 > np.interp(830, RPM, af)
    res = gr.sweep(ROTOR, RPM, 0.5, 0.3, 0.03)
    assert np.all(np.isnan(res.decay_rate[res.diverged])) and res.diverged.any()
    assert np.all(np.isfinite(res.decay_rate[~res.diverged]))


def test_baseline_lag_roll_instability_near_750_rpm():
    res = gr.sweep(ROTOR, RPM)
    rotor_body = [res.mode(m) for m in MODES_NO_ABSORBER]
    dr = res.decay_rate[:, rotor_body]
    unstable = RPM[(dr < 0).any(axis=1)]
    worst = RPM[np.argmin(dr.min(axis=1))]
    assert 700 <= worst <= 800, worst
    assert unstable.min() > 650 and unstable.max() < 850
    # the unstable branch is the regressing lag, coalescing with body roll
    k = np.argmin(np.abs(RPM - worst))
    i_lag, i_roll = res.mode("regressing_lag"), res.mode("body_roll")
    assert res.decay_rate[k, i_lag] < 0
    assert abs(res.frequency_hz[k, i_lag] - res.frequency_hz[k, i_roll]) < 0.3
    # the coalescence sits where the uncoupled regressing lag, Omega - omega_zeta, meets the body
    # roll frequency (4.0 Hz, thesis Table C-1)
    regressing = worst / 60 - gr.lag_frequency(ROTOR, worst) / (2 * np.pi)
    assert abs(res.frequency_hz[k, i_roll] - regressing) < 0.3
    assert abs(res.frequency_hz[k, i_roll] - 4.0) < 0.3


MODES_NO_ABSORBER = ("regressing_flap", "progressing_flap", "regressing_lag", "progressing_lag",
                     "body_roll", "body_pitch")


def test_table_3_5_cases():
    """Thesis: 17 of 18 cases remove the instability, (0.3, 0.5, 0.01) only reduces it.

    This model stabilises all 18 (reported as a deviation, not tuned): the least
    stable case has a positive minimum decay rate over the non-diverged sweep.
    """
    a_, z_, m_ = np.array(list(itertools.product([0.3, 0.5, 0.7], [0.3, 0.5],
                                                 [0.01, 0.03, 0.05]))).T
    res = gr.sweep(ROTOR, RPM, a_, z_, m_)
    base = gr.sweep(ROTOR, RPM)
    min_decay = np.nanmin(res.decay_rate, axis=(1, 2))  # all 8 modes, valid points
    assert np.sum(min_decay > 0) == 18
    # every absorber raises the least-stable regressing-lag decay rate above the baseline's
    i_lag = res.mode("regressing_lag")
    assert np.all(np.nanmin(res.decay_rate[..., i_lag], axis=1)
                  > np.nanmin(base.decay_rate[:, i_lag]))
