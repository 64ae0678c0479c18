# The reproduction report: an index (scorecard at a glance, the thesis' known inconsistencies), one page per
# thesis chapter (each figure beside its caption, case and claims; the tables) and the claims page; static
# HTML from the package templates (rotorabs/templates, inputs: editing one rebuilds the report), offline.
REPORT_TARGETS = ["results/report/report.html", "results/report/claims.csv"]
REPORT_DATASETS = {  # the datasets the report's inconsistency section reads its evidence from
    "s6_nonlinear_spring": S6_DATA["nonlinear_spring"],
    "s3_baseline": S3_DATA["baseline"],
    "s5_table_5-5": S5_DATA["table_5-5"],
    "s5_hart1_tail_counterexample": S5_HART1_TAIL_COUNTEREXAMPLE,
    "s5_hart1_collective_counterexample": S5_HART1_COLLECTIVE_COUNTEREXAMPLE,
}
SCORECARD_TABLES = [table("rotorabs.report.scorecard_frame", REPORT_TARGETS[1], thesis_claims="thesis_claims",
                          **{study: study for study in REPORT_CLAIMS})]
# the figure families each scenario draws too (config scenarios.<name>.figure_families): the report shows
# them beside the stated run's
SCENARIO_FAMILIES = {name: config["scenarios"][name]["figure_families"] for name in SCENARIO_MODULES}
REPORT_FIGURES = [
    {"number": n, "module": spec["module"], "png": figure_png(family, n), "family": family,
     "dataset": ", ".join(spec["inputs"].values()), "context": spec["context"],
     "default_context": spec["default_context"],
     "scenarios": {name: scenario_path(figure_png(family, n), name)
                   for name, families in SCENARIO_FAMILIES.items() if family in families}}
    for family, spec in FIGURE_FAMILIES.items() for n in spec["numbers"]
]
# The report's pages: the index (report.html), one page per thesis chapter with figures or tables, the claims
REPORT_PAGES = [f"results/report/{p}" for p in report_pages(REPORT_FIGURES, REPORT_TABLES)]
REPORT_TEMPLATES = sorted(str(p.relative_to(REPO)) for p in (REPO / "rotorabs" / "templates").iterdir())


rule scorecard:
    """The claims scorecard: every thesis claim with its computed value and status (CSV)."""
    input:
        **REPORT_CLAIMS,
        thesis_claims=THESIS_CLAIMS,
    output:
        table_outputs(SCORECARD_TABLES, "Scorecard"),
    params:
        tables=SCORECARD_TABLES,
        solver=solver("rotorabs.report"),
    log:
        "results/logs/scorecard.log",
    benchmark:
        "results/benchmarks/scorecard.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/write_tables.py"


rule report:
    """The reproduction report (HTML, figures embedded), from every figure family, table and claims table."""
    input:
        figures=[figure_dir(f) for f in FIGURE_FAMILIES],
        scenario_figures=[scenario_path(figure_dir(f), name) for name, families in SCENARIO_FAMILIES.items()
                          for f in families],
        tables=[t["csv"] for t in REPORT_TABLES],
        claims=list(REPORT_CLAIMS.values()),
        thesis_claims=THESIS_CLAIMS,
        captions=THESIS_CAPTIONS,
        rotors=list(ROTORS.values()),
        datasets=list(REPORT_DATASETS.values()),
        templates=[repo_file(p) for p in REPORT_TEMPLATES],
        scenario_counts=[SCENARIO_COUNTS] if SCENARIO_TABLES else [],
    output:
        html=REPORT_TARGETS[0],
        pages=REPORT_PAGES[1:],
    params:
        figures=REPORT_FIGURES,
        report_tables=REPORT_TABLES,
        claims=REPORT_CLAIMS,
        rotors=ROTORS,
        datasets=REPORT_DATASETS,
        solver=solver("rotorabs.report", "rotorabs.scenarios"),
    log:
        "results/logs/report.log",
    benchmark:
        "results/benchmarks/report.tsv"
    conda:
        ENV
    script:
        "../scripts/write_report.py"
