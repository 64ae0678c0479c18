# Study S5 part 2 (thesis Sections 5.6-5.9) and SD (Appendix D): aeroelastic response of the elastic
# blade with the absorber, propulsive trim, blade and hub loads, the waterbed FRF; the S5 claims.
S5R = S5["response"]
S5R_SOLVER = solver("rotorabs.studies.s5_response")
S5R_DATA = {
    "bo105_trim": "results/s5/s5_bo105_trim.nc",
    "hart1_trim": "results/s5/s5_hart1_trim.nc",
    "bo105_sweep": "results/s5/s5_bo105_sweep.nc",
    "hart1_sweep": "results/s5/s5_hart1_sweep.nc",
    "waterbed": "results/sd/sd_waterbed.nc",
}
S5R_SWEEPS = {k: S5R_DATA[k] for k in ("bo105_sweep", "hart1_sweep")}
S5_TRIM_IDENTIFICATION = f"{IDENTIFICATION_DIR}/s5_trim_identification.nc"
S5_HART1_TAIL_COUNTEREXAMPLE = f"{IDENTIFICATION_DIR}/s5_hart1_tail_counterexample.nc"
S5_HART1_COLLECTIVE_COUNTEREXAMPLE = f"{IDENTIFICATION_DIR}/s5_hart1_collective_counterexample.nc"


S5_FIGURE_DATA = {"s5_modes": {"fig_5_5": S5_DATA["fig_5-5"]}, "sd_frf": {"waterbed": S5R_DATA["waterbed"]}}
figure_families("s5", lambda family: S5_FIGURE_DATA.get(family, S5R_SWEEPS),
                lambda c: {"fig_5_5": c["s5"]["fig_5_5"], "response": c["s5"]["response"]})
S5_TABLES += [
    report_table("5-2", "table_5-2", "Table 5-2: baseline BO-105-type trim at mu = 0.35", S5R_DATA["bo105_trim"],
                 "rotorabs.studies.s5_response.table_5_2_frame", trim="bo105_trim", thesis_claims="thesis_claims"),
    report_table("5-4", "table_5-4", "Table 5-4: baseline HART I trim at mu = 0.35", S5R_DATA["hart1_trim"],
                 "rotorabs.studies.s5_response.table_5_4_frame", trim="hart1_trim", thesis_claims="thesis_claims"),
    report_table("s5_percentages", "s5_percentages", "Section 5.8: the chapter's percentages (changes of responses "
                 "and loads against the baseline)", f"{S5R_DATA['bo105_sweep']}, {S5R_DATA['hart1_sweep']}",
                 "rotorabs.studies.s5_response.percentages_frame", bo105_sweep="bo105_sweep",
                 hart1_sweep="hart1_sweep"),
    table("rotorabs.studies.s5.claims", REPORT_CLAIMS["S5"], table_5_5="table_5_5",
          table_5_3_elastic="table_5_3_elastic", table_5_6="table_5_6", bo105_trim="bo105_trim",
          bo105_sweep="bo105_sweep", hart1_trim="hart1_trim", hart1_sweep="hart1_sweep",
          thesis_claims="thesis_claims"),
]


rule s5_identify_trim:
    """The BO-105-type fuselage drag f_e/A at the identified root, fitted on alpha_s of Table 5-2, tested on the other angles."""
    input:
        rotor=ROTORS["bo105"],
        thesis_claims=THESIS_CLAIMS,
        root_identification=S5_DATA["root_identification"],
    output:
        S5_TRIM_IDENTIFICATION,
    params:
        function="rotorabs.studies.identify_s5_trim.bo105_study",
        kwargs=plain({**{k: S5R["bo105_trim"][k] for k in ("mu", "n_elements", "n_modes", "n_harmonics")},
                      **S5R["trim_identification"]}),
        title="S5 Table 5-2: fuselage drag f_e/A identified on alpha_s, validated on theta_75, theta_1c, theta_1s, "
              "phi_s; the tail-rotor thrust factor on theta_tr",
        solver=solver("rotorabs.studies.identify_s5_trim"),
    log:
        "results/logs/s5_identify_trim.log",
    benchmark:
        "results/benchmarks/s5_identify_trim.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule s5_hart1_tail_counterexample:
    """Table 5-4's HART I tail-rotor thrust against the main rotor's power balance at its shaft tilt (counter-example)."""
    input:
        rotor=ROTORS["hart1"],
        reference=ROTORS["bo105"],
        thesis_claims=THESIS_CLAIMS,
        hart1_trim=S5R_DATA["hart1_trim"],
    output:
        S5_HART1_TAIL_COUNTEREXAMPLE,
    params:
        function="rotorabs.studies.identify_s5_hart1.tail_thrust_counterexample",
        kwargs=plain(S5R["hart1_tail_counterexample"]),
        title="S5 Table 5-4: HART I tail-rotor thrust against the main rotor's power balance (counter-example)",
        solver=solver("rotorabs.studies.identify_s5_hart1"),
    log:
        "results/logs/s5_hart1_tail_counterexample.log",
    benchmark:
        "results/benchmarks/s5_hart1_tail_counterexample.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule s5_hart1_collective_counterexample:
    """Table 5-4's HART I collective against the collective lifting the notional vehicle at its cyclic and tilts (counter-example)."""
    input:
        rotor=ROTORS["hart1"],
        reference=ROTORS["bo105"],
        thesis_claims=THESIS_CLAIMS,
    output:
        S5_HART1_COLLECTIVE_COUNTEREXAMPLE,
    params:
        function="rotorabs.studies.identify_s5_hart1.collective_counterexample",
        kwargs=plain(S5R["hart1_collective_counterexample"]),
        title="S5 Table 5-4: HART I collective against the collective lifting the notional vehicle (counter-example)",
        solver=solver("rotorabs.studies.identify_s5_hart1"),
    log:
        "results/logs/s5_hart1_collective_counterexample.log",
    benchmark:
        "results/benchmarks/s5_hart1_collective_counterexample.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule s5_bo105_trim:
    """Baseline BO-105-type propulsive trim at mu = 0.35 (thesis Table 5-2)."""
    input:
        rotor=ROTORS["bo105"],
    output:
        S5R_DATA["bo105_trim"],
    params:
        function="rotorabs.studies.s5_response.bo105_baseline_trim",
        kwargs=plain(S5R["bo105_trim"]),
        title="BO-105-type baseline propulsive trim at mu = 0.35 (thesis Table 5-2)",
        solver=S5R_SOLVER,
    log:
        "results/logs/s5_bo105_trim.log",
    benchmark:
        "results/benchmarks/s5_bo105_trim.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule s5_hart1_trim:
    """Baseline HART I propulsive trim at mu = 0.35 (thesis Table 5-4)."""
    input:
        rotor=ROTORS["hart1"],
        reference_rotor=ROTORS["bo105"],
    output:
        S5R_DATA["hart1_trim"],
    params:
        function="rotorabs.studies.s5_response.hart1_baseline_trim",
        kwargs=plain(S5R["hart1_trim"]),
        title="HART I baseline propulsive trim at mu = 0.35 (thesis Table 5-4)",
        solver=S5R_SOLVER,
    log:
        "results/logs/s5_hart1_trim.log",
    benchmark:
        "results/benchmarks/s5_hart1_trim.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule s5_bo105_sweep:
    """BO-105-type blade responses, blade and hub loads with absorbers at the baseline controls."""
    input:
        rotor=ROTORS["bo105"],
        trim=S5R_DATA["bo105_trim"],
    output:
        S5R_DATA["bo105_sweep"],
    params:
        function="rotorabs.studies.s5_response.bo105_absorber_sweep",
        kwargs=plain(S5R["bo105_sweep"]),
        title="BO-105-type blade responses, blade and hub loads with absorbers at the baseline controls",
        solver=S5R_SOLVER,
    log:
        "results/logs/s5_bo105_sweep.log",
    benchmark:
        "results/benchmarks/s5_bo105_sweep.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule s5_hart1_sweep:
    """HART I blade responses, blade and hub loads with absorbers at the baseline controls."""
    input:
        rotor=ROTORS["hart1"],
        reference_rotor=ROTORS["bo105"],
        trim=S5R_DATA["hart1_trim"],
    output:
        S5R_DATA["hart1_sweep"],
    params:
        function="rotorabs.studies.s5_response.hart1_absorber_sweep",
        kwargs=plain(S5R["hart1_sweep"]),
        title="HART I blade responses, blade and hub loads with absorbers at the baseline controls",
        solver=S5R_SOLVER,
    log:
        "results/logs/s5_hart1_sweep.log",
    benchmark:
        "results/benchmarks/s5_hart1_sweep.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule sd_waterbed:
    """Elastic blade FRF with and without the absorber (thesis Appendix D, Figs D-1, D-2)."""
    input:
        rotor=ROTORS["bo105"],
    output:
        S5R_DATA["waterbed"],
    params:
        function="rotorabs.studies.s5_response.waterbed_frf",
        kwargs=plain(S5R["waterbed"]),
        title="Elastic blade FRF with and without the absorber (thesis Appendix D, Figs D-1, D-2)",
        solver=S5R_SOLVER,
    log:
        "results/logs/sd_waterbed.log",
    benchmark:
        "results/benchmarks/sd_waterbed.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule s5_tables:
    """Tables 5-2 ... 5-6, the structural-root and percentages tables and the S5 claims, as CSV and Markdown."""
    input:
        table_5_5=S5_DATA["table_5-5"],
        table_5_3_elastic=S5_DATA["table_5-3_elastic"],
        table_5_6=S5_DATA["table_5-6"],
        root_offset=S5_DATA["root_offset"],
        root_identification=S5_DATA["root_identification"],
        root_cross_validation=S5_DATA["root_cross_validation"],
        rigid=RIGID_TABLE_5_3,
        **{k: S5R_DATA[k] for k in ("bo105_trim", "hart1_trim", "bo105_sweep", "hart1_sweep")},
        thesis_claims=THESIS_CLAIMS,
    output:
        table_outputs(S5_TABLES, "S5"),
    params:
        tables=S5_TABLES,
        solver=solver("rotorabs.studies.s5_modes", "rotorabs.studies.s5_response", "rotorabs.studies.s5",
                      "rotorabs.studies.identify_s5_root"),
    log:
        "results/logs/s5_tables.log",
    benchmark:
        "results/benchmarks/s5_tables.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/write_tables.py"


S5_TARGETS += [*S5R_DATA.values(), *table_files(S5_TABLES), *study_figure_dirs("s5"), S5_TRIM_IDENTIFICATION,
               S5_HART1_TAIL_COUNTEREXAMPLE, S5_HART1_COLLECTIVE_COUNTEREXAMPLE]
