"""Where a run's time went: per-rule job counts, wall and CPU seconds from Snakemake's ``benchmark:`` files.

Every rule writes ``results/benchmarks/<job>.tsv`` (Snakemake's benchmark table: ``s`` wall seconds,
``cpu_time`` CPU seconds, ...), a scenario's rules ``results/<scenario>/benchmarks/<job>.tsv``; a figure
job's file is ``figures_<family>.tsv``. Standard library only, so the
Snakefile can print the table after a run without importing numpy.
"""

from __future__ import annotations

import csv
from collections import defaultdict
from pathlib import Path


def rule_of(job: str) -> str:
    """The rule of a benchmark file's stem: ``figures_s2_modal`` -> ``figures``, else the stem itself."""
    return "figures" if job.startswith("figures_") else job


def benchmark_dirs(results="results") -> dict[str, Path]:
    """The benchmark directories of a run under ``results``, by the prefix of their rules' names: ``""`` for
    ``results/benchmarks`` and ``"<scenario>_"`` for a scenario's ``results/<scenario>/benchmarks`` (its rules
    are named ``<scenario>_<rule>``)."""
    results = Path(results)
    found = {"": results / "benchmarks"}
    found.update({f"{d.parent.name}_": d for d in sorted(results.glob("*/benchmarks")) if d.is_dir()})
    return found


def rule_times(benchmark_dirs, since: float | None = None) -> dict[str, list]:
    """Per rule ``[jobs, wall s, CPU s]`` from the ``*.tsv`` files of ``benchmark_dirs`` (a directory, or
    ``{rule-name prefix: directory}`` as :func:`benchmark_dirs` gives), only those written at or after
    ``since`` (a POSIX time) when given; slowest rule first."""
    if not isinstance(benchmark_dirs, dict):
        benchmark_dirs = {"": benchmark_dirs}
    per_rule = defaultdict(lambda: [0, 0.0, 0.0])
    for prefix, directory in benchmark_dirs.items():
        for tsv in sorted(Path(directory).glob("*.tsv")):
            if since is not None and tsv.stat().st_mtime < since:
                continue
            with tsv.open(newline="") as handle:
                row = next(csv.DictReader(handle, delimiter="\t"), None)
            if row is None:
                continue
            entry = per_rule[prefix + rule_of(tsv.stem)]
            entry[0] += 1
            entry[1] += float(row["s"])
            entry[2] += float(row.get("cpu_time") or 0.0)
    return dict(sorted(per_rule.items(), key=lambda kv: -kv[1][1]))


def table(per_rule: dict[str, list]) -> str:
    """Markdown table of :func:`rule_times` with a total row."""
    lines = ["| rule | jobs | wall s | CPU s |", "|---|---|---|---|"]
    lines += [f"| {rule} | {n} | {wall:.2f} | {cpu:.2f} |" for rule, (n, wall, cpu) in per_rule.items()]
    totals = [sum(v[i] for v in per_rule.values()) for i in range(3)]
    lines.append(f"| total | {totals[0]} | {totals[1]:.2f} | {totals[2]:.2f} |")
    return "\n".join(lines)
