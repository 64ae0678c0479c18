# Study S4 (thesis Chapter 4): radial absorber vs embedded chordwise damper on the 2-dof rigid blade.
S4 = config["s4"]
S4_SOLVER = solver("rotorabs.studies.s4")
S4_DATA = {"comparison": "results/s4/s4_comparison.nc", "sensitivity": "results/s4/s4_sensitivity.nc",
           "identification": f"{IDENTIFICATION_DIR}/s4_chordwise_identification.nc"}
figure_families("s4", lambda family: {"comparison": S4_DATA["comparison"]}, lambda c: c["s4"])
REPORT_CLAIMS["S4"] = "results/tables/claims_s4.csv"
S4_TABLES = [
    report_table("s4_sensitivity", "s4_sensitivity", "S4: chordwise maxima (and the radial one) vs the unstated "
                 "hinge offset e and damper offset c_a", S4_DATA["sensitivity"],
                 "rotorabs.studies.s4.sensitivity_frame", sensitivity="sensitivity"),
    report_table("s4_chordwise_identification", "s4_chordwise_identification",
                 "S4 chordwise maxima: each unstated input fitted on a = 0.5 and tested on a = 0.3, 0.7 (lag-mode "
                 "damping in % critical)", S4_DATA["identification"],
                 "rotorabs.studies.identify_s4.validation_frame", identification="identification"),
    table("rotorabs.studies.s4.claims", REPORT_CLAIMS["S4"], comparison_ds="comparison",
          sensitivity_ds="sensitivity", thesis_claims="thesis_claims"),
]


rule s4_comparison:
    """S4 radial vs chordwise absorber over the Table 2-4 grid plus the tip (thesis Figs 4-3...4-26)."""
    output:
        S4_DATA["comparison"],
    params:
        function="rotorabs.studies.s4.comparison",
        kwargs=plain({**S4["grid"], **{k: S4[k] for k in ("nu_zeta", "zeta_L", "e", "c_a", "chord")}}),
        title="S4 radial vs chordwise absorber on the 2-dof rigid blade (thesis Figs 4-3 to 4-26)",
        solver=S4_SOLVER,
    log:
        "results/logs/s4_comparison.log",
    benchmark:
        "results/benchmarks/s4_comparison.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule s4_identify_chordwise:
    """Which unstated input explains the chordwise maxima: each candidate fitted on a = 0.5, tested on a = 0.3, 0.7."""
    input:
        thesis_claims=THESIS_CLAIMS,
    output:
        S4_DATA["identification"],
    params:
        function="rotorabs.studies.identify_s4.study",
        kwargs=plain(S4["identification"]),
        title="S4 chordwise maxima: unstated inputs identified on a = 0.5, validated on a = 0.3 and 0.7",
        solver=solver("rotorabs.studies.identify_s4"),
    log:
        "results/logs/s4_identify_chordwise.log",
    benchmark:
        "results/benchmarks/s4_identify_chordwise.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule s4_sensitivity:
    """Sensitivity of the chordwise maxima to the unstated hinge offset e and damper offset c_a."""
    output:
        S4_DATA["sensitivity"],
    params:
        function="rotorabs.studies.s4.sensitivity",
        kwargs=plain({**S4["sensitivity"], "nu_zeta": S4["nu_zeta"], "chord": S4["chord"]}),
        title="S4 sensitivity of the chordwise maxima to the hinge offset e and chordwise offset c_a",
        solver=S4_SOLVER,
    log:
        "results/logs/s4_sensitivity.log",
    benchmark:
        "results/benchmarks/s4_sensitivity.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule s4_tables:
    """The S4 sensitivity and identification tables and the S4 claims, as CSV and Markdown."""
    input:
        **S4_DATA,
        thesis_claims=THESIS_CLAIMS,
    output:
        table_outputs(S4_TABLES, "S4"),
    params:
        tables=S4_TABLES,
        solver=solver("rotorabs.studies.s4", "rotorabs.studies.identify_s4"),
    log:
        "results/logs/s4_tables.log",
    benchmark:
        "results/benchmarks/s4_tables.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/write_tables.py"


S4_TARGETS = [*S4_DATA.values(), *table_files(S4_TABLES), *study_figure_dirs("s4")]
