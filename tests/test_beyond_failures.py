"""Failed absorbers and manufacturing spread on the AFDD rotor (rotorabs.studies.beyond_failures).

Independent checks: a blade-by-blade assembly of the generated blade equations; identical blades
against the constant multiblade (8 x 8) system plus the collective modes of a blade on a fixed hub;
the ``none`` failure against the S3 multiblade sweep; Floquet against Hill (harmonic balance) on
the multiblade system built without the Fourier shortcut; a locked absorber against the system with
its row and column deleted; closed forms of the imbalance, the broken-spring slide and the Wilson
interval (against scipy).
"""

import time

import numpy as np
import pytest
from scipy.stats import binomtest

from rotorabs import floquet, hill, linear, rotors
from rotorabs.models import ground_resonance as gr
from rotorabs.models.generated import ground_resonance as generated
from rotorabs.studies import beyond_failures as bf

VALUES = rotors.load("afdd").values()
NB = 3


def _params(rpm, **over):
    p = gr.rotor_parameters(VALUES, rpm)
    af, _ = gr.absorber_frequency_ratio(VALUES, rpm)
    p.update(a=0.5, zeta_a=0.3, alpha_m=0.03, alpha_f=af)
    p.update(over)
    return p


def _blade_by_blade(params, psi, blades):
    """Rotating-frame M, C, K assembled blade by blade, each blade with its own parameters."""
    n = 3 * NB + 2
    out = [np.zeros((n, n)) for _ in range(3)]
    for i in range(NB):
        args = [blades[k][i] if k in blades else params[k] for k in generated.PARAMETERS]
        blade = generated.evaluate_blade(*args, psi + 2 * np.pi * i / NB)
        rows = [i, NB + i, 2 * NB + i, 3 * NB, 3 * NB + 1]
        for mat, key in zip(out, ("M", "C", "K"), strict=True):
            for r, R in enumerate(rows):
                for c, C in enumerate(rows):
                    mat[R, C] += (2 / NB if r >= 3 else 1.0) * blade[key][r, c]
    for mat, (x, y) in zip(out, (("i_x", "i_y"), ("c_x", "c_y"), ("k_x", "k_y")), strict=True):
        mat[3 * NB, 3 * NB] += params[x]
        mat[3 * NB + 1, 3 * NB + 1] += params[y]
    return out


def test_per_blade_matrices_equal_a_blade_by_blade_assembly():
    p = _params(650.0, beta_0=0.04, theta_0=0.08, lambda_i=0.03)
    blades = {"a": np.array([0.7, 0.5, 0.3]), "zeta_a": np.array([0.0, 0.3, 0.5]),
              "alpha_m": np.array([0.05, 0.0, 0.02]), "nu_zeta": p["nu_zeta"] * np.array([1.0, 1.02, 0.97])}
    for psi in (0.0, 1.3):
        got = gr.rotating_matrices(p, psi, NB, blades)
        for g, e in zip(got, _blade_by_blade(p, psi, blades), strict=True):
            np.testing.assert_allclose(g, e, rtol=0, atol=1e-13)
    # the state matrix (arrow-structured mass solve) = the general solve, also with a locked absorber
    locked = np.array([False, True, False])
    A = gr.rotating_state_matrix(p, 0.9, NB, blades, locked)
    np.testing.assert_allclose(A, linear.state_matrix(*gr.rotating_matrices(p, 0.9, NB, blades, locked)),
                               rtol=1e-12, atol=1e-12)
    # identical per-blade arrays: exactly the shared-parameter matrices
    same = {k: np.full(NB, float(p[k])) for k in ("a", "zeta_a", "alpha_m", "alpha_f")}
    for g, e in zip(gr.rotating_matrices(p, 0.4, NB, same), gr.rotating_matrices(p, 0.4, NB), strict=True):
        np.testing.assert_array_equal(g, e)


def test_identical_blades_floquet_equals_multiblade_and_collective_eigenvalues():
    rpm = np.array([400.0, 740.0, 880.0])
    p = _params(rpm, beta_0=0.04, theta_0=0.08, lambda_i=0.03)
    res = gr.floquet_stability(p, NB, tol=1e-11)
    cyclic = linear.modal_analysis(*gr.matrices(p)).eigenvalues
    M, C, K = gr.rotating_matrices(p, 0.0, NB)
    own = [0, NB, 2 * NB]  # a blade on a fixed hub: the collective modes
    collective = linear.modal_analysis(*(X[..., own, :][..., :, own] for X in (M, C, K))).eigenvalues
    expected = np.concatenate([cyclic, cyclic.conj(), collective, collective.conj()], axis=-1)
    distance = np.abs(expected[..., :, None] - res.exponents[..., None, :]).min(axis=-1)
    assert distance.max() < 1e-8
    assert np.all(res.dominance > 1 - 1e-9)


def _collective_decay(params, rpm, own):
    """Decay rate (1/s) of the least-stable collective mode: one blade on a fixed hub, coordinates ``own``."""
    M, C, K = gr.rotating_matrices(params, 0.0, NB)
    s = linear.modal_analysis(*(X[..., own, :][..., :, own] for X in (M, C, K))).eigenvalues
    return -s.real.max(axis=-1) * rpm * np.pi / 30


def test_none_failure_matches_the_s3_sweep():
    """Least-stable decay rate = min(S3 8 x 8 least-stable, collective least-stable) at every speed."""
    rpm = np.array([300.0, 600.0, 740.0, 860.0])
    a, alpha_m = np.array([0.3, 0.7]), np.array([0.01, 0.05])
    ds = bf.failure_stability(rpm, a=a, zeta_a=0.5, alpha_m=alpha_m, failures=("none", "no_absorbers"), tol=1e-7)
    cyclic = np.nanmin(gr.sweep(VALUES, rpm, a[:, None], 0.5, alpha_m).decay_rate, axis=-1)
    p = _params(rpm, a=a[:, None, None], zeta_a=0.5, alpha_m=alpha_m[:, None])
    expected = np.minimum(cyclic, _collective_decay(p, rpm, [0, NB, 2 * NB]))
    np.testing.assert_allclose(ds["decay_rate"].sel(failure="none").values, expected, atol=2e-6)
    base = gr.sweep(VALUES, rpm)
    rotor_modes = [base.mode(m) for m in gr.MODES if "absorber" not in m]
    baseline = np.minimum(base.decay_rate[:, rotor_modes].min(axis=-1),
                          _collective_decay(_params(rpm, alpha_m=0.0), rpm, [0, NB]))
    for no_abs in ds["decay_rate"].sel(failure="no_absorbers").values.reshape(-1, rpm.size):
        np.testing.assert_allclose(no_abs, baseline, atol=2e-6)
    assert np.all(ds["diverged"].values == 0)


def test_a_grid_where_every_point_has_a_diverged_absorber():
    """Every speed above the working absorbers' divergence: NaN and ``diverged`` (issue #14: no crash)."""
    rpm = np.array([950.0, 1000.0])
    assert gr.divergence_rpm(VALUES, 750.0) < rpm.min()  # the premise, from the tuning alone
    ds = bf.failure_stability(rpm, failures=("spring_broken",))
    assert np.all(np.isnan(ds["decay_rate"].values)) and np.all(ds["diverged"].values == 1)
    # with a case that has no absorber to diverge, that case is analysed: the baseline rotor's modes
    ds = bf.failure_stability(rpm, failures=("spring_broken", "no_absorbers"), tol=1e-7)
    assert np.all(np.isnan(ds["decay_rate"].sel(failure="spring_broken").values))
    assert np.all(ds["diverged"].sel(failure="no_absorbers").values == 0)
    base = gr.sweep(VALUES, rpm)
    rotor_modes = [base.mode(m) for m in gr.MODES if "absorber" not in m]
    baseline = np.minimum(base.decay_rate[:, rotor_modes].min(axis=-1),
                          _collective_decay(_params(rpm, alpha_m=0.0), rpm, [0, NB]))
    np.testing.assert_allclose(ds["decay_rate"].sel(failure="no_absorbers").values, baseline, atol=2e-6)


def test_floquet_equals_hill_for_failed_absorbers():
    rpm = np.array([500.0, 760.0])
    p = _params(rpm[:, None])
    blades, locked = bf.failure_blades(("damper_failed", "spring_broken"), 0.5, 0.3, 0.03, NB)
    blades = {k: v[:, None, :] for k, v in blades.items()}  # (failure, rpm, blade)
    locked = locked[:, None, :]
    res = gr.floquet_stability(p, NB, blades, locked, tol=1e-10)
    expanded = {k: np.asarray(v)[..., None] for k, v in p.items()}

    def A(psi):  # multiblade A from the generated code at every azimuth (no Fourier shortcut)
        return gr.multiblade_state_matrix(expanded, psi, NB, {k: v[..., None, :] for k, v in blades.items()},
                                          locked[..., None, :])

    s, _ = hill.hill_exponents(A, 2 * np.pi, 4, vectorised=True)
    assert np.abs(res.exponents[..., 0].real - s[..., 0].real).max() < 1e-6
    real = np.sort(res.exponents.real, axis=-1)
    assert np.abs(real - np.sort(s.real, axis=-1))[..., 4:].max() < 1e-6  # all but the most damped
    # the public Hill driver (Fourier-coefficient matrices) agrees with the direct one
    s2, _ = gr.hill_stability(p, NB, blades, locked, n_harmonics=4)
    # the least-stable conjugate pair (its order within the pair follows round-off: nearest match)
    assert np.abs(s2[..., :2, None] - s[..., None, :2]).min(axis=-1).max() < 1e-9
    # the failed absorber breaks the isotropy: modes spread over several multiblade harmonics
    assert res.dominance.min() < 0.9


def test_default_frame_mapping_gives_hill_fixed_frame_exponents():
    """The default sampling of the frame mapping (16 per revolution) names the fixed-frame harmonic of the
    least-stable modes as Hill's central eigenvalues do (complex, frequency included); 8 would alias it."""
    rpm = np.array([300.0, 500.0, 760.0, 880.0])
    p = _params(rpm[:, None])
    blades, locked = bf.failure_blades(("damper_failed", "spring_broken", "jammed", "mass_separated"), 0.5, 0.3,
                                       0.03, NB)
    blades, locked = {k: v[:, None, :] for k, v in blades.items()}, locked[:, None, :]
    s, _ = gr.hill_stability(p, NB, blades, locked, n_harmonics=6)

    def distance(res):  # each of Hill's six least-stable exponents to the nearest Floquet one, 1/rev
        return np.abs(s[..., :6, None] - res.exponents[..., None, :]).min(axis=-1).max()

    assert distance(gr.floquet_stability(p, NB, blades, locked, tol=1e-10)) < 1e-8
    assert distance(gr.floquet_stability(p, NB, blades, locked, tol=1e-10, n_samples=8)) > 0.5


def test_locked_absorber_is_the_system_without_its_degree_of_freedom():
    p = _params(700.0)
    blades = {"a": np.array([1.0, 0.5, 0.5])}
    locked = np.array([True, False, False])
    keep = [j for j in range(3 * NB + 2) if j != 2 * NB]

    def reduced(psi):  # psi: 1-D azimuths
        M, C, K = gr.rotating_matrices(p, psi, NB, blades)
        return linear.state_matrix(*(X[..., keep, :][..., :, keep] for X in (M, C, K)))

    monodromy = floquet.fundamental_matrix(reduced, 2 * np.pi, 512, vectorised=True)[-1]
    s_reduced = np.log(np.linalg.eigvals(monodromy).astype(complex)) / (2 * np.pi)
    res = gr.floquet_stability(p, NB, blades, locked, tol=1e-12)
    # the placeholder's exponents: real parts -1, -2 (the frame mapping may shift them by whole harmonics)
    s = res.exponents
    placeholder = (np.abs(s.real[:, None] - np.array([-1.0, -2.0])).min(axis=1) < 1e-8) & (
        np.abs(s.imag - np.round(s.imag)) < 1e-8)
    assert placeholder.sum() == 2
    got = np.sort(res.exponents[~placeholder].real)
    np.testing.assert_allclose(got, np.sort(s_reduced.real), atol=1e-7)


def test_mass_separated_with_vanishing_absorber_mass_is_the_baseline():
    rpm = np.array([650.0, 745.0, 800.0])
    ds = bf.failure_stability(rpm, alpha_m=1e-10, failures=("mass_separated", "no_absorbers"), tol=1e-7)
    d = ds["decay_rate"]
    np.testing.assert_allclose(d.sel(failure="mass_separated"), d.sel(failure="no_absorbers"), atol=1e-6)
    assert float(d.sel(failure="no_absorbers", rpm=745.0)) < 0  # the baseline ground resonance


def test_imbalance_closed_form():
    rpm = np.array([500.0, 720.0])
    a, alpha_m = 0.7, 0.05
    ds = bf.failure_stability(rpm, a=a, alpha_m=alpha_m, failures=("none", "spring_broken", "jammed",
                                                                   "mass_separated"), stop_position=0.9)
    R, e, i_beta, m_b = (VALUES[k] for k in ("radius", "hinge_offset", "flap_inertia", "blade_mass"))
    m_a = 3 * alpha_m * i_beta / (R - e) ** 2
    r_a, r_stop = e + a * (R - e), e + 0.9 * (R - e)
    omega2 = (rpm * np.pi / 30) ** 2
    force = ds["hub_force"]
    np.testing.assert_allclose(force.sel(failure="spring_broken"), m_a * (r_stop - r_a) * omega2, rtol=1e-12)
    np.testing.assert_allclose(force.sel(failure="mass_separated"), m_a * r_a * omega2, rtol=1e-12)
    assert np.all(force.sel(failure=["none", "jammed"]) < 1e-12)
    np.testing.assert_allclose(ds["hub_force_lbf"], force / 4.4482216152605, rtol=1e-12)
    offset = ds["mass_centre_offset"]
    assert float(offset.sel(failure="mass_separated")) == pytest.approx(m_a * r_a / (NB * m_b + 2 * m_a), rel=1e-12)
    assert float(offset.sel(failure="spring_broken")) == pytest.approx(m_a * (r_stop - r_a) / (NB * (m_b + m_a)),
                                                                         rel=1e-12)
    # the rotor file's blade mass as the mass-ratio basis
    heavy = bf.absorber_mass(VALUES, alpha_m, basis="blade_mass")
    assert heavy == pytest.approx(alpha_m * m_b)


def test_broken_spring_slides_out_at_one_per_rev_without_damping():
    rpm = np.array([600.0, 750.0])
    omega = rpm * np.pi / 30
    np.testing.assert_allclose(bf.broken_spring_slide_rate(VALUES, rpm, 0.0), omega, rtol=1e-14)
    damped = bf.broken_spring_slide_rate(VALUES, rpm, 0.3)
    assert np.all((damped > 0) & (damped < omega))


def test_failure_blades():
    blades, locked = bf.failure_blades(bf.FAILURES, [0.3, 0.7], 0.3, 0.05, NB, stop_position=0.95)
    assert blades["a"].shape == locked.shape == (len(bf.FAILURES), 2, NB)
    k = {f: i for i, f in enumerate(bf.FAILURES)}
    assert not locked[k["none"]].any() and locked[k["no_absorbers"]].all()
    assert np.all(blades["alpha_m"][k["no_absorbers"]] == 0)
    assert np.all(blades["a"][k["spring_broken"], :, 0] == 0.95) and locked[k["spring_broken"], :, 0].all()
    assert np.all(blades["zeta_a"][k["damper_failed"], :, 0] == 0) and not locked[k["damper_failed"]].any()
    assert locked[k["jammed"], :, 0].all() and np.all(blades["a"][k["jammed"], :, 0] == [0.3, 0.7])
    assert np.all(blades["alpha_m"][k["mass_separated"], :, 0] == 0)
    for f in ("spring_broken", "damper_failed", "jammed", "mass_separated"):  # the other blades keep theirs
        assert np.all(blades["alpha_m"][k[f], :, 1:] == 0.05) and not locked[k[f], :, 1:].any()
    with pytest.raises(ValueError, match="unknown failure"):
        bf.failure_blades(("rotor_lost",), 0.5, 0.3, 0.03, NB)


def test_wilson_interval_matches_scipy():
    for k, n in ((0, 200), (7, 200), (200, 200), (13, 40)):
        ci = binomtest(k, n).proportion_ci(confidence_level=0.95, method="wilson")
        low, high = bf.wilson_interval(k, n)
        assert (low, high) == pytest.approx((ci.low, ci.high), abs=1e-12)


def test_zero_spread_monte_carlo_has_no_spread():
    rpm = np.array([700.0, 750.0])
    ds = bf.manufacturing_spread(rpm, sigmas=(0.0, 0.1), n_samples=6, seed=3)
    zero = ds.sel(spread=0.0)
    assert np.ptp(zero["worst_decay_rate"].values) == 0.0 and np.ptp(zero["decay_rate"].values, axis=0).max() == 0
    assert np.all(zero["tuned_ratio"] == 1.0) and np.all(zero["blade_zeta_a"] == 0.3)
    assert float(ds["probability_unstable"].sel(spread=0.0)) in (0.0, 1.0)
    assert np.ptp(ds["worst_decay_rate"].sel(spread=0.1).values) > 0
    # the same seed draws the same rotors
    again = bf.manufacturing_spread(rpm, sigmas=(0.1,), n_samples=6, seed=3)
    np.testing.assert_array_equal(again["tuned_ratio"].values[0], ds["tuned_ratio"].sel(spread=0.1).values)
    # sigma = 0 is the working rotor of the failure study
    working = bf.failure_stability(rpm, failures=("none",))["decay_rate"].sel(failure="none")
    np.testing.assert_allclose(zero["decay_rate"].isel(sample=0), working, atol=1e-12)
    for name in ds.variables:
        assert {"units", "long_name"} <= set(ds[name].attrs), name


def test_unstable_ranges_and_findings():
    rpm = np.array([700.0, 710.0, 720.0, 730.0, 740.0])
    assert bf.unstable_ranges(rpm, [1.0, -1.0, -1.0, 1.0, np.nan]) == pytest.approx([(705.0, 725.0)])
    assert bf.unstable_ranges(rpm, [1.0, 1.0, -1.0, -1.0, np.nan]) == pytest.approx([(715.0, 730.0)])
    ds = bf.failure_stability(np.array([720.0, 745.0, 770.0]), failures=("none", "no_absorbers", "jammed"))
    table = bf.findings(ds)
    assert list(table.columns) == ["id", "failure", "finding", "value", "unit", "note"]
    row = table.set_index("id").loc["failures.no_absorbers.unstable_cases"]
    assert row["value"] == 1
    for name in ds.variables:
        assert {"units", "long_name"} <= set(ds[name].attrs), name


def test_timing_of_a_300_point_failure_sweep(record_property):
    """Benchmark, not asserted: one failure case over 300 rotor speeds (CPU time reported)."""
    rpm = np.linspace(200.0, 900.0, 300)
    start = time.process_time()
    ds = bf.failure_stability(rpm, failures=("damper_failed",))
    seconds = time.process_time() - start
    record_property("cpu_seconds_300_points", seconds)
    print(f"300-point damper_failed sweep: {seconds:.2f} s CPU, "
          f"RK4 steps {np.unique(ds['rk4_steps'].values, return_counts=True)}")
    assert np.all(np.isfinite(ds["decay_rate"]))
