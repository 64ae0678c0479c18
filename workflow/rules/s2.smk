# Study S2 (thesis Chapter 2): rigid blade with a radial absorber, 2 dof.
S2 = config["s2"]
S2_SOLVER = solver("rotorabs.studies.s2")
S2_COMMON = {"nu_zeta": S2["nu_zeta"], "zeta_L": S2["zeta_L"]}
S2_DATA = {**{k: f"results/s2/s2_{k}.nc" for k in ("modal", "frf", "amplitude_1rev", "table_5-3")},
           "nu_zeta_identification": f"{IDENTIFICATION_DIR}/s2_nu_zeta_identification.nc",
           "nu_zeta_cross_validation": f"{IDENTIFICATION_DIR}/s2_nu_zeta_cross_validation.nc"}
# the identification's settings; the cross-validation runs the same ones on the other fold
S2_IDENTIFICATION = {k: v for k, v in S2["nu_zeta_identification"].items() if k != "cross_validation_fold"}
S2_FIGURE_DATA = {"s2_modal": {"modal": S2_DATA["modal"]}, "s2_frf": {"frf": S2_DATA["frf"]},
                  "s2_amplitude": {"amplitude": S2_DATA["amplitude_1rev"]}}
figure_families("s2", S2_FIGURE_DATA.get, lambda c: {k: c["s2"][k] for k in ("nu_zeta", "zeta_L", "grid", "frf")})
REPORT_CLAIMS["S2"] = "results/tables/claims_s2.csv"
S2_TABLES = [
    report_table("5-3", "table_5-3", "Table 5-3, rigid-blade column: lag-mode damping (% critical) at alpha_f = 1, "
                 "at the scored nu_zeta (s2.table_5_3.nu_zeta) and the least-squares one of all rows", S2_DATA["table_5-3"],
                 "rotorabs.studies.s2.table_5_3_frame", table="table"),
    report_table("s2_nu_zeta_identification", "s2_nu_zeta_identification",
                 "Table 5-3 rigid column: nu_zeta identified on the odd rows (fitted) and tested on the even rows "
                 "(validation), lag-mode damping in % critical", S2_DATA["nu_zeta_identification"],
                 "rotorabs.studies.identify_s2.validation_frame", identification="identification"),
    report_table("s2_nu_zeta_cross_validation", "s2_nu_zeta_cross_validation",
                 "Table 5-3 rigid column, cross-validation: nu_zeta identified on the even rows (fitted) and tested on "
                 "the odd rows, to which the reconciled scenario's nu_zeta was fitted, lag-mode damping in % critical",
                 S2_DATA["nu_zeta_cross_validation"], "rotorabs.studies.identify_s2.validation_frame",
                 identification="cross_validation"),
    table("rotorabs.studies.s2.claims", REPORT_CLAIMS["S2"], modal="modal", amplitude="amplitude", table="table",
          thesis_claims="thesis_claims"),
]


rule s2_modal:
    """S2 modal sweep over the Table 2-4 grid: lag and absorber modes (thesis Figs 2-4...2-12)."""
    output:
        S2_DATA["modal"],
    params:
        function="rotorabs.studies.s2.modal_sweep",
        kwargs=plain({**S2["grid"], **S2_COMMON}),
        title="S2 modal sweep: rigid blade with radial absorber (thesis Figs 2-4 to 2-12)",
        solver=S2_SOLVER,
    log:
        "results/logs/s2_modal.log",
    benchmark:
        "results/benchmarks/s2_modal.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule s2_frf:
    """S2 frequency response to a harmonic lag moment, with and without absorber (Figs 2-13...2-15)."""
    output:
        S2_DATA["frf"],
    params:
        function="rotorabs.studies.s2.frequency_response",
        kwargs=plain({**S2["frf"], **S2_COMMON}),
        title="S2 frequency response to a harmonic lag moment (thesis Figs 2-13 to 2-15)",
        solver=S2_SOLVER,
    log:
        "results/logs/s2_frf.log",
    benchmark:
        "results/benchmarks/s2_frf.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule s2_amplitude_1rev:
    """S2 1/rev absorber amplitude per degree of lag over the Table 2-4 grid (Figs 2-16...2-24)."""
    output:
        S2_DATA["amplitude_1rev"],
    params:
        function="rotorabs.studies.s2.absorber_amplitude_1rev",
        kwargs=plain({**S2["grid"], **S2_COMMON}),
        title="S2 1/rev absorber amplitude per degree of lag (thesis Figs 2-16 to 2-24)",
        solver=S2_SOLVER,
    log:
        "results/logs/s2_amplitude_1rev.log",
    benchmark:
        "results/benchmarks/s2_amplitude_1rev.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule s2_table_5_3:
    """Rigid-blade column of thesis Table 5-3 at the scored nu_zeta and the least-squares one of all rows."""
    input:
        thesis_claims=THESIS_CLAIMS,
    output:
        S2_DATA["table_5-3"],
    params:
        function="rotorabs.studies.s2.table_5_3_study",
        kwargs=plain({"nu_zeta": S2["table_5_3"]["nu_zeta"],
                      "bounds": S2["table_5_3"]["identify_bounds"]}),
        title="S2 rigid-blade column of thesis Table 5-3 (alpha_f = 1, 27 cases)",
        solver=S2_SOLVER,
    log:
        "results/logs/s2_table_5_3.log",
    benchmark:
        "results/benchmarks/s2_table_5_3.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule s2_identify_nu_zeta:
    """Table 5-3 rigid-blade nu_zeta identified on the odd thesis rows, validated on the even rows (rotorabs.identify)."""
    input:
        thesis_claims=THESIS_CLAIMS,
    output:
        S2_DATA["nu_zeta_identification"],
    params:
        function="rotorabs.studies.identify_s2.study",
        kwargs=plain(S2_IDENTIFICATION),
        title="S2 Table 5-3 rigid column: nu_zeta identified on the odd rows, validated on the even rows",
        solver=solver("rotorabs.studies.identify_s2"),
    log:
        "results/logs/s2_identify_nu_zeta.log",
    benchmark:
        "results/benchmarks/s2_identify_nu_zeta.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule s2_cross_validate_nu_zeta:
    """The same nu_zeta identification on the other fold: the rows the scenario's nu_zeta was fitted to, tested."""
    input:
        thesis_claims=THESIS_CLAIMS,
    output:
        S2_DATA["nu_zeta_cross_validation"],
    params:
        function="rotorabs.studies.identify_s2.study",
        kwargs=plain({**S2_IDENTIFICATION, "fold": S2["nu_zeta_identification"]["cross_validation_fold"]}),
        title="S2 Table 5-3 rigid column, cross-validation: nu_zeta identified on the other fold of rows",
        solver=solver("rotorabs.studies.identify_s2"),
    log:
        "results/logs/s2_cross_validate_nu_zeta.log",
    benchmark:
        "results/benchmarks/s2_cross_validate_nu_zeta.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule s2_tables:
    """Table 5-3 (rigid column) and the S2 claims, as CSV and Markdown."""
    input:
        modal=S2_DATA["modal"],
        amplitude=S2_DATA["amplitude_1rev"],
        table=S2_DATA["table_5-3"],
        identification=S2_DATA["nu_zeta_identification"],
        cross_validation=S2_DATA["nu_zeta_cross_validation"],
        thesis_claims=THESIS_CLAIMS,
    output:
        table_outputs(S2_TABLES, "S2"),
    params:
        tables=S2_TABLES,
        solver=solver("rotorabs.studies.s2", "rotorabs.studies.identify_s2"),
    log:
        "results/logs/s2_tables.log",
    benchmark:
        "results/benchmarks/s2_tables.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/write_tables.py"


S2_TARGETS = [*S2_DATA.values(), *table_files(S2_TABLES), *study_figure_dirs("s2")]
