# The input scenarios beside the stated run (config ``scenarios``; rotorabs.scenarios): what each one
# runs (the studies whose configuration it changes, and the figure families config names: scenario_targets
# in common.smk), and the scorecard of every thesis claim in the stated run and in each scenario.
SCENARIO_MODULES = {"reconciled": reconciled} if "reconciled" in SCENARIOS else {}


SCENARIO_TARGETS = [t for name in SCENARIO_MODULES for t in scenario_targets(name)]
SCENARIO_SCORECARD = "results/tables/scorecard_scenarios.csv"
SCENARIO_COUNTS = "results/tables/scorecard_scenarios_counts.csv"
SCENARIO_ARGS = {"thesis_claims": "thesis_claims", "scenario_file": "reconciled_file",
                 **{study: study for study in REPORT_CLAIMS},
                 **{f"reconciled_{study}": f"reconciled_{study}" for study in REPORT_CLAIMS}}
SCENARIO_TABLES = [
    table("rotorabs.report.scenario_scorecard_frame", SCENARIO_SCORECARD, kwargs={"scenario": "reconciled"},
          **SCENARIO_ARGS),
    table("rotorabs.report.scenario_counts_frame", SCENARIO_COUNTS, kwargs={"scenario": "reconciled"},
          **SCENARIO_ARGS),
] if "reconciled" in SCENARIOS else []


if "reconciled" in SCENARIOS:

    rule scenario_scorecard:
        """Every thesis claim's status as stated and in the reconciled scenario, and the counts per study."""
        input:
            **REPORT_CLAIMS,
            **{f"reconciled_{study}": path for study, path in scenario_claims("reconciled").items()},
            thesis_claims=THESIS_CLAIMS,
            reconciled_file=repo_file(config["scenarios"]["reconciled"]["file"]),
        output:
            table_outputs(SCENARIO_TABLES, "Scorecard"),
        params:
            tables=SCENARIO_TABLES,
            solver=solver("rotorabs.report", "rotorabs.scenarios"),
        log:
            "results/logs/scenario_scorecard.log",
        benchmark:
            "results/benchmarks/scenario_scorecard.tsv"
        priority: BEFORE_FIGURES
        conda:
            ENV
        script:
            "../scripts/write_tables.py"

    SCENARIO_TARGETS += [SCENARIO_SCORECARD, SCENARIO_COUNTS]
