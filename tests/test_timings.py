"""Per-rule times from Snakemake benchmark files (rotorabs.timings)."""

import os

import pytest

from rotorabs import timings

HEADER = "s\th:m:s\tmax_rss\tmax_vms\tmax_uss\tmax_pss\tio_in\tio_out\tmean_load\tcpu_time\n"


def write(path, wall, cpu, mtime):
    path.write_text(HEADER + f"{wall}\t0:00:01\t1\t1\t1\t1\t0\t0\t50\t{cpu}\n")
    os.utime(path, (mtime, mtime))


def test_figure_jobs_are_one_rule_and_old_files_are_left_out(tmp_path):
    write(tmp_path / "figures_s2_modal.tsv", 2.0, 1.5, 2000)
    write(tmp_path / "figures_s3_ground_resonance.tsv", 3.0, 2.5, 2000)
    write(tmp_path / "s2_modal.tsv", 0.5, 0.25, 2000)
    write(tmp_path / "s3_sweep.tsv", 9.0, 8.0, 1000)  # an earlier run's job
    per_rule = timings.rule_times(tmp_path, since=1500)
    assert list(per_rule) == ["figures", "s2_modal"]  # slowest first
    assert per_rule["figures"] == [2, pytest.approx(5.0), pytest.approx(4.0)]
    assert timings.rule_times(tmp_path)["s3_sweep"] == [1, 9.0, 8.0]
    text = timings.table(per_rule)
    assert "| figures | 2 | 5.00 | 4.00 |" in text and text.endswith("| total | 3 | 5.50 | 4.25 |")


def test_scenario_jobs_are_counted_under_their_prefixed_rule(tmp_path):
    """A scenario's benchmark files (results/<scenario>/benchmarks) count as its rules, <scenario>_<rule>."""
    (tmp_path / "benchmarks").mkdir()
    (tmp_path / "reconciled" / "benchmarks").mkdir(parents=True)
    (tmp_path / "s2").mkdir()  # a results directory without benchmarks is no scenario
    write(tmp_path / "benchmarks" / "s2_modal.tsv", 0.5, 0.25, 2000)
    write(tmp_path / "reconciled" / "benchmarks" / "s2_modal.tsv", 0.75, 0.5, 2000)
    write(tmp_path / "reconciled" / "benchmarks" / "figures_s2_modal.tsv", 1.0, 0.75, 2000)
    dirs = timings.benchmark_dirs(tmp_path)
    assert dirs == {"": tmp_path / "benchmarks", "reconciled_": tmp_path / "reconciled" / "benchmarks"}
    assert timings.rule_times(dirs) == {"reconciled_figures": [1, 1.0, 0.75], "reconciled_s2_modal": [1, 0.75, 0.5],
                                        "s2_modal": [1, 0.5, 0.25]}
