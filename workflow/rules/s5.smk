# Study S5 part 1 (thesis Chapter 5, Appendix C): the elastic flap-lag blade with the absorber, its
# structure and modes (Tables 5-3, 5-5, 5-6, Fig 5-5).
S5 = config["s5"]
S5_SOLVER = solver("rotorabs.studies.s5_modes")
S5_DATA = {**{k: f"results/s5/s5_{k}.nc" for k in ("table_5-5", "table_5-3_elastic", "table_5-6", "fig_5-5",
                                                    "root_offset")},
           "root_identification": f"{IDENTIFICATION_DIR}/s5_root_identification.nc",
           "root_cross_validation": f"{IDENTIFICATION_DIR}/s5_root_cross_validation.nc"}
# the identification's settings; the cross-validation runs the same ones on the other split
S5_ROOT_IDENTIFICATION = {k: v for k, v in S5["root_identification"].items() if k != "cross_validation_split"}
RIGID_TABLE_5_3 = S2_DATA["table_5-3"]
REPORT_CLAIMS["S5"] = "results/tables/claims_s5.csv"
S5_TABLES = [  # written by rule s5_tables (s5_response.smk) with the part-2 tables and the S5 claims
    report_table("5-5", "table_5-5", "Table 5-5: HART I natural frequencies (Hz), thesis, RCAS and computed",
                 S5_DATA["table_5-5"], "rotorabs.studies.s5_modes.table_5_5_frame", table_5_5="table_5_5",
                 thesis_claims="thesis_claims"),
    report_table("5-3", "table_5-3_elastic", "Table 5-3: lag-mode damping (% critical), elastic and rigid blades",
                 f"{S5_DATA['table_5-3_elastic']}, {RIGID_TABLE_5_3}", "rotorabs.studies.s5_modes.table_5_3_elastic_frame",
                 elastic="table_5_3_elastic", rigid="rigid", thesis_claims="thesis_claims"),
    report_table("5-6", "table_5-6", "Table 5-6: HART I lag-mode damping (% critical), elastic and rigid",
                 S5_DATA["table_5-6"], "rotorabs.studies.s5_modes.table_5_6_frame", table_5_6="table_5_6",
                 thesis_claims="thesis_claims"),
    report_table("s5_root_offset", "s5_root_offset", "BO-105-type blade: first lag frequency and Table 5-3 elastic "
                 "damping vs structural root", S5_DATA["root_offset"], "rotorabs.studies.s5_modes.root_offset_frame",
                 sensitivity="root_offset", thesis_claims="thesis_claims"),
    report_table("s5_root_identification", "s5_root_identification",
                 "Table 5-3 elastic column: structural root r0 of the BO-105-type blade identified on the odd rows "
                 "(fitted) and tested on the even rows (validation), lag-mode damping in % critical",
                 S5_DATA["root_identification"], "rotorabs.studies.identify_s5_root.validation_frame",
                 identification="root_identification"),
    report_table("s5_root_cross_validation", "s5_root_cross_validation",
                 "Table 5-3 elastic column, cross-validation: r0 identified on the even rows (fitted) and tested on the "
                 "odd rows, to which the reconciled scenario's r0 was fitted, lag-mode damping in % critical",
                 S5_DATA["root_cross_validation"], "rotorabs.studies.identify_s5_root.validation_frame",
                 identification="root_cross_validation"),
]


rule s5_table_5_5:
    """HART I natural frequencies of the elastic flap-lag blade vs RCAS (thesis Table 5-5)."""
    input:
        rotor=ROTORS["hart1"],
    output:
        S5_DATA["table_5-5"],
    params:
        function="rotorabs.studies.s5_modes.table_5_5",
        kwargs=plain(S5["table_5_5"]),
        title="HART I frequencies vs RCAS (thesis Table 5-5)",
        solver=S5_SOLVER,
    log:
        "results/logs/s5_table_5_5.log",
    benchmark:
        "results/benchmarks/s5_table_5_5.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule s5_table_5_3_elastic:
    """BO-105-type elastic blade lag damping with the absorber (thesis Table 5-3, elastic column)."""
    input:
        rotor=ROTORS["bo105"],
    output:
        S5_DATA["table_5-3_elastic"],
    params:
        function="rotorabs.studies.s5_modes.table_5_3_elastic",
        kwargs=plain(S5["table_5_3_elastic"]),
        title="BO-105-type elastic blade lag damping (thesis Table 5-3, elastic column)",
        solver=S5_SOLVER,
    log:
        "results/logs/s5_table_5_3_elastic.log",
    benchmark:
        "results/benchmarks/s5_table_5_3_elastic.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule s5_table_5_6:
    """HART I elastic blade lag damping with the absorber (thesis Table 5-6)."""
    input:
        rotor=ROTORS["hart1"],
    output:
        S5_DATA["table_5-6"],
    params:
        function="rotorabs.studies.s5_modes.table_5_6",
        kwargs=plain(S5["table_5_6"]),
        title="HART I elastic blade lag damping (thesis Table 5-6)",
        solver=S5_SOLVER,
    log:
        "results/logs/s5_table_5_6.log",
    benchmark:
        "results/benchmarks/s5_table_5_6.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule s5_fig_5_5:
    """First lag mode shapes: uniform hingeless, HART I and rigid blades (thesis Fig 5-5)."""
    input:
        uniform_rotor=ROTORS["bo105"],
        hart1_rotor=ROTORS["hart1"],
    output:
        S5_DATA["fig_5-5"],
    params:
        function="rotorabs.studies.s5_modes.fig_5_5",
        kwargs=plain(S5["fig_5_5"]),
        title="First lag mode shapes (thesis Fig 5-5)",
        solver=S5_SOLVER,
    log:
        "results/logs/s5_fig_5_5.log",
    benchmark:
        "results/benchmarks/s5_fig_5_5.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule s5_root_offset:
    """Sensitivity of the BO-105-type lag frequency and damping to the unstated structural root."""
    input:
        rotor=ROTORS["bo105"],
        rigid=RIGID_TABLE_5_3,
    output:
        S5_DATA["root_offset"],
    params:
        function="rotorabs.studies.s5_modes.root_offset_sensitivity",
        kwargs=plain({**S5["root_offset_sensitivity"],
                      **{k: S5["table_5_3_elastic"][k] for k in ("a", "zeta_a", "alpha_m")}}),
        title="Sensitivity of the BO-105-type lag frequency and damping to the structural root",
        solver=S5_SOLVER,
    log:
        "results/logs/s5_root_offset.log",
    benchmark:
        "results/benchmarks/s5_root_offset.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule s5_identify_root:
    """Table 5-3 elastic column: the BO-105-type structural root identified on the odd rows, validated on the even rows."""
    input:
        rotor=ROTORS["bo105"],
        thesis_claims=THESIS_CLAIMS,
    output:
        S5_DATA["root_identification"],
    params:
        function="rotorabs.studies.identify_s5_root.study",
        kwargs=plain(S5_ROOT_IDENTIFICATION),
        title="S5 Table 5-3 elastic column: structural root identified on the odd rows, validated on the even rows",
        solver=solver("rotorabs.studies.identify_s5_root"),
    log:
        "results/logs/s5_identify_root.log",
    benchmark:
        "results/benchmarks/s5_identify_root.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


S5_TARGETS = [*S5_DATA.values()]


rule s5_cross_validate_root:
    """The same structural-root identification on the other split: the rows the scenario's r0 was fitted to, tested."""
    input:
        rotor=ROTORS["bo105"],
        thesis_claims=THESIS_CLAIMS,
    output:
        S5_DATA["root_cross_validation"],
    params:
        function="rotorabs.studies.identify_s5_root.study",
        kwargs=plain({**S5_ROOT_IDENTIFICATION, "split_name": S5["root_identification"]["cross_validation_split"]}),
        title="S5 Table 5-3 elastic column, cross-validation: structural root identified on the other split of rows",
        solver=solver("rotorabs.studies.identify_s5_root"),
    log:
        "results/logs/s5_cross_validate_root.log",
    benchmark:
        "results/benchmarks/s5_cross_validate_root.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"
