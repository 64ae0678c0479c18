"""Benchmark of the whole workflow: full reproduction, no-op rerun, moved checkout, one edited figure
family, job start-up, and where the time goes.

Run as a script from the repository root: ``python benchmarks/bench_workflow.py [--configfile FILE]``.
It copies the repository (the files a fresh clone holds) into a temporary directory and works there
(the repository's own results/ are not touched), then prints:

- wall time of the full reproduction from an empty results/ (``snakemake --cores 2``), of the thesis
  studies alone (target ``thesis``, in a second copy: the scope the issue's 60 s was set for) and of a
  no-op rerun, with their ratio (the baseline: nothing to do costs Snakemake's own start-up), and that
  start-up alone (``snakemake -n`` on a one-rule Snakefile), so the workflow's own planning shows;
- what ``snakemake -n`` plans after the finished checkout is moved to another directory (nothing);
- what reruns after one figure family's module is edited (that family and the report);
- the start-up of a compute job and of a figure job: the import time of what their scripts import
  (``python -X importtime``), against a bare interpreter;
- per rule, from the ``benchmark:`` files: jobs, wall and CPU seconds, grouped into compute, tables,
  rendering, report and publish, with the start-up share, and the longest job;
- the machine's speed before and after (a fixed numpy workload): on a shared machine the same run
  varies by tens of percent, and this says how fast the machine was.
"""

import argparse
import csv
import re
import shutil
import subprocess
import sys
import tempfile
import time
from collections import defaultdict
from pathlib import Path

from rotorabs import timings

REPO = Path(__file__).resolve().parents[1]
COMPUTE_MODULES = ["rotorabs.studies." + m for m in ("s2", "s3", "s4", "s5_modes", "s5_response", "se", "s6", "s7")]
FIGURE_MODULES = ["rotorabs.figures." + m for m in ("s2_modal", "s3_ground_resonance", "s5_root", "s5_spanwise",
                                                    "se_response", "s6_nonlinear_spring")]
EDITED_FAMILY_MODULE = "rotorabs/figures/s3_ground_resonance.py"


def snakemake(checkout, *args):
    cmd = [sys.executable, "-m", "snakemake", "--cores", "2", *args]
    t0 = time.perf_counter()
    out = subprocess.run(cmd, capture_output=True, text=True, cwd=checkout)
    if out.returncode:
        raise SystemExit(out.stdout[-3000:] + out.stderr[-3000:])
    return time.perf_counter() - t0, out.stdout + out.stderr


def planned(text):
    """Rule -> job count of a dry run (empty if nothing is to be done)."""
    if "Nothing to be done" in text:
        return {}
    block = text.split("Job stats:", 1)[1].split("\ntotal", 1)[0]
    return {m.group(1): int(m.group(2)) for m in re.finditer(r"^(\S+)\s+(\d+)$", block, re.M)}


def copy_of_repository(target: Path) -> Path:
    files = subprocess.run(["git", "ls-files", "-co", "--exclude-standard"], cwd=REPO, capture_output=True,
                           text=True, check=True).stdout.split("\n")
    for name in filter(None, files):
        if (REPO / name).is_file():
            (target / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(REPO / name, target / name)
    return target


def import_seconds(statement, repeat=3):
    """Best-of-``repeat`` total import time (s) of ``statement``, from ``python -X importtime``."""
    best = float("inf")
    for _ in range(repeat):
        err = subprocess.run([sys.executable, "-X", "importtime", "-c", statement], capture_output=True,
                             text=True, check=True).stderr
        top = [int(m.group(1)) for m in re.finditer(r"^import time:\s+\d+ \|\s+(\d+) \| \S", err, re.M)]
        best = min(best, sum(top) / 1e6)
    return best


REFERENCE = ("import numpy as np; a = np.random.default_rng(0).random((400, 400)); "
             "[np.linalg.eigvals(a) for _ in range(8)]; sum(i * i for i in range(2_000_000))")


def reference_seconds(repeat=3):
    """Best-of-``repeat`` wall time of a fixed workload (numpy and plain Python, like a job) in a fresh
    interpreter: how fast this machine is right now (a shared 2-core machine varies by tens of percent between runs)."""
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        subprocess.run([sys.executable, "-c", REFERENCE], check=True)
        times.append(time.perf_counter() - t0)
    return min(times)


def interpreter_seconds(repeat=3):
    """Best-of-``repeat`` wall time of a bare ``python -c pass``."""
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        subprocess.run([sys.executable, "-c", "pass"], check=True)
        times.append(time.perf_counter() - t0)
    return min(times)


def category(rule):
    """The category of a rule's time (a scenario's rules, ``<scenario>_<rule>``, like the stated ones)."""
    if rule == "figures" or rule.endswith("_figures"):
        return "rendering"
    if rule in ("report", "publish"):
        return rule
    return "tables" if rule.endswith(("scorecard", "_tables")) else "compute"


def snakemake_floor_seconds(tmp, repeat=3):
    """Best-of-``repeat`` wall time of ``snakemake -n`` on a one-rule Snakefile whose output exists: what
    Snakemake's own start-up costs on this machine with the installed plugins, the floor of a no-op rerun."""
    floor = Path(tmp) / "floor"
    floor.mkdir()
    (floor / "Snakefile").write_text('rule done:\n    output: "done"\n    shell: "touch {output}"\n')
    (floor / "done").touch()
    return min(snakemake(floor, "-n")[0] for _ in range(repeat))


def job_times(checkout):
    """Wall seconds of every job, by its rule-name prefix and benchmark file's name (results/benchmarks/*.tsv
    and each scenario's)."""
    return {prefix + tsv.stem: float(next(csv.DictReader(tsv.open(), delimiter="\t"))["s"])
            for prefix, directory in timings.benchmark_dirs(checkout / "results").items()
            for tsv in sorted(directory.glob("*.tsv"))}


def rule_times(checkout):
    """Per rule: [jobs, wall s, cpu s], from results/benchmarks/*.tsv and each scenario's."""
    return timings.rule_times(timings.benchmark_dirs(checkout / "results"))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--configfile", action="append", default=[], help="overlay(s) merged onto the default")
    args = parser.parse_args()
    extra = [a for f in args.configfile for a in ("--configfile", str(Path(f).resolve()))]
    speed_before = reference_seconds()
    with tempfile.TemporaryDirectory() as tmp:
        checkout = copy_of_repository(Path(tmp) / "rotorabs")
        t_plan, plan = snakemake(checkout, "-n", *extra)
        jobs = sum(planned(plan).values())
        t_full, _ = snakemake(checkout, "-q", *extra)
        t_noop, noop = snakemake(checkout, *extra)
        assert "Nothing to be done" in noop, noop[-2000:]
        t_floor = snakemake_floor_seconds(tmp)
        n_files = sum(1 for p in (checkout / "results").rglob("*") if p.is_file())
        per_rule = rule_times(checkout)
        longest = max(job_times(checkout).items(), key=lambda kv: kv[1])
        moved = Path(tmp) / "moved" / "rotorabs"
        shutil.copytree(checkout, moved, symlinks=True)
        _, moved_plan = snakemake(moved, "-n", *extra)
        module = moved / EDITED_FAMILY_MODULE
        module.write_text(module.read_text() + "\n# edited\n")
        _, edited_plan = snakemake(moved, "-n", *extra)
        thesis_checkout = copy_of_repository(Path(tmp) / "thesis" / "rotorabs")
        thesis_jobs = sum(planned(snakemake(thesis_checkout, "-n", "thesis", *extra)[1]).values())
        t_thesis, _ = snakemake(thesis_checkout, "thesis", "-q", *extra)  # -q takes a value: after the target

    speed_after = reference_seconds()
    bare = interpreter_seconds()
    compute_start = {m: import_seconds(f"import rotorabs.jobs, {m}") for m in COMPUTE_MODULES}
    figure_start = {m: import_seconds(f"import rotorabs.jobs, rotorabs.figures.style, {m}") for m in FIGURE_MODULES}
    c_max, f_max = max(compute_start.values()), max(figure_start.values())

    print(f"DAG: {jobs} jobs, planned in {t_plan:.2f} s; {n_files} files written")
    print(f"machine speed: reference workload {speed_before:.2f} s before, {speed_after:.2f} s after the runs")
    print()
    print("| measurement | result | target |")
    print("|---|---|---|")
    print(f"| full reproduction from an empty results/ (--cores 2) | {t_full:.1f} s | <= 60 s |")
    print(f"| the thesis studies alone (`snakemake --cores 2 thesis`, {thesis_jobs} jobs: no scenario, no studies "
          f"beyond the thesis, no report) | {t_thesis:.1f} s | |")
    print(f"| no-op rerun (the baseline: Snakemake start-up and planning) | {t_noop:.2f} s | <= 2 s |")
    print(f"| Snakemake's own start-up (`snakemake -n`, one-rule Snakefile, output present) | {t_floor:.2f} s | |")
    print(f"| no-op rerun above that floor (this workflow's planning) | {t_noop - t_floor:.2f} s | |")
    print(f"| ratio full / no-op | {t_full / t_noop:.0f} x | |")
    print(f"| `snakemake -n` in a moved checkout | {planned(moved_plan) or 'nothing to do'} | nothing |")
    print(f"| `snakemake -n` after editing {EDITED_FAMILY_MODULE} | {planned(edited_plan)} | that family "
          "and the report |")
    print(f"| longest job | {longest[0]}: {longest[1]:.1f} s | about 10 s |")
    print(f"| start-up of a compute job (imports, worst of {len(compute_start)} study modules) | {c_max:.2f} s "
          f"(+{bare:.2f} s interpreter) | <= 1.5 s |")
    print(f"| start-up of a figure job (imports, worst of {len(figure_start)} family modules) | {f_max:.2f} s "
          f"(+{bare:.2f} s interpreter) | <= 2.5 s |")
    print()
    print("Where the time goes (benchmark: files; wall and CPU seconds summed over jobs; start-up = jobs x the "
          "import time above + interpreter):")
    print()
    print("| category | jobs | wall s | CPU s | start-up s (share of wall) |")
    print("|---|---|---|---|---|")
    totals = defaultdict(lambda: [0, 0.0, 0.0])
    for rule, (n, wall, cpu) in per_rule.items():
        t = totals[category(rule)]
        t[0] += n
        t[1] += wall
        t[2] += cpu
    for name in ("compute", "tables", "rendering", "report", "publish"):
        n, wall, cpu = totals[name]
        start = n * ((f_max if name == "rendering" else c_max) + bare)
        print(f"| {name} | {n} | {wall:.1f} | {cpu:.1f} | {start:.1f} ({100 * start / max(wall, 1e-9):.0f} %) |")
    print()
    print("Per rule (slowest first):")
    print()
    print("| rule | jobs | wall s | CPU s |")
    print("|---|---|---|---|")
    for rule, (n, wall, cpu) in sorted(per_rule.items(), key=lambda kv: -kv[1][1]):
        print(f"| {rule} | {n} | {wall:.2f} | {cpu:.2f} |")


if __name__ == "__main__":
    main()
