#!/bin/bash
# Paired A/B of `snakemake --cores 2 thesis` from an empty results/: commit OLD against NEW (default HEAD),
# each in a fresh clone of this repository, run interleaved (old, new, new, old) so that a machine whose
# speed drifts during the runs affects both alike; each run's time, jobs and the reference workload of
# benchmarks/bench_workflow.py before / after it. The jobs import each clone's package (PYTHONPATH).
# Usage, from the repository root: benchmarks/bench_ab_thesis.sh OLD [NEW]
set -euo pipefail
old=${1:?usage: benchmarks/bench_ab_thesis.sh OLD [NEW]}
new=${2:-HEAD}
repo=$(pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for side in old new; do
  git clone -q "$repo" "$work/$side"
  git -C "$work/$side" checkout -q "$([ $side = old ] && echo "$old" || git -C "$repo" rev-parse "$new")"
done
ref() { python -c "import sys; sys.path.insert(0, '$repo/benchmarks'); import bench_workflow as b; print(round(b.reference_seconds(), 3))"; }
declare -A total=([old]=0 [new]=0)
for side in old new new old; do
  d=$work/$side
  rm -rf "$d/results" "$d/.snakemake"
  r0=$(ref)
  t0=$(date +%s.%N)
  (cd "$d" && PYTHONPATH="$d" python -m snakemake --cores 2 thesis > "$work/$side.log" 2>&1)
  t1=$(date +%s.%N)
  seconds=$(python -c "print(round($t1 - $t0, 1))")
  total[$side]=$(python -c "print(${total[$side]} + $seconds)")
  echo "$side $seconds s, $(grep -c 'Finished job' "$work/$side.log") jobs, reference $r0 / $(ref)"
done
python -c "o, n = ${total[old]} / 2, ${total[new]} / 2; print(f'old: mean {o:.1f} s; new: mean {n:.1f} s; new / old = {n / o:.2f}')"
