# The input scenarios beside the stated run (config ``scenarios``; rotorabs.scenarios): what each one
# runs (the studies whose configuration it changes, and the figure families config names), and the
# scorecard of every thesis claim in the stated run and in each scenario.
SCENARIO_MODULES = {"reconciled": reconciled} if "reconciled" in SCENARIOS else {}


def scenario_path(path, name):
    """A path of the stated run, results/..., as the scenario ``name`` writes it: results/<name>/..."""
    return f"results/{name}/{path.removeprefix('results/')}"


def changed_studies(name):
    """The thesis studies whose configuration section or rotor files the scenario ``name`` changes."""
    theirs = SCENARIOS[name].config
    rotors_changed = theirs["rotors"] != config["rotors"]
    return [study for study in SCENARIO_MODULES[name].THESIS_STUDIES if theirs[study] != config[study] or rotors_changed]


def scenario_claims(name):
    """Study -> the claims table of the scenario ``name``: its own for a study it changes, else the stated run's."""
    scenario_module = SCENARIO_MODULES[name]
    changed = {scenario_module.THESIS_STUDIES[s]["claims"] for s in changed_studies(name)}
    return {study: scenario_path(path, name) if study in changed else path for study, path in REPORT_CLAIMS.items()}


def scenario_targets(name):
    """What the scenario ``name`` runs: the datasets and tables of the studies it changes (not their
    figures), and the figure families named in config scenarios.<name>.figure_families."""
    scenario_module = SCENARIO_MODULES[name]
    families = config["scenarios"][name]["figure_families"]
    unknown = sorted(set(families) - set(scenario_module.FIGURE_FAMILIES))
    if unknown:
        raise ValueError(f"config scenarios.{name}.figure_families: unknown figure families {unknown}; "
                         f"allowed: {sorted(scenario_module.FIGURE_FAMILIES)}")
    data = [t for s in changed_studies(name) for t in scenario_module.THESIS_STUDIES[s]["targets"]
            if not t.startswith("results/figures/")]
    return [scenario_path(t, name) for t in [*data, *(figure_dir(f) for f in families)]]


SCENARIO_TARGETS = [t for name in SCENARIO_MODULES for t in scenario_targets(name)]
SCENARIO_SCORECARD = "results/tables/scorecard_scenarios.csv"
SCENARIO_COUNTS = "results/tables/scorecard_scenarios_counts.csv"
SCENARIO_TABLES = [
    table("rotorabs.report.scenario_scorecard_frame", SCENARIO_SCORECARD, thesis_claims="thesis_claims",
          scenario_file="reconciled_file", kwargs={"scenario": "reconciled"},
          **{study: study for study in REPORT_CLAIMS}, **{f"reconciled_{study}": f"reconciled_{study}"
                                                          for study in REPORT_CLAIMS}),
    table("rotorabs.report.scenario_counts_frame", SCENARIO_COUNTS, thesis_claims="thesis_claims",
          scenario_file="reconciled_file", kwargs={"scenario": "reconciled"},
          **{study: study for study in REPORT_CLAIMS}, **{f"reconciled_{study}": f"reconciled_{study}"
                                                          for study in REPORT_CLAIMS}),
] if "reconciled" in SCENARIOS else []


if "reconciled" in SCENARIOS:

    rule scenario_scorecard:
        """Every thesis claim as stated and in the reconciled scenario (fitted, reproduced on validation,
        differs), with the reason, and the counts per study."""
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
