"""Benchmarks of S3 (ground resonance) and S5 (elastic blade), each against a plain baseline run here.

Run as a script: ``python benchmarks/bench_s3_s5.py``.
- S3: the 19 RPM sweeps (baseline + Table 3-5) of the batched model against a loop that builds
  and solves one (case, rpm) point at a time with scipy.linalg.eig.
- S5: assembly + eigen-analysis of the BO-105-type blade with absorber for 6 and 20 elements,
  and the 27-case Table 5-3 sweep batched against the same 27 cases one by one.
"""


import numpy as np
import scipy.linalg as sl
from timing import best_of

from rotorabs import rotors
from rotorabs.models import ground_resonance as gr
from rotorabs.studies import s3, s5_modes


def bench_s3():
    rotor = rotors.load("afdd").values()
    rpm = np.linspace(200, 1000, 321)
    grid = ([0.3, 0.5, 0.7], [0.3, 0.5], [0.01, 0.03, 0.05])

    def batched():
        s3.rpm_sweep(rpm, *grid, rotor=rotor)
        s3.rpm_sweep(rpm, rotor=rotor)

    t_batched = best_of(batched)
    # plain baseline: one case and one rpm at a time, the matrices built per point and solved by scipy
    a, z, m = (np.array(v) for v in np.meshgrid(*grid, indexing="ij"))
    cases = list(zip(a.ravel(), z.ravel(), m.ravel(), strict=True)) + [(0.0, 0.0, 0.0)]
    sample = rpm[::8]

    def loop():
        for ai, zi, mi in cases:
            for r in sample:
                params = gr.rotor_parameters(rotor, np.array([r]))
                alpha_f, _ = gr.absorber_frequency_ratio(rotor, np.array([r]))
                params.update(a=ai, zeta_a=zi, alpha_m=mi, alpha_f=np.nan_to_num(alpha_f, nan=0.0))
                M, C, K = (x[0] for x in gr.matrices(params))
                n = M.shape[0]
                A = np.block([[np.zeros((n, n)), np.eye(n)], [-sl.solve(M, K), -sl.solve(M, C)]])
                sl.eig(A)

    t_loop = best_of(loop, repeat=1) * len(rpm) / len(sample)
    print(f"S3: 19 sweeps x {len(rpm)} rpm points ({19 * len(rpm)} eigen-problems of 8 dof)")
    print(f"  batched rpm_sweep (tracking, labels, dataset): {t_batched:7.3f} s   target well under 1 s")
    print(f"  per-point loop (scaled from every 8th rpm)   : {t_loop:7.3f} s")
    print(f"  ratio                                         : {t_loop / t_batched:7.1f} x")


def bench_s5():
    grid = dict(a=(0.3, 0.5, 0.7), zeta_a=(0.3, 0.5, 0.7), alpha_m=(0.01, 0.03, 0.05))
    s5_modes.lag_damping("bo105", 0.5, 0.3, 0.03, n_elements=6)  # compile once
    for n in (6, 20):
        t = best_of(lambda n=n: s5_modes.lag_damping("bo105", 0.5, 0.3, 0.03, n_elements=n))
        print(f"S5: one blade + absorber, {n:2d} elements, assembly + modes: {t * 1e3:7.1f} ms")
    t_batched = best_of(lambda: s5_modes.lag_damping("bo105", n_elements=6, **grid))

    def one_by_one():
        for a in grid["a"]:
            for z in grid["zeta_a"]:
                for m in grid["alpha_m"]:
                    s5_modes.lag_damping("bo105", a, z, m, n_elements=6)

    t_loop = best_of(one_by_one, repeat=1)
    print(f"S5: 27-case Table 5-3 sweep, batched   : {t_batched:7.3f} s   target well under 1 s")
    print(f"    the same 27 cases one at a time    : {t_loop:7.3f} s")
    print(f"    ratio                              : {t_loop / t_batched:7.1f} x")



if __name__ == "__main__":
    bench_s3()
    bench_s5()
