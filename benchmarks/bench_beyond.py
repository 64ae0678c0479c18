"""Benchmarks of the Floquet studies beyond the thesis, each against a plain baseline run here.

Run as a script: ``python benchmarks/bench_beyond.py``.
- Failed absorber (AFDD rotor, 22 states): a 300-point RPM sweep (200-880 RPM) of one failure case (``spring_broken``,
  the reference absorber) batched in one stacked Floquet integration, against the same analysis called
  one RPM point at a time (30 points, scaled to 300); then every failure state's batched sweep with its
  step counts (a failed damper leaves a lightly damped fast absorber mode that needs the most steps).
- Hammond (1974) rotor: the 300-point sweep of one case (one damper inoperative, 10-40 rad/s), batched
  against a point-by-point loop (30 points, scaled).
The baseline is the same (current) code called point by point, so the ratio measures batching, not the
Floquet machinery; to judge a change of the machinery, run this script with the old and the new code in
the same session (the machine is shared: compare CPU times measured side by side). OpenBLAS threads count
into the CPU time of small matrix products; ``OPENBLAS_NUM_THREADS=1`` makes the CPU times steadier.
"""

import time

import numpy as np
from timing import best_of

from rotorabs.studies import beyond_failures, beyond_hammond


def cpu(fn):
    t0 = time.process_time()
    fn()
    return time.process_time() - t0


def report(name, n, batched, loop_per_point):
    print(f"{name}: {n} points batched {batched:.2f} s ({1e3 * batched / n:.2f} ms per point); "
          f"one point at a time {1e3 * loop_per_point:.1f} ms per point; ratio {loop_per_point * n / batched:.1f} x")


def bench_failure_sweep():
    rpm = np.linspace(200.0, 880.0, 300)  # below the tuned absorbers' static divergence (about 900 RPM)

    def sweep(points, failure="spring_broken"):
        return beyond_failures.failure_stability(points, failures=(failure,))

    batched = min(cpu(lambda: sweep(rpm)) for _ in range(2))
    sample = rpm[::10]
    loop = cpu(lambda: [sweep(np.array([r])) for r in sample]) / sample.size
    report("failed absorber, AFDD rotor, CPU s", rpm.size, batched, loop)
    for failure in beyond_failures.FAILURES:  # every failure state, batched (the step count depends on it)
        ds = sweep(rpm, failure)
        steps = np.unique(ds["rk4_steps"].values[np.isfinite(ds["rk4_steps"].values)], return_counts=True)
        counts = ", ".join(f"{int(n)}: {c}" for n, c in zip(*steps, strict=True))
        print(f"  {failure:15s} {min(cpu(lambda f=failure: sweep(rpm, f)) for _ in range(2)):.2f} s CPU "
              f"(points per RK4 step count {counts})")


def bench_hammond_sweep():
    speed = np.linspace(10.0, 40.0, 300)

    def sweep(points):
        return beyond_hammond.hammond_stability(points, hill_every=10**6)

    batched = best_of(lambda: sweep(speed), repeat=2)
    sample = speed[::10]
    loop = best_of(lambda: [sweep(np.array([s])) for s in sample], repeat=1) / sample.size
    report("Hammond rotor, both cases, wall s", speed.size, batched, loop)


if __name__ == "__main__":
    bench_failure_sweep()
    bench_hammond_sweep()
