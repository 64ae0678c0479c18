"""Benchmark of the constrained absorber design: rotorabs.design on the rigid-blade (S2) model.

Run as a script: ``python benchmarks/bench_design.py``. Prints

- the wall time of one full reference design (:func:`rotorabs.studies.beyond_design.reference_design`:
  exploring and refining evolutions of ``popsize x 4`` designs per generation, the SLSQP polish and the
  check by the plain S2 analysis), with its generations and designs evaluated;
- the cost per design of the objective and the constraint (smaller modal damping ratio, 1/rev stroke)
  evaluated batched, one call for a whole population, against a plain per-case Python loop (scipy
  eigenvalues and a 2x2 solve per design), both measured in this run on the same designs, and the ratio;
- the CPU time of the workflow's S2 fronts job and of the ground-resonance design job (S3 model) with the
  default configuration's arguments, and the cost per design of the batched ground-resonance margin
  (one eigen-analysis of the population x RPM grid) against the plain S3 study run per design.
"""

import time
from pathlib import Path

import numpy as np
import scipy.linalg as sl
import yaml
from timing import best_of

from rotorabs.jobs import expand_ranges
from rotorabs.models import rigid_blade_radial as model
from rotorabs.studies import beyond_design as bd
from rotorabs.studies import beyond_ground_resonance_design as gr
from rotorabs.studies import s3

CLAIMS = "data/thesis_claims.csv"
NU_ZETA = 0.7


def per_case_loop(designs):
    """Plain baseline: per design, the state matrix's eigenvalues (scipy) and the 1/rev response (2x2 solve)."""
    out = np.empty((len(designs), 2))
    for i, (a, zeta_a, alpha_m, alpha_f) in enumerate(designs):
        M, C, K = model.matrices(a, zeta_a, alpha_m, alpha_f, NU_ZETA, 0.0)
        A = np.block([[np.zeros((2, 2)), np.eye(2)], [-sl.solve(M, K), -sl.solve(M, C)]])
        s = sl.eigvals(A)
        q = sl.solve(K - M + 1j * C, [1.0, 0.0])  # unit lag moment at 1/rev
        out[i] = (-s.real / np.abs(s)).min(), np.abs(q[1]) / (np.abs(q[0]) * 180.0 / np.pi)
    return out


def batched(problem, designs):
    values = problem.evaluate(problem.population(designs.T))
    return np.column_stack([values["objective"], values["absorber_stroke_per_lag_degree"]])


def main():
    t0 = time.perf_counter()
    reference = bd.reference_design(CLAIMS)
    t_reference = time.perf_counter() - t0
    attrs = reference.attrs
    opt = reference.sel(design=bd.REFERENCE_LABEL)
    n_pop = 10 * len(bd.VARIABLES)  # rotorabs.design.solve's default popsize per variable
    print(f"reference design (S2, stroke <= {bd.STROKE_LIMIT} R/deg): {t_reference:.2f} s")
    print(f"  {attrs['optimiser_restarts']} exploring evolutions and the refining ones, {n_pop} designs per "
          f"generation: {attrs['optimiser_generations']} generations, {attrs['optimiser_evaluations']} objective "
          f"evaluations ({t_reference / attrs['optimiser_generations'] * 1e3:.2f} ms per generation, all included)")
    print(f"  optimum: min damping ratio {float(opt['min_damping_ratio']):.6f}, stroke "
          f"{float(opt['absorber_stroke_per_lag_degree']):.6f} R/deg")

    problem = bd.s2_problem()
    rng = np.random.default_rng(0)
    lower, upper = np.array(list(bd.BOUNDS.values())).T
    for n in (n_pop, 4096):
        designs = rng.uniform(lower, upper, size=(n, len(lower)))
        assert np.allclose(batched(problem, designs), per_case_loop(designs), rtol=1e-9)
        t_batched = best_of(lambda d=designs: batched(problem, d))
        t_loop = best_of(lambda d=designs: per_case_loop(d), repeat=2)
        print(f"objective + constraint, {n} designs (one call vs a loop):")
        print(f"  batched            : {t_batched / n * 1e6:8.2f} us per design")
        print(f"  per-case loop      : {t_loop / n * 1e6:8.2f} us per design")
        print(f"  ratio (loop/batch) : {t_loop / t_batched:8.1f} x")
    workflow_jobs()


def cpu_seconds(fn):
    t0 = time.process_time()
    fn()
    return time.process_time() - t0


def workflow_jobs():
    """The fronts and ground-resonance design jobs with the default configuration's arguments (CPU s)."""
    config = yaml.safe_load((Path(__file__).parents[1] / "config" / "config.yaml").read_text())
    fronts = config["beyond"]["design"]["fronts"]
    print(f"S2 fronts job (beyond.design.fronts): {cpu_seconds(lambda: bd.pareto_fronts(CLAIMS, **fronts)):.2f} s CPU")
    kwargs = expand_ranges({**config["beyond"]["design"]["ground_resonance"], "thesis_cases": config["s3"]["grid"],
                            **{k: config["s3"][k] for k in ("tuning_rpm", "label_rpm")}})
    rotor = Path(__file__).parents[1] / "rotorabs" / "rotors" / "afdd.yaml"
    seconds = cpu_seconds(lambda: gr.ground_resonance_design(rotor, **kwargs))
    print(f"ground-resonance design job (beyond.design.ground_resonance): {seconds:.2f} s CPU")
    margin = gr.quantities(rotor, kwargs["rpm"], tuning_rpm=kwargs["tuning_rpm"])["ground_resonance_margin"]
    rng = np.random.default_rng(0)
    bounds = kwargs["bounds"]
    for n in (15, 200):
        population = {v: rng.uniform(*bounds[v], size=n) for v in gr.VARIABLES}
        t_batched = best_of(lambda p=population: margin(p))
        t_plain = best_of(lambda p=population: [s3.rpm_sweep(kwargs["rpm"], *(p[v][k] for v in gr.VARIABLES),
                                                             rotor=rotor) for k in range(len(p["a"]))], repeat=1)
        print(f"ground-resonance margin, {n} designs x {len(kwargs['rpm'])} RPM: batched "
              f"{t_batched / n * 1e3:.2f} ms, plain S3 study per design {t_plain / n * 1e3:.2f} ms per design")


if __name__ == "__main__":
    main()
