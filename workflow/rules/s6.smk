# Study S6 (thesis Chapter 6): device concepts on the BO-105-type rotor: the fluid-elastic absorber,
# the piecewise nonlinear spring and the Euler (post-buckled) spring.
S6 = config["s6"]
S6_SOLVER = solver("rotorabs.studies.s6")
S6_DATA = {k: f"results/s6/s6_{k}.nc" for k in ("fluid_elastic", "nonlinear_spring", "euler_spring")}
S6_FIGURE_DATA = {f"s6_{k}": {k: path} for k, path in S6_DATA.items()}  # family s6_<dataset> draws <dataset>
S6_KINK_COUNTEREXAMPLE = f"{IDENTIFICATION_DIR}/s6_kink_counterexample.nc"
S6_CONSTANT_SPRING_COUNTEREXAMPLE = f"{IDENTIFICATION_DIR}/s6_constant_spring_counterexample.nc"
figure_families("s6", S6_FIGURE_DATA.get, lambda c: c["s6"])
REPORT_CLAIMS["S6"] = "results/tables/claims_s6.csv"
S6_TABLES = [table("rotorabs.studies.s6.claims", REPORT_CLAIMS["S6"], kwargs=S6["fluid_elastic_limits"],
                   fluid="fluid_elastic", nonlinear="nonlinear_spring", thesis_claims="thesis_claims")]


rule s6_fluid_elastic:
    """Radial fluid-elastic absorber: lag damping over tuning mass and port ratio (thesis Eq. 6.2)."""
    output:
        S6_DATA["fluid_elastic"],
    params:
        function="rotorabs.studies.s6.fluid_elastic",
        kwargs=plain(S6["fluid_elastic"]),
        title="S6 radial fluid-elastic absorber: lag damping over tuning mass and port ratio (Eq. 6.2)",
        solver=S6_SOLVER,
    log:
        "results/logs/s6_fluid_elastic.log",
    benchmark:
        "results/benchmarks/s6_fluid_elastic.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule s6_nonlinear_spring:
    """Piecewise nonlinear spring: start-up and impulse time histories (thesis Figs 6-3...6-5)."""
    input:
        rotor=ROTORS["bo105"],
    output:
        S6_DATA["nonlinear_spring"],
    params:
        function="rotorabs.studies.s6.nonlinear_spring",
        kwargs=plain(S6["nonlinear_spring"]),
        title="S6 piecewise nonlinear spring: start-up and impulse time histories (Figs 6-3 to 6-5)",
        solver=S6_SOLVER,
    log:
        "results/logs/s6_nonlinear_spring.log",
    benchmark:
        "results/benchmarks/s6_nonlinear_spring.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule s6_kink_counterexample:
    """Piecewise-spring lag damping and static offset vs the kink: none gives the thesis' 12 % at 0.017 R."""
    input:
        rotor=ROTORS["bo105"],
        thesis_claims=THESIS_CLAIMS,
    output:
        S6_KINK_COUNTEREXAMPLE,
    params:
        function="rotorabs.studies.identify_s6_s7.kink_curve",
        kwargs=plain({**S6["nonlinear_spring"], **S6["kink_counterexample"]}),
        title="S6 piecewise spring: lag damping and static offset vs the kink position (counter-example)",
        solver=solver("rotorabs.studies.identify_s6_s7"),
    log:
        "results/logs/s6_kink_counterexample.log",
    benchmark:
        "results/benchmarks/s6_kink_counterexample.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule s6_constant_spring_counterexample:
    """The constant tuned spring's static deflection by the static balance against the thesis' 5 ft and 9.9 ft."""
    input:
        rotor=ROTORS["bo105"],
        thesis_claims=THESIS_CLAIMS,
    output:
        S6_CONSTANT_SPRING_COUNTEREXAMPLE,
    params:
        function="rotorabs.studies.identify_s6_s7.constant_spring_counterexample",
        kwargs=plain({k: S6["nonlinear_spring"][k] for k in ("a", "nu_zeta")}),
        title="S6 constant tuned spring: static deflection against the thesis' two statements (counter-example)",
        solver=solver("rotorabs.studies.identify_s6_s7"),
    log:
        "results/logs/s6_constant_spring_counterexample.log",
    benchmark:
        "results/benchmarks/s6_constant_spring_counterexample.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule s6_euler_spring:
    """Euler (post-buckled) spring: force-displacement over RPM and spin-up (thesis Fig 6-7)."""
    input:
        rotor=ROTORS["bo105"],
    output:
        S6_DATA["euler_spring"],
    params:
        function="rotorabs.studies.s6.euler_spring",
        kwargs=plain(S6["euler_spring"]),
        title="S6 Euler (post-buckled) spring: force-displacement over RPM and spin-up (Fig 6-7)",
        solver=S6_SOLVER,
    log:
        "results/logs/s6_euler_spring.log",
    benchmark:
        "results/benchmarks/s6_euler_spring.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule s6_tables:
    """The S6 claims: every Chapter-6 number of the thesis against the S6 datasets."""
    input:
        fluid_elastic=S6_DATA["fluid_elastic"],
        nonlinear_spring=S6_DATA["nonlinear_spring"],
        thesis_claims=THESIS_CLAIMS,
    output:
        table_outputs(S6_TABLES, "S6"),
    params:
        tables=S6_TABLES,
        solver=S6_SOLVER,
    log:
        "results/logs/s6_tables.log",
    benchmark:
        "results/benchmarks/s6_tables.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/write_tables.py"


S6_TARGETS = [*S6_DATA.values(), *table_files(S6_TABLES), *study_figure_dirs("s6"), S6_KINK_COUNTEREXAMPLE,
              S6_CONSTANT_SPRING_COUNTEREXAMPLE]
