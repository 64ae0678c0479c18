# The helpers every study's rules use: paths, parameters, figure families, tables and report registries.
# Included by common.smk (the run's configuration) and by workflow/scenario.smk (the thesis studies under
# a scenario's configuration, a module: the same rules, results/<scenario>/...). Nothing here imports
# numpy or the models: planning the DAG stays fast.
import csv
import os
import sys
from pathlib import Path

REPO = Path(workflow.basedir)  # the directory of the Snakefile: the repository
sys.path.insert(0, str(REPO))
from rotorabs.config import load as load_config  # noqa: E402
from rotorabs.provenance import solver_hash  # noqa: E402
from rotorabs.report_pages import chapter_label, chapter_of, pages as report_pages  # noqa: E402
# Identification jobs (rotorabs.identify) find the inputs the thesis leaves unstated and show what no input
# explains. Their datasets (results/identification/) are what a scenario cites, the same for every scenario:
# a scenario's module does not run them again (the Snakefile excludes their rules and leaves the directory
# out of the module's replace_prefix).
from rotorabs.scenarios import IDENTIFICATION_DIR  # noqa: E402


def solver(*modules):
    """A job's code hash (a param: a change reruns the job): the sources of ``modules``, of the job layer
    every job script runs (rotorabs.jobs) and of every rotorabs module they import, transitively."""
    return solver_hash(*modules, "rotorabs.jobs")


ENV = "../envs/rotorabs.yaml"  # the software environment of every rule (snakemake --use-conda)
# Scheduling: of the jobs ready to run, compute, tables and publish jobs go first (they are short and
# unlock the figure jobs and publish, which then overlap the figures), then figure jobs by size
# (family_priority), the report last (a rule without priority has 0).
BEFORE_FIGURES = 1000


def repo_file(path):
    """A file of the repository (or a user file) named in the configuration, as a path relative to
    the working directory: relative config paths are relative to the repository, so the same
    configuration works from any working directory and a moved checkout plans nothing."""
    p = Path(path)
    return os.path.relpath(p if p.is_absolute() else REPO / p)


ROTORS = {name: repo_file(path) for name, path in config["rotors"].items()}
THESIS_CLAIMS = repo_file(config["thesis_claims"])
THESIS_CAPTIONS = repo_file(config["thesis_captions"])


def plain(value):
    """Parameters with mapping keys sorted recursively, so that reordering keys in a configuration
    file does not count as a parameter change (Snakemake compares params)."""
    if isinstance(value, dict):
        return {k: plain(value[k]) for k in sorted(value)}
    if isinstance(value, list | tuple):
        return [plain(v) for v in value]
    return value


# ---------------------------------------------------------------- figures
# A figure family is the set of thesis figures one job draws: FIGURE_FAMILIES[family] = the module
# rotorabs.figures.<family> that draws them and the datasets it reads ({key: path}); the figure
# numbers come from the study's ``figures`` block of the configuration.
FIGURE_FAMILIES = {}
FIGURE_FORMATS = config["figure_files"]["formats"]
FIGURE_DPI = config["figure_files"]["dpi"]


DEFAULT_CONFIG = load_config(REPO / "config" / "config.yaml", [], {})
"""The default study matrix alone (no overlay): the report shows, beside each figure, what differs from it."""


def figure_families(study, datasets_of, context_of):
    """Register the figure families of ``study`` (config[study]["figures"]): a family is drawn by the
    module rotorabs.figures.<family>, ``datasets_of(family)`` gives its datasets, ``context_of(config)`` the
    parameters shown beside the figures in the report, taken from the run's configuration (``context``) and
    from the default one (``default_context``). Families with no figures selected are skipped."""
    def context(cfg):
        return plain({k: v for k, v in context_of(cfg).items() if k != "figures"})

    for family, numbers in sorted(config[study]["figures"].items()):  # key order is not a change
        if numbers:
            FIGURE_FAMILIES[family] = {"study": study, "module": f"rotorabs.figures.{family}",
                                       "numbers": list(numbers), "inputs": datasets_of(family),
                                       "context": context(config), "default_context": context(DEFAULT_CONFIG)}


def family_priority(wildcards):
    """Figure jobs by their size (the number of figures), largest first: on a few cores the long
    families do not end up last, alone on one core."""
    return len(FIGURE_FAMILIES[wildcards.family]["numbers"])


def figure_dir(family):
    return f"results/figures/{family}"


def figure_png(family, number):
    return f"{figure_dir(family)}/fig_{number}.png"


def study_figure_dirs(study):
    return [figure_dir(f) for f, spec in FIGURE_FAMILIES.items() if spec["study"] == study]


def family_inputs(wildcards):
    return FIGURE_FAMILIES[wildcards.family]["inputs"]


def family_module(wildcards):
    return FIGURE_FAMILIES[wildcards.family]["module"]


def family_numbers(wildcards):
    return FIGURE_FAMILIES[wildcards.family]["numbers"]


def family_solver(wildcards):
    return solver(FIGURE_FAMILIES[wildcards.family]["module"], "rotorabs.figures.jobs")


# ---------------------------------------------------------------- Snakemake's own report (snakemake --report)
# Figures and tables are report() outputs: figures by thesis chapter (category) and family (subcategory),
# each with its thesis caption (workflow/report/figure.rst); tables by study.
with open(THESIS_CAPTIONS, newline="", encoding="utf-8") as _captions:
    FIGURE_CAPTIONS = {row["number"]: row["caption"] for row in csv.DictReader(_captions) if row["kind"] == "figure"}


def thesis_chapter(number):
    """The report category of a figure number: ``Chapter 5`` for ``5-12``, ``Appendix E`` for ``E-3``."""
    return chapter_label(chapter_of(str(number)))


def family_captions(wildcards):
    """Thesis caption of each figure of the family (the extras that are not thesis figures say so)."""
    return {n: FIGURE_CAPTIONS.get(n, "not a thesis figure: another view of the same datasets")
            for n in FIGURE_FAMILIES[wildcards.family]["numbers"]}


def figure_family_output():
    """The figures rule's output: the family's folder, its PNGs registered for Snakemake's report."""
    return report(directory("results/figures/{family}"), patterns=["fig_{number}.png"],
                  caption="../report/figure.rst", category=lambda wildcards: thesis_chapter(wildcards.number),
                  subcategory="{family}", labels={"figure": "{number}"})


def table_outputs(tables, category):
    """The files a tables job writes, the CSVs registered for Snakemake's report under ``category``."""
    out = []
    for t in tables:
        out.append(report(t["csv"], category="Tables", subcategory=category, caption="../report/table.rst",
                          labels={"table": Path(t["csv"]).stem, "caption": t["caption"] or "claims"}))
        if t["md"]:
            out.append(t["md"])
    return out


# ---------------------------------------------------------------- report registries
REPORT_TABLES = []  # {number, caption, csv, dataset}
REPORT_CLAIMS = {}  # study -> claims CSV


def table(function, csv, md=None, caption="", kwargs=None, **args):
    """One table of a study's tables job: ``function(**args, **kwargs)`` returns a DataFrame written to
    ``csv`` (and ``md`` under ``caption``); ``args`` map the function's parameters to the job's input
    names (``trim="bo105_trim"``)."""
    return {"function": function, "args": dict(sorted(args.items())), "kwargs": plain(kwargs or {}), "csv": csv,
            "md": md, "caption": caption}


def report_table(number, stem, caption, dataset, function, **args):
    """A :func:`table` written to ``results/tables/<stem>.csv`` and ``.md`` and registered for the
    report as thesis table ``number``, drawn from ``dataset``."""
    REPORT_TABLES.append({"number": number, "caption": caption, "csv": f"results/tables/{stem}.csv",
                          "dataset": dataset})
    return table(function, f"results/tables/{stem}.csv", f"results/tables/{stem}.md", caption, **args)


def table_files(tables):
    """Every file the tables of a job write."""
    return [f for t in tables for f in (t["csv"], t["md"]) if f]
