# Study S3 (thesis Chapter 3, Appendix A): rotor-body ground resonance with radial absorbers.
S3 = config["s3"]
S3_SOLVER = solver("rotorabs.studies.s3")
S3_SWEEP = {k: S3[k] for k in ("rpm", "tuning_rpm", "label_rpm")}
S3_DATA = {k: f"results/s3/s3_{k}.nc" for k in ("sweep", "baseline", "sensitivity")}
S3_CASES = {"sweep": S3_DATA["sweep"], "baseline": S3_DATA["baseline"]}
S3_ALPHA_F_COUNTEREXAMPLE = f"{IDENTIFICATION_DIR}/s3_alpha_f_counterexample.nc"
figure_families("s3", lambda family: S3_CASES, lambda c: c["s3"])
REPORT_CLAIMS["S3"] = "results/tables/claims_s3.csv"
S3_TABLES = [
    report_table("s3_stability", "s3_stability",
                 "S3 stability: least-stable decay rate of each Table 3-5 case over the RPM sweep",
                 f"{S3_DATA['sweep']}, {S3_DATA['baseline']}", "rotorabs.studies.s3.stability_table",
                 sweep="sweep", baseline="baseline"),
    table("rotorabs.studies.s3.claims", REPORT_CLAIMS["S3"], sweep="sweep", baseline="baseline",
          thesis_claims="thesis_claims"),
]


rule s3_alpha_f_counterexample:
    """Both Section 3.5 alpha_f statements by Eq. 3.84 at once: the blade they need (S* < 1) does not exist."""
    input:
        rotor=ROTORS["afdd"],
        thesis_claims=THESIS_CLAIMS,
    output:
        S3_ALPHA_F_COUNTEREXAMPLE,
    params:
        function="rotorabs.studies.identify_s3.alpha_f_counterexample",
        kwargs=plain({"tuning_rpm": S3["tuning_rpm"]}),
        title="S3 alpha_f statements of Section 3.5: the blade both need (counter-example)",
        solver=solver("rotorabs.studies.identify_s3"),
    log:
        "results/logs/s3_alpha_f_counterexample.log",
    benchmark:
        "results/benchmarks/s3_alpha_f_counterexample.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule s3_sweep:
    """S3 ground-resonance RPM sweeps of the Table 3-5 absorber cases (thesis Figs 3-4...3-21)."""
    input:
        rotor=ROTORS["afdd"],
    output:
        S3_DATA["sweep"],
    params:
        function="rotorabs.studies.s3.rpm_sweep",
        kwargs=plain({**S3["grid"], **S3_SWEEP}),
        title="S3 ground resonance RPM sweeps with radial absorbers (thesis Figs 3-4 to 3-21, Table 3-5)",
        solver=S3_SOLVER,
    log:
        "results/logs/s3_sweep.log",
    benchmark:
        "results/benchmarks/s3_sweep.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule s3_baseline:
    """S3 RPM sweep of the baseline rotor without absorber (thesis Fig 3-3)."""
    input:
        rotor=ROTORS["afdd"],
    output:
        S3_DATA["baseline"],
    params:
        function="rotorabs.studies.s3.rpm_sweep",
        kwargs=plain(S3_SWEEP),
        title="S3 ground resonance RPM sweep of the baseline rotor without absorber (thesis Fig 3-3)",
        solver=S3_SOLVER,
    log:
        "results/logs/s3_baseline.log",
    benchmark:
        "results/benchmarks/s3_baseline.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule s3_sensitivity:
    """Sensitivity of the baseline instability to the assumed flap and lag frequencies and lag damping."""
    input:
        rotor=ROTORS["afdd"],
    output:
        S3_DATA["sensitivity"],
    params:
        function="rotorabs.studies.s3.baseline_sensitivity",
        kwargs=plain({"rpm": S3["rpm"], "label_rpm": S3["label_rpm"], "factors": S3["sensitivity_factors"]}),
        title="S3 sensitivity of the baseline instability to the assumed flap and lag frequencies and lag damping",
        solver=S3_SOLVER,
    log:
        "results/logs/s3_sensitivity.log",
    benchmark:
        "results/benchmarks/s3_sensitivity.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule s3_tables:
    """The S3 stability table and the S3 claims, as CSV and Markdown."""
    input:
        **S3_CASES,
        thesis_claims=THESIS_CLAIMS,
    output:
        table_outputs(S3_TABLES, "S3"),
    params:
        tables=S3_TABLES,
        solver=S3_SOLVER,
    log:
        "results/logs/s3_tables.log",
    benchmark:
        "results/benchmarks/s3_tables.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/write_tables.py"


S3_TARGETS = [*S3_DATA.values(), *table_files(S3_TABLES), *study_figure_dirs("s3"), S3_ALPHA_F_COUNTEREXAMPLE]
