"""Benchmarks of S5 part 2 (aeroelastic response, trim, loads), each against a plain baseline where one is meaningful.

Run as a script: ``python benchmarks/bench_s5_response.py``.

- One untrimmed periodic response of the BO-105-type blade (8 modes, 5 harmonics, at the baseline trim's
  controls) for 6 and 20 elements: harmonic balance (Newton, from zero) against the plain alternative, time
  integration (DOP853) revolution by revolution until the response repeats to 1e-6, with their difference.
- One full propulsive trim (Table 5-2; includes the set-up: assembly, modes) for 6 and 20 elements. No plain
  baseline is run: a trim on time-integrated responses would cost (number of response evaluations) x (time
  integration), printed as an estimate.
- The whole BO-105 S5 sweep (27 cases + baseline) as the workflow runs it, in one job; the time-integration
  estimate is 28 x the measured per-case time.
"""

import time

import numpy as np

from rotorabs.models.blade import harmonic_balance as hb
from rotorabs.studies import s5_response as s5


def best_of(fn, repeat=3):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return min(times), out


def tip(rot, q):
    b = rot.system.beam
    return q[:, [int(np.flatnonzero(b.free == b.dof(d, 0, -1))[0]) for d in ("lag", "flap")]]


def bench_response_and_trim(n_elements):
    t_trim, trim_ds = best_of(lambda: s5.bo105_baseline_trim(n_elements=n_elements), repeat=2)
    setup = s5.RotorSetup("bo105", n_elements, 8)
    controls, alpha_s, mu_inf, induced = s5.trim_state(trim_ds)
    rot = setup.baseline
    flight = rot.flight(mu_inf, alpha_s, induced)
    t_hb, res = best_of(lambda: rot.respond(controls, flight, 5), repeat=5)
    red = rot.reduced
    prob = hb.modal_problem(red, rot.aero.modal(red.phi), controls, flight, hb.dynamic_load(rot.system))
    t0 = time.perf_counter()
    psi, p, _, revs = hb.steady_state(prob, tol=1e-6)
    t_ti = time.perf_counter() - t0
    q_ti, q_hb = p @ red.phi.T, res.physical(psi)
    diff = np.abs(tip(rot, q_ti) - tip(rot, q_hb)).max(axis=0) / np.ptp(tip(rot, q_ti), axis=0)
    print(f"S5 response, baseline blade, {n_elements:2d} elements, 8 modes, 5 harmonics:")
    print(f"  harmonic balance ({res.iterations} Newton iterations)              : {t_hb * 1e3:8.1f} ms")
    print(f"  time integration to steady state ({revs} rev)       : {t_ti * 1e3:8.1f} ms")
    print(f"  ratio                                                : {t_ti / t_hb:8.0f} x")
    print(f"  tip lag / flap difference (of peak-to-peak)          : {diff[0]:.1e} / {diff[1]:.1e}"
          "  (5 harmonics vs all)")
    evaluations = int(trim_ds.iterations) * 8 + 1
    print(f"S5 full trim, {n_elements:2d} elements ({int(trim_ds.iterations)} Newton iterations, {evaluations} "
          f"responses) : {t_trim:8.2f} s")
    print(f"  estimate with time-integrated responses              : {evaluations * t_ti:8.0f} s")
    return trim_ds, t_ti


def bench_sweep(trim_ds, t_ti_case):
    t0 = time.perf_counter()
    full = s5.bo105_absorber_sweep(trim=trim_ds)
    t_full = time.perf_counter() - t0
    n_cases = full.sizes["a"] * full.sizes["zeta_a"] * (full.sizes["alpha_m"] - 1) + 1
    print(f"S5 BO-105 sweep, {n_cases} cases (27 + baseline), 6 elements, 72 azimuths, 41 stations:")
    print(f"  one job                                              : {t_full:8.2f} s")
    print(f"  estimate with time integration (28 x {t_ti_case:4.1f} s)        : {n_cases * t_ti_case:8.0f} s")


def bench_absorber_case():
    """One absorber case (a = 0.7, zeta_a = 0.3, alpha_m = 0.05): the number of revolutions to the steady state is
    set by the least damped mode, not only by the first lag mode that the absorber damps."""
    trim_ds = s5.bo105_baseline_trim()
    setup = s5.RotorSetup("bo105", 6, 8)
    controls, alpha_s, mu_inf, induced = s5.trim_state(trim_ds)
    system = setup.system(0.05, 0.7, 0.3)
    rot = setup.build(system, 0.05)
    flight = rot.flight(mu_inf, alpha_s, induced)
    t_hb, _ = best_of(lambda: rot.respond(controls, flight, 5), repeat=5)
    red = rot.reduced
    prob = hb.modal_problem(red, rot.aero.modal(red.phi), controls, flight, hb.dynamic_load(system))
    t0 = time.perf_counter()
    _, _, _, revs = hb.steady_state(prob, tol=1e-6)
    t_ti = time.perf_counter() - t0
    print("S5 response with absorber (a=0.7, zeta_a=0.3, alpha_m=0.05), 6 elements:")
    print(f"  harmonic balance {t_hb * 1e3:.1f} ms, time integration ({revs} rev) {t_ti * 1e3:.0f} ms, "
          f"ratio {t_ti / t_hb:.0f} x")


if __name__ == "__main__":
    trim6, t_ti6 = bench_response_and_trim(6)
    bench_response_and_trim(20)
    bench_absorber_case()
    bench_sweep(trim6, t_ti6)
