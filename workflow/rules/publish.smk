# The publishable bundle: every study dataset, a data dictionary with deposit notes, the data licence, a
# SHA-256 manifest, CITATION.cff, Zenodo metadata (from config publish:) and a deterministic archive
# (byte-stable on unchanged results).
PUBLISH_DIR = "results/publish"
PUBLISH_DATASETS = sorted(t for t in STUDY_TARGETS if t.endswith(".nc"))
PUBLISH_EXTRAS = ["results/report/claims.csv", *([SCENARIO_SCORECARD] if SCENARIO_TABLES else [])]
PUBLISH_TARGETS = [
    *[f"{PUBLISH_DIR}/{Path(p).parent.name}/{Path(p).name}" for p in PUBLISH_DATASETS],
    *[f"{PUBLISH_DIR}/{Path(p).name}" for p in PUBLISH_EXTRAS],
    *[f"{PUBLISH_DIR}/{n}" for n in ("README.md", "CITATION.cff", ".zenodo.json", "LICENSE", "MANIFEST.sha256")],
    f"{PUBLISH_DIR}/rotorabs-datasets.tar.gz",  # last: the archive, whose folder is the bundle's
]


rule publish:
    """The publishable bundle of every study dataset (results/publish/)."""
    input:
        datasets=PUBLISH_DATASETS,
        extras=PUBLISH_EXTRAS,
    output:
        PUBLISH_TARGETS,
    params:
        metadata=plain(config["publish"]),
        solver=solver("rotorabs.publish"),
    log:
        "results/logs/publish.log",
    benchmark:
        "results/benchmarks/publish.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/publish.py"
