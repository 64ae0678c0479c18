# The input scenarios beside the stated run (config ``scenarios``; rotorabs.scenarios): what each one
# runs (the studies whose configuration it changes, and the figure families config names: scenario_targets
# in common.smk), and the scorecard of every thesis claim in the stated run and in each scenario.
SCENARIO_MODULES = {"reconciled": reconciled} if "reconciled" in SCENARIOS else {}


SCENARIO_TARGETS = [t for name in SCENARIO_MODULES for t in scenario_targets(name)]
SCENARIO_SCORECARD = "results/tables/scorecard_scenarios.csv"
SCENARIO_COUNTS = "results/tables/scorecard_scenarios_counts.csv"
# the datasets of the scenario file's explained entries (counter-examples), inputs evidence_<i>
SCENARIO_EVIDENCE = {f"evidence_{i}": entry["dataset"]
                     for i, entry in enumerate(SCENARIOS["reconciled"].explained)} if "reconciled" in SCENARIOS else {}
# the datasets of the identified inputs' cross-validations, inputs cross_validation_<i> (i: the input's index)
SCENARIO_CROSS_VALIDATION = {f"cross_validation_{i}": entry["cross_validation"]["dataset"]
                             for i, entry in enumerate(SCENARIOS["reconciled"].identified)
                             if "cross_validation" in entry} if "reconciled" in SCENARIOS else {}
SCENARIO_ARGS = {"thesis_claims": "thesis_claims", "scenario_file": "reconciled_file",
                 **{study: study for study in REPORT_CLAIMS},
                 **{f"reconciled_{study}": f"reconciled_{study}" for study in REPORT_CLAIMS},
                 **{key: key for key in SCENARIO_EVIDENCE}, **{key: key for key in SCENARIO_CROSS_VALIDATION}}
COUNTEREXAMPLES = "results/tables/s6_s7_counterexamples.csv"
SCENARIO_TABLES = [
    table("rotorabs.report.scenario_scorecard_frame", SCENARIO_SCORECARD, kwargs={"scenario": "reconciled"},
          **SCENARIO_ARGS),
    table("rotorabs.report.scenario_counts_frame", SCENARIO_COUNTS, kwargs={"scenario": "reconciled"},
          **SCENARIO_ARGS),
    table("rotorabs.studies.identify_s6_s7.validation_frame", COUNTEREXAMPLES, COUNTEREXAMPLES.replace(".csv", ".md"),
          "S6 and S7 claims explained by a thesis inconsistency: the model value, the thesis' and the computed "
          "alternative that reproduces it", kink="s6_kink", damper="s7_damper"),
] if "reconciled" in SCENARIOS else []


if "reconciled" in SCENARIOS:

    rule scenario_scorecard:
        """Every thesis claim's status as stated and reconciled, the counts per study, the S6/S7 counter-examples."""
        input:
            **REPORT_CLAIMS,
            **{f"reconciled_{study}": path for study, path in scenario_claims("reconciled").items()},
            **SCENARIO_EVIDENCE,
            **SCENARIO_CROSS_VALIDATION,
            s6_kink=S6_KINK_COUNTEREXAMPLE,
            s7_damper=S7_DAMPER_COUNTEREXAMPLE,
            thesis_claims=THESIS_CLAIMS,
            reconciled_file=repo_file(config["scenarios"]["reconciled"]["file"]),
        output:
            table_outputs(SCENARIO_TABLES, "Scorecard"),
        params:
            tables=SCENARIO_TABLES,
            solver=solver("rotorabs.report", "rotorabs.scenarios", "rotorabs.studies.identify_s6_s7"),
        log:
            "results/logs/scenario_scorecard.log",
        benchmark:
            "results/benchmarks/scenario_scorecard.tsv"
        priority: BEFORE_FIGURES
        conda:
            ENV
        script:
            "../scripts/write_tables.py"

    SCENARIO_TARGETS += [SCENARIO_SCORECARD, SCENARIO_COUNTS, COUNTEREXAMPLES]
